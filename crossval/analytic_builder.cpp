#include "crossval/analytic_builder.hpp"

#include "analytic/screw_model.hpp"

namespace stiffx::crossval {

analytic::ElasticLimb elastic_limb(const Case& c, const PlacedLimb& l, const AnalyticOptions& opt) {
  analytic::ElasticLimb e;
  e.name = l.spec->name;
  e.length = l.length;
  for (const PlacedJoint& j : l.joints) {
    analytic::ElasticJoint ej;
    ej.name = j.spec->name;
    ej.point = j.point;
    ej.frame = j.frame;
    ej.free = j.free;
    ej.actuated_component = j.actuated_component;
    ej.actuator_stiffness = j.actuator_stiffness;
    if (opt.joint_springs) ej.springs = j.spec->springs;
    e.joints.push_back(ej);
  }
  for (const PlacedSegment& seg : l.segments) {
    const SectionSpec& sec = c.sections.at(seg.spec->section);
    const MaterialSpec& mat = c.materials.at(seg.spec->material);
    analytic::ElasticSegment es;
    es.start = seg.start;
    es.end = seg.end;
    es.section_frame = l.section_frame;  // x = leg, y, z = section axes
    es.compliance = analytic::beam_section_compliance(mat.E, mat.G, sec.A, sec.Iy, sec.Iz, sec.J,
                                                      opt.shear ? seg.spec->kappa : 0.0);
    e.segments.push_back(es);
  }
  return e;
}

AnalyticResult build_analytic(const Case& c, const Placement& pl, const AnalyticOptions& opt) {
  analytic::ScrewModel model;
  model.reference_point = pl.reference_point;
  for (const PlacedLimb& l : pl.limbs) model.limbs.push_back(elastic_limb(c, l, opt));
  analytic::ScrewModelData d = analytic::compute_screw_model(model);

  AnalyticResult res;
  res.jacobian = std::move(d.jacobian);
  res.K = d.K;
  for (const analytic::LimbWrenchBasis& b : d.limbs) {
    res.n_wrenches.push_back(static_cast<int>(b.wrenches.cols()));
    res.n_constraints.push_back(b.n_constraints);
    res.wrench_bases.push_back(b.wrenches);
  }
  return res;
}

}  // namespace stiffx::crossval
