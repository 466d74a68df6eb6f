// The loaded-state stage's solid model (crossval/stages/loaded.hpp): fem::compute_buckling on the
// tet10 model the solid stage built, against the analytic closed form and the beam model, on the
// Stewart case at the quick mesh (~20 s wall: a heavy test, out of the sanitizer pass).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "crossval/case.hpp"
#include "crossval/output/loaded_json.hpp"
#include "crossval/run.hpp"
#include "crossval/stages/loaded.hpp"
#include "crossval/stages/models.hpp"
#include "crossval/stages/place.hpp"

using namespace stiffx;
using namespace stiffx::crossval;

namespace {

const std::string kStewart = std::string(STIFFX_SOURCE_DIR) + "/cases/stewart_6sps.yaml";

std::string sci(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3e", v);
  return b;
}

Mat6 skew_part(const Mat6& K) {
  return 0.5 * (K - K.transpose());
}

double lowest_margin(const LoadedModel& analytic) {
  double m = std::numeric_limits<double>::infinity();
  for (const LegMargin& g : analytic.legs) m = std::min(m, g.margin);
  return m;
}

// The analytic, beam and solid (quick mesh) models and the loaded state at the Stewart home pose.
PoseRun solid_loaded_pose(const Case& c) {
  RunOptions o;
  o.models = {};
  o.models[index_of(ModelKind::analytic)] = true;
  o.models[index_of(ModelKind::beam)] = true;
  o.models[index_of(ModelKind::solid)] = true;
  o.attribution = false;
  o.coupling_attribution = false;
  o.modes = 0;
  o.mesh_level = MeshLevel::quick;
  PoseRun pose = place_pose(c, 0, o);
  compute_analytic_model(c, o, pose);
  compute_beam_model(c, o, pose);
  compute_solid_model(c, o, pose);
  compute_loaded_state(c, o, pose);
  return pose;
}

}  // namespace

TEST(LoadedState, SolidModelsChangeOfStiffnessAndBucklingAgainstAnalyticAndBeam) {
  // The solid model (tet10, quick mesh, RBE2 end faces at the spherical joints) under the same
  // preload, ~10 s of CPU (mesh, two factorizations, Lanczos; 20.6 s wall on a shared machine).
  const Case c = load_case(kStewart);
  const PoseRun pose = solid_loaded_pose(c);
  ASSERT_TRUE(pose.solid_model) << pose.model(ModelKind::solid).status;
  const PoseLoaded& l = *pose.loaded;
  ASSERT_TRUE(l.analytic.status.ok() && l.beam.status.ok());
  ASSERT_TRUE(l.solid.status.ok()) << l.solid.status;

  // Change K_t − K: measured ‖ΔK_solid − ΔK_analytic‖/‖ΔK_analytic‖ = 6.2e-3 (beam: 7e-11). The
  // in-plane string term agrees to 1e-3 (ΔK_11: −15148.5 analytic, 14.8 N/m more softening),
  // the rest is ΔK_33 (−3036 analytic, −133 N/m more, 4.4 %; 0.9 % of max |ΔK|) and the
  // rotation block (−6 of −469 N·m/rad). The leg forces are the analytic ones (six legs, six
  // dofs: statically determinate), so this is what makes a solid leg no two-force string: its
  // stress is not uniaxial near the RBE2 end faces (the rigid face restrains Poisson's
  // contraction, so its tractions have a self-equilibrated in-plane part with a non-zero
  // ∫ x⊗t: a lateral mean stress the closed form has not), the cylinder–rod step and the coarse
  // mesh's K_σ. Not isolated further (mesh and face-coupling variants not run). Band [3e-3,
  // 1e-2]: the solid's own terms are there (not the beam's round-off) and within ~1.6× of the
  // measured value for the mesh gmsh gives at this level.
  const double dev = relative_deviation(l.solid.delta, l.analytic.delta);
  RecordProperty("solid_change_deviation", sci(dev));
  EXPECT_DOUBLE_EQ(dev, l.solid_change_deviation);
  EXPECT_GT(dev, 3e-3);
  EXPECT_LT(dev, 1e-2);
  const double d11 = std::abs(l.solid.delta(0, 0) / l.analytic.delta(0, 0) - 1);
  RecordProperty("solid_change_11_deviation", sci(d11));
  EXPECT_LT(d11, 2e-3);  // measured 9.8e-4: the string term t/L (1 − u_x²) summed over the legs
  // −½[m]× is added by fem to the symmetric condensation, as for the beam: 1e-9 (measured 0).
  const Mat6 sk = dead_moment_skew(l.preload.tail<3>());
  EXPECT_LT((skew_part(l.solid.K_t) - sk).norm() / sk.norm(), 1e-9);

  // Buckling: measured λ₁ solid 91.962 (leg1, 100 % of the solid nodes' Σ|φ|²: a single-leg
  // mode), its second bending plane 92.335 (the pair split by 0.4 %: the mesh is not
  // axisymmetric), then leg6 at 94.89; beam 90.90 at this level's elements per segment.
  // solid / beam = 1.0105, solid / Euler margin = 1.0119 (beam / margin 1.0014). The solid is
  // stiffer in bending: a coarse tet10 mesh over-estimates the rod's bending stiffness (the
  // displacement method's upper bound, 2-3 elements across the 25 mm rod at the quick level),
  // and the rigid RBE2 faces stiffen the leg ends the pinned-pinned column has free. Band
  // (1, 1.02): above the beam and the margin (upper bound) and within 2× of the measured gap.
  const double margin = lowest_margin(l.analytic);
  const BucklingModeResult& s1 = l.solid.buckling.at(0);
  const double beam1 = l.beam.buckling.at(0).load_factor;
  RecordProperty("solid_over_beam", sci(s1.load_factor / beam1));
  RecordProperty("solid_over_margin", sci(s1.load_factor / margin));
  EXPECT_GT(s1.load_factor / beam1, 1.0);
  EXPECT_LT(s1.load_factor / beam1, 1.02);
  EXPECT_GT(s1.load_factor / margin, 1.0);
  EXPECT_LT(s1.load_factor / margin, 1.02);
  EXPECT_EQ(s1.limb, l.beam.buckling.at(0).limb);  // the weakest leg, named by both paths
  EXPECT_EQ(s1.segment, -1);                       // the solid path names no segment
  EXPECT_GT(s1.energy_share, 0.9);                 // measured 1.0000

  // Linearity: K_σ is linear in the static stress, so λ(2w) = λ(w)/2; 1e-9 as the brief asks
  // (Lanczos to 1e-12), measured 0 (doubling is exact in floating point).
  const LoadedModel two = solid_loaded_state(c, *pose.solid_model, c.loaded, 2 * c.loaded.wrench);
  ASSERT_EQ(two.buckling.size(), l.solid.buckling.size());
  for (std::size_t k = 0; k < two.buckling.size(); ++k)
    EXPECT_NEAR(2 * two.buckling[k].load_factor, l.solid.buckling[k].load_factor,
                1e-9 * l.solid.buckling[k].load_factor)
        << "mode " << k + 1;

  // results.json's loaded block carries the solid entry (the model was requested).
  const nlohmann::json j = loaded_json(l);
  EXPECT_TRUE(j.at("solid").at("available").get<bool>());
  EXPECT_EQ(j["solid"]["buckling"][0]["limb"].get<std::string>(), s1.limb);
  EXPECT_TRUE(j["solid"]["buckling"][0].contains("displacement_share"));
  EXPECT_TRUE(j.contains("solid_change_deviation"));
}
