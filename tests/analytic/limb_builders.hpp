#pragma once
/// \file
/// The limb pieces the analytic tests build mechanisms from: a joint with its frame's z along an
/// axis and the listed components free, and an S-P-S leg (spherical – actuated prismatic –
/// spherical) from a base point to a platform point.
#include <initializer_list>
#include <string>
#include <utility>

#include "analytic/screw_model.hpp"
#include "core/spatial.hpp"

namespace stiffx::analytic::test {

/// A joint whose frame has z along `axis`, with the listed components free (none: rigid).
inline ElasticJoint joint(std::string name, const Vec3& point, const Vec3& axis,
                          std::initializer_list<int> free_components = {}) {
  ElasticJoint j;
  j.name = std::move(name);
  j.point = point;
  j.frame = frame_from_z(axis);
  for (int c : free_components) j.free[static_cast<std::size_t>(c)] = true;
  return j;
}

/// An S-P-S leg B → A, rigid links, actuator stiffness k [N/m] along the leg.
inline ElasticLimb sps_leg(const std::string& name, const Vec3& B, const Vec3& A, double k) {
  const Vec3 u = (A - B).normalized();
  ElasticLimb l;
  l.name = name;
  l.length = (A - B).norm();
  l.joints.push_back(joint(name + ".S0", B, u, {3, 4, 5}));
  ElasticJoint p = joint(name + ".P", B, u, {});
  p.actuated_component = 2;
  p.actuator_stiffness = k;
  l.joints.push_back(p);
  l.joints.push_back(joint(name + ".S1", A, u, {3, 4, 5}));
  return l;
}

}  // namespace stiffx::analytic::test
