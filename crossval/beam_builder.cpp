#include "crossval/beam_builder.hpp"

#include <cmath>

#include "core/errors.hpp"

namespace stiffx::crossval {
namespace {

fem::Connector make_connector(const PlacedJoint& j, int a, int b, const BeamOptions& opt) {
  fem::Connector con;
  con.name = j.spec->name;
  con.type = j.spec->type;
  con.node_a = a;
  con.node_b = b;
  con.R_base_joint = j.frame;
  for (int k = 0; k < 6; ++k) {
    if (j.free[k]) {
      con.components[k] = fem::JointComponent::free();
    } else if (k == j.actuated_component) {
      con.components[k] = j.actuator_stiffness > 0
                              ? fem::JointComponent::spring(j.actuator_stiffness)
                              : fem::JointComponent::rigid();
    } else if (opt.joint_springs && j.spec->springs[k] > 0) {
      con.components[k] = fem::JointComponent::spring(j.spec->springs[k]);
    } else {
      con.components[k] = fem::JointComponent::rigid();
    }
  }
  return con;
}

}  // namespace

BeamModel build_beam_model(const Case& c, const Placement& pl, const BeamOptions& opt) {
  BeamModel bm;
  fem::Model& m = bm.model;
  std::map<std::string, int> mat_index;
  for (const auto& [name, mat] : c.materials)
    mat_index[name] = m.add_material(fem::Material::from_E_G(name, mat.E, mat.G, mat.density));
  bm.reference_node = m.add_node(pl.reference_point);
  fem::RigidCoupling platform;
  platform.name = "platform";
  platform.reference_node = bm.reference_node;
  int spider_section = -1, spider_material = -1;
  if (opt.platform_spider) {
    STIFFX_CHECK(!c.platform_spider_section.empty(), InputError,
                 "platform spider requested, but the case has no platform.flexibility");
    const auto& sec = c.sections.at(c.platform_spider_section);
    const double kap = opt.shear ? c.platform_spider_kappa : 0.0;
    spider_section = m.add_section(
        fem::Section::general(sec.A, sec.Iy, sec.Iz, sec.J, kap * sec.A, kap * sec.A));
    spider_material = mat_index.at(c.platform_spider_material);
  }

  for (std::size_t li = 0; li < pl.limbs.size(); ++li) {
    const PlacedLimb& l = pl.limbs[li];
    const int n_seg = static_cast<int>(l.segments.size());
    // Walk base → platform; `cur` is the node the next element attaches to.
    int cur = m.add_node(l.base);
    m.add_clamp(l.spec->name + ".ground", cur);
    auto joints_at = [&](int at, const Vec3& x) {
      for (const auto& j : l.joints) {
        if (j.spec->at != at) continue;
        const int nxt = m.add_node(x);
        m.add_connector(make_connector(j, cur, nxt, opt));
        bm.connector_joints.push_back(&j);
        cur = nxt;
      }
    };
    joints_at(0, l.base);
    for (int s = 0; s < n_seg; ++s) {
      const PlacedSegment& seg = l.segments[s];
      const auto& sec = c.sections.at(seg.spec->section);
      const double kap = opt.shear ? seg.spec->kappa : 0.0;
      const int si = m.add_section(
          fem::Section::general(sec.A, sec.Iy, sec.Iz, sec.J, kap * sec.A, kap * sec.A));
      const int end = m.add_node(seg.end);
      m.add_beam_chain(cur, end, opt.elements_per_segment, mat_index.at(seg.spec->material), si,
                       l.section_frame.col(1), static_cast<int>(li));
      for (int e = 0; e < opt.elements_per_segment; ++e) {
        bm.beam_limb.push_back(static_cast<int>(li));
        bm.beam_segment.push_back(s);
      }
      cur = end;
      joints_at(s + 1, seg.end);
    }
    const Vec3 arm = m.nodes[cur].x - pl.reference_point;
    if (spider_section >= 0 && arm.norm() > 1e-9) {
      // Section y axis: any direction normal to the arm (spider sections are meant to be
      // round; for a rectangle this picks the orientation).
      const Vec3 e = arm.normalized();
      const Vec3 helper = std::abs(e.z()) < 0.9 ? Vec3::UnitZ() : Vec3::UnitX();
      const Vec3 y = (helper - helper.dot(e) * e).normalized();
      m.add_beam_chain(bm.reference_node, cur, opt.elements_per_segment, spider_material,
                       spider_section, y, -1);
      for (int e2 = 0; e2 < opt.elements_per_segment; ++e2) {
        bm.beam_limb.push_back(-1);
        bm.beam_segment.push_back(-1);
      }
    } else {
      platform.nodes.push_back(cur);
    }
  }
  if (!platform.nodes.empty()) m.add_rigid_coupling(platform);
  return bm;
}

BeamModel build_link_topology(const Case& c, const Placement& pl, bool joint_springs) {
  BeamOptions bo;
  bo.elements_per_segment = 1;
  bo.joint_springs = joint_springs;
  return build_beam_model(c, pl, bo);
}

BeamResult fe_result_from(const fem::PlatformStiffnessData& data) {
  BeamResult r;
  r.K = data.K;
  r.C = data.C;
  r.n_dofs = data.n_full_dofs;
  r.n_reduced_dofs = data.n_reduced_dofs;
  r.seconds = data.seconds.total;
  r.twist_path = !data.K_twist.isZero();
  r.twist_path_deviation = data.twist_path_deviation;
  r.backward_error = data.residual;
  r.asymmetry_C = data.asymmetry_C;
  r.displacements = data.displacements;
  for (const auto& idle : data.mechanisms.idle) r.idle_modes.push_back(idle.description);
  return r;
}

BeamResult solve_beam(const BeamModel& bm, fem::PlatformStiffnessData& data) {
  return solve_beam(bm, data, fem::PlatformStiffnessOptions{});
}

BeamResult solve_beam(const BeamModel& bm, fem::PlatformStiffnessData& data,
                      const fem::PlatformStiffnessOptions& options) {
  fem::compute_platform_stiffness(bm.model, bm.reference_node, options, data);
  return fe_result_from(data);
}

}  // namespace stiffx::crossval
