#pragma once
/// \file
/// The plain description of a limb for the exact screw model (screw_model.hpp): its joints and
/// straight elastic link segments placed at one pose, everything in the base frame, and the unit
/// twists of its joint components.
///
/// A joint is a connector with its own orthonormal frame whose 6 relative components
/// [tx ty tz rx ry rz] (translations along, rotations about the frame axes through the joint
/// point) are each free (passive), actuated, a finite spring or rigid. A segment is a prismatic
/// beam described by its compliances per unit length in its section frame. This is the same
/// vocabulary as the FE connectors and beams (docs/architecture.md, "FE modelling"), so an adapter
/// can build both models from one placement.
#include <array>
#include <string>
#include <vector>

#include "core/types.hpp"

namespace stiffx::analytic {

/// One joint of an elastic limb at the pose.
struct ElasticJoint {
  std::string name;           ///< named in error messages (e.g. "chain1.S")
  Vec3 point = Vec3::Zero();  ///< joint centre, base frame [m]
  /// Joint frame: columns are its x, y, z axes in base coordinates (orthonormal) [-].
  Mat3 frame = Mat3::Identity();
  /// Components [tx ty tz rx ry rz] of the joint frame that are kinematically free (passive).
  std::array<bool, 6> free{};
  /// Index 0–5 of the actuated component (not free), −1 if the joint is not actuated.
  int actuated_component = -1;
  /// Stiffness of the actuated component [N/m or N·m/rad]; <= 0 means rigid (locked).
  double actuator_stiffness = -1;
  /// Finite stiffness of the non-free components [N/m for tx ty tz, N·m/rad for rx ry rz];
  /// <= 0 means rigid. An actuator with a stiffness > 0 replaces the spring of its component.
  Vec6 springs = Vec6::Constant(-1);
};

/// One straight elastic link segment at the pose.
struct ElasticSegment {
  Vec3 start = Vec3::Zero();  ///< base-side end, base frame [m]
  Vec3 end = Vec3::Zero();    ///< platform-side end, base frame [m]
  /// Section frame: columns x = segment axis, y, z = section axes, in base coordinates [-].
  Mat3 section_frame = Mat3::Identity();
  /// Compliances per unit length of the section forces [N Vy Vz T My Mz] (section frame):
  /// 1/EA, 1/(κGA), 1/(κGA) [1/N per m], 1/GJ, 1/EIy, 1/EIz [1/(N·m²) per m]; see
  /// beam_section_compliance. A zero entry is a rigid component (e.g. no shear energy).
  Vec6 compliance = Vec6::Zero();
};

/// A limb: joints and segments, each listed from the base to the platform.
struct ElasticLimb {
  std::string name;                      ///< named in error messages and row labels
  std::vector<ElasticJoint> joints;      ///< every joint of the chain (fixed joints included)
  std::vector<ElasticSegment> segments;  ///< the elastic links
  /// Characteristic length [m] (the leg length): scales moments against forces in the
  /// mechanism rank test of the whole platform (mechanism_diagnosis.hpp); the largest over
  /// the limbs must be > 0.
  double length = 0;
};

/// Compliances per unit length [N Vy Vz T My Mz] of a prismatic beam section (section frame):
/// (1/(E A), 1/(κ G A), 1/(κ G A), 1/(G J), 1/(E Iy), 1/(E Iz)), Timoshenko's energies.
/// \param E, G  Young's and shear moduli [Pa]
/// \param A     area [m²]; \param Iy, Iz second moments about section y, z [m⁴]
/// \param J     torsion constant [m⁴]
/// \param kappa shear factor [-] (e.g. cowper_shear_factor); <= 0 means shear-rigid
///              (Euler–Bernoulli, zero shear compliance)
/// Throws InputError unless E, G, A, Iy, Iz and J are all > 0.
Vec6 beam_section_compliance(double E, double G, double A, double Iy, double Iz, double J,
                             double kappa);

/// Unit twists (v; ω) about `reference` (base frame, m) of the selected components of a joint,
/// one column per selected component in the order tx ty tz rx ry rz: a translation (a; 0) along
/// frame axis a, or a rotation (a × (reference − point); a) about the axis a through the joint
/// point. Returns 6 × (number of selected components).
MatX component_twists(const ElasticJoint& joint, const std::array<bool, 6>& components,
                      const Vec3& reference);

/// The passive twists of a joint: component_twists of its free components (6 × n_free).
MatX passive_twists(const ElasticJoint& joint, const Vec3& reference);

/// The unit twist (v; ω) about `reference` of the actuated component of a joint.
/// Throws InputError if the joint is not actuated.
Twist actuated_twist(const ElasticJoint& joint, const Vec3& reference);

}  // namespace stiffx::analytic
