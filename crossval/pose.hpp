#pragma once
/// \file
/// The geometry layer shared by every model builder: solve a platform pose from a PoseSpec
/// (given coordinates, leg lengths, limb closure) and place every joint and link segment in the
/// base frame. All three models (analytic, beam FE, solid FE) are built from this one placement.
#include <array>
#include <string>
#include <vector>

#include "core/spatial.hpp"
#include "crossval/case.hpp"

namespace stiffx::crossval {

/// One joint placed at the pose.
struct PlacedJoint {
  const JointSpec* spec = nullptr;
  Vec3 point = Vec3::Zero();  ///< joint centre, base frame [m]
  /// Joint frame, columns = axes in base coordinates; z = primary axis (R/P/C axis, U body-side
  /// axis, planar normal, leg axis for S), x = U link-side axis.
  Mat3 frame = Mat3::Identity();
  /// Components [tx ty tz rx ry rz] of the joint frame that are kinematically free (passive).
  std::array<bool, 6> free{};
  /// Index of the actuated component (-1 if none) and its stiffness (<= 0 = rigid).
  int actuated_component = -1;
  double actuator_stiffness = -1;
  /// A hydraulic actuator (JointSpec::hydraulic): its piston travel x at this pose [m] in
  /// [0, L − L1], from which actuator_stiffness was evaluated; −1 otherwise.
  double piston_travel = -1;
};

/// One straight link segment placed at the pose.
struct PlacedSegment {
  const SegmentSpec* spec = nullptr;
  Vec3 start = Vec3::Zero();  ///< base-side end, base frame [m]
  Vec3 end = Vec3::Zero();    ///< platform-side end, base frame [m]
  double length = 0;          ///< [m]
};

/// One limb placed at the pose.
struct PlacedLimb {
  const LimbSpec* spec = nullptr;
  Vec3 base = Vec3::Zero();        ///< base-end joint point (after the rail slide), base frame [m]
  Vec3 platform = Vec3::Zero();    ///< platform-end joint point, base frame [m]
  Vec3 direction = Vec3::UnitZ();  ///< unit leg axis base → platform
  double length = 0;               ///< leg length [m]
  double rail_position = 0;        ///< slide along the rail from the base point [m] (rail limbs)
  /// Section frame of the leg: x = leg axis, y, z = section axes (shared by every model so that
  /// non-circular sections are oriented identically).
  Mat3 section_frame = Mat3::Identity();
  std::vector<PlacedJoint> joints;
  std::vector<PlacedSegment> segments;
};

/// The mechanism placed at one pose.
struct Placement {
  std::string pose_name;
  RigidTransform T_base_platform;       ///< platform pose in the base frame
  Vec6 coordinates = Vec6::Zero();      ///< x y z [m], alpha beta gamma [rad] (Zhang 2018 eq 7)
  Vec3 reference_point = Vec3::Zero();  ///< platform reference point, base frame [m]
  std::vector<PlacedLimb> limbs;
  double closure_residual = 0;  ///< max |residual| of the pose solve [m or -]
};

/// R = Rz(γ) Ry(β) Rx(α) (Zhang 2018 eq 7). Angles in rad.
Mat3 rotation_zyx(double alpha, double beta, double gamma);

/// Places the mechanism at the platform coordinates q = (x y z α β γ) without solving anything.
/// A hydraulic actuator (JointSpec::hydraulic) gets the stiffness of the case's cylinder at its
/// piston travel x = (L − L1)/2 + sign (a − a_mid), a its limb's actuator coordinate (the slide
/// along the rail of a rail limb, else the leg length) and a_mid the same at
/// HydraulicSpec::mid_stroke_pose.
/// \throws InputError if a leg is degenerate, a rail cannot reach the platform point or a
/// piston would leave its stroke.
Placement place_at(const Case& c, const Vec6& q, const std::string& pose_name = "pose");

/// Solves the pose (given coordinates + leg lengths + limb closure: every R/C axis normal to its
/// leg, U/R axis pairs consistent) by damped Gauss–Newton and places the mechanism there.
/// \throws InputError naming the pose when it is under-determined or has no solution.
Placement solve_pose(const Case& c, const PoseSpec& pose);

}  // namespace stiffx::crossval
