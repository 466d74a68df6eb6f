#pragma once
/// \file
/// Small beam models shared by the beam examples app, its tests and the benchmark: a fixed-base
/// portal frame, a rigid platform on parallel cantilevers, and a Gough–Stewart 6-SPS platform.
/// Header-only; builders only (the references they are checked against live in the tests).
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "core/spatial.hpp"
#include "fem/model.hpp"

namespace stiffx::fem::examples {

/// A built model with its named nodes.
struct BuiltModel {
  Model model;
  int reference_node = -1;               ///< platform / load node
  std::vector<int> base_points;          ///< base-side joint nodes (ground body)
  std::vector<int> platform_points;      ///< platform-side joint nodes
  std::vector<std::array<int, 2>> legs;  ///< per leg: bottom and top beam nodes
};

/// Fixed-base portal frame in the x-z plane: columns of height h at x = 0 and x = span, a beam
/// joining their tops, n_el elements per member. reference_node = top of the left column.
inline BuiltModel portal_frame(double h, double span, const Material& mat, const Section& column,
                               const Section& beam, int n_el) {
  BuiltModel b;
  Model& m = b.model;
  const int mi = m.add_material(mat);
  const int sc = m.add_section(column), sb = m.add_section(beam);
  const int b0 = m.add_node(Vec3(0, 0, 0)), b1 = m.add_node(Vec3(span, 0, 0));
  const int t0 = m.add_node(Vec3(0, 0, h)), t1 = m.add_node(Vec3(span, 0, h));
  // Local y = global y for every member: in-plane bending is about local y (Iy).
  m.add_beam_chain(b0, t0, n_el, mi, sc, Vec3::UnitY(), 0);
  m.add_beam_chain(b1, t1, n_el, mi, sc, Vec3::UnitY(), 1);
  m.add_beam_chain(t0, t1, n_el, mi, sb, Vec3::UnitY(), 2);
  m.add_clamp("base left", b0);
  m.add_clamp("base right", b1);
  b.reference_node = t0;
  return b;
}

/// Gough–Stewart 6-SPS platform: rigid base (clamped reference node + RBE2 to the base joint
/// points) and rigid platform (reference node at the platform centre + RBE2), six legs each made
/// of a cylinder beam and a piston beam joined at mid-length by an actuated prismatic joint of
/// stiffness k_act [N/m] (k_act ≤ 0: the joint is left free), spherical joints at both ends.
/// Leg i of pair k = i/2 with s = ∓1: base joint at radius rb, angle 120°k + s·half_b; platform
/// joint at radius rp, angle 120°k + s(60° − half_p); platform at height h [m, rad].
/// \param base_first  order of the two spherical connectors of each leg (base first or top first)
inline BuiltModel gough_stewart(double rb, double rp, double h, const Material& mat,
                                const Section& leg, double k_act, int n_el_half = 1,
                                bool base_first = true, double half_b = 0.2618,
                                double half_p = 0.2618) {
  BuiltModel b;
  Model& m = b.model;
  const int mi = m.add_material(mat);
  const int si = m.add_section(leg);
  const int ground = m.add_node(Vec3::Zero());
  m.add_clamp("ground", ground);
  b.reference_node = m.add_node(Vec3(0, 0, h));
  RigidCoupling base{"base", ground, {}}, plat{"platform", b.reference_node, {}};
  for (int i = 0; i < 6; ++i) {
    const double sgn = (i % 2 == 0) ? -1.0 : 1.0;
    const double ab = 2.0943951023931953 * (i / 2) + sgn * half_b;
    // Each leg leans towards the nearer platform pair (centred 60° away from its base pair).
    const double ap = 2.0943951023931953 * (i / 2) + sgn * (1.0471975511965976 - half_p);
    const Vec3 pb(rb * std::cos(ab), rb * std::sin(ab), 0.0);
    const Vec3 pp(rp * std::cos(ap), rp * std::sin(ap), h);
    const int nb = m.add_node(pb), np = m.add_node(pp);
    base.nodes.push_back(nb);
    plat.nodes.push_back(np);
    b.base_points.push_back(nb);
    b.platform_points.push_back(np);
    const int bottom = m.add_node(pb), top = m.add_node(pp);
    const Vec3 mid = 0.5 * (pb + pp);
    const int mid_a = m.add_node(mid), mid_b = m.add_node(mid);
    const Vec3 axis = (pp - pb).normalized();
    const Vec3 hint = std::abs(axis.z()) < 0.9 ? Vec3::UnitZ() : Vec3::UnitX();
    m.add_beam_chain(bottom, mid_a, n_el_half, mi, si, hint, 2 * i);
    m.add_beam_chain(mid_b, top, n_el_half, mi, si, hint, 2 * i + 1);
    const std::string n = std::to_string(i + 1);
    const Connector s_base = Connector::spherical("S_base" + n, nb, bottom);
    const Connector s_top = Connector::spherical("S_top" + n, top, np);
    if (base_first) {
      m.add_connector(s_base);
      m.add_connector(s_top);
    } else {
      m.add_connector(s_top);
      m.add_connector(s_base);
    }
    m.add_connector(k_act > 0 ? Connector::actuated_prismatic("P" + n, mid_a, mid_b, axis, k_act)
                              : Connector::prismatic("P" + n, mid_a, mid_b, axis));
    b.legs.push_back({bottom, top});
  }
  m.add_rigid_coupling(base);
  m.add_rigid_coupling(plat);
  return b;
}

}  // namespace stiffx::fem::examples
