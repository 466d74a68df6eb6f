#include "crossval/paper_method_builder.hpp"

#include <cmath>

#include "analytic/zhang2018.hpp"
#include "core/errors.hpp"

namespace stiffx::crossval {
namespace {

// Zhang & Fang 2018 eqs 18–25 with Table I's quantities taken from the case: the platform and
// base circumradii from the joint points, E, G, A, I_z and I_p (= J) from the legs' material and
// section, the pose (α, β, z) from the placement.
PaperMethodResult zhang2018(const Case& c, const Placement& pl) {
  STIFFX_CHECK(c.limbs.size() == 4 || c.limbs.size() == 3, InputError,
               "paper method zhang2018: the 2RPU-2SPR has 4 limbs (the 2RPU-SPR 3), the case has "
                   << c.limbs.size());
  analytic::Zhang2018Params p;
  p.redundant = c.limbs.size() == 4;
  const LimbSpec& l0 = c.limbs.front();
  STIFFX_CHECK(l0.segments.size() == 1, InputError,
               "paper method zhang2018: its legs are one uniform rod, limb '"
                   << l0.name << "' has " << l0.segments.size() << " segments");
  const SectionSpec& sec = c.sections.at(l0.segments[0].section);
  const MaterialSpec& mat = c.materials.at(l0.segments[0].material);
  p.E = mat.E;
  p.G = mat.G;
  p.A = sec.A;
  p.Iz = sec.Iz;
  p.Ip = sec.J;
  p.r_a = (c.platform_points.at(l0.platform_point) - c.reference_point).norm();
  p.r_b = c.base_points.at(l0.base_point).norm();
  analytic::Zhang2018Pose pose;
  pose.alpha = pl.coordinates[3];
  pose.beta = pl.coordinates[4];
  pose.z = pl.coordinates[2];
  PaperMethodResult r;
  r.K = analytic::compute_zhang2018_stiffness(p, pose);
  r.description =
      "Zhang & Fang 2018 eqs 18-25 (K = J^T k J with k_a = EA/l, k_r = 3EI/l^3 and the RPU "
      "couple's torsion and bending in series), Table I inputs from the case";
  return r;
}

}  // namespace

PaperMethodResult build_paper_method(const Case& c, const Placement& pl) {
  switch (c.analytic.paper_method) {
    case PaperMethod::zhang2018:
      return zhang2018(c, pl);
    case PaperMethod::none:
      break;
  }
  throw InputError("the case names no paper method (analytic.paper_method)");
}

}  // namespace stiffx::crossval
