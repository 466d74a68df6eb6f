#pragma once
/// \file
/// Screw algebra on stiffx's orderings: twist (v; ω), wrench (f; m), both about a reference
/// point in the base frame. With these orderings a twist is in *axis* coordinates and a wrench in
/// *ray* coordinates, so their reciprocal product is the plain dot product and the Δ exchange
/// operator (Zhang 2018 eq 28) maps one to the other on the same screw.
#include <limits>

#include "core/spatial.hpp"
#include "core/types.hpp"

namespace stiffx::analytic {

/// The Δ exchange operator [0 I; I 0] (Zhang 2018 eq 28): swaps the first and last three
/// components, mapping a screw between axis coordinates (v; ω) and ray coordinates (f; m).
Mat6 delta_exchange();

/// Axis coordinates (v; ω) of the screw whose ray coordinates are (f; m): Δ · s.
Vec6 ray_to_axis(const Vec6& ray);

/// Ray coordinates (f; m) of the screw whose axis coordinates are (v; ω): Δ · s.
Vec6 axis_to_ray(const Vec6& axis);

/// Reciprocal product of a twist and a wrench, f·v + m·ω [W per unit amplitudes]; zero when the
/// wrench does no work on the twist. Same as core's reciprocal_product.
double reciprocal(const Twist& t, const Wrench& w);

/// Reciprocal product of two screws both in ray coordinates (f; m): s₁ ∘ s₂ = s₁ᵀ Δ s₂
/// (f₁·m₂ + m₁·f₂); zero when the two lines intersect or are parallel (zero pitches).
double reciprocal_ray(const Vec6& s1, const Vec6& s2);

/// A screw as a line (unit direction through a point) with a pitch [m/rad]. Infinite pitch
/// (pure translation or pure couple) is `pitch = +inf`, with `direction` the free vector and
/// `point` unused (zero).
struct Screw {
  Vec3 direction = Vec3::UnitZ();  ///< unit direction, base frame
  Vec3 point = Vec3::Zero();       ///< the point of the axis closest to the reference point [m]
  double pitch = 0;                ///< [m/rad]; +inf for a pure translation / couple
  double magnitude = 0;            ///< |ω| of a twist or |f| of a wrench (|v| or |m| if inf pitch)

  /// True when the screw has infinite pitch.
  bool infinite_pitch() const { return pitch == std::numeric_limits<double>::infinity(); }
};

/// Unit twist (v; ω) about the line through `point` along `direction` with pitch `pitch`, about
/// `reference` (all base frame, m): ω = n, v = (point − reference) × n + h n.
/// \param direction any non-zero length; \param pitch [m/rad], 0 for a revolute joint.
Twist twist_about_line(const Vec3& point, const Vec3& direction, double pitch = 0,
                       const Vec3& reference = Vec3::Zero());

/// Unit translation twist (n; 0) along `direction` (a prismatic joint).
Twist translation_twist(const Vec3& direction);

/// Unit wrench (f; m) along the line through `point` along `direction` with pitch `pitch`, about
/// `reference`: f = n, m = (point − reference) × n + h n. Pitch 0 is a pure force.
Wrench wrench_along_line(const Vec3& point, const Vec3& direction, double pitch = 0,
                         const Vec3& reference = Vec3::Zero());

/// Unit couple (0; n).
Wrench couple(const Vec3& direction);

/// The screw (line, pitch, magnitude) of a twist (v; ω) about `reference`. A twist with
/// |ω| <= tol·|v| is a pure translation (infinite pitch). Throws Error for the zero twist.
Screw screw_of_twist(const Twist& t, const Vec3& reference = Vec3::Zero(), double tol = 1e-12);

/// The screw (line, pitch, magnitude) of a wrench (f; m) about `reference`. A wrench with
/// |f| <= tol·|m| is a pure couple (infinite pitch). Throws Error for the zero wrench.
Screw screw_of_wrench(const Wrench& w, const Vec3& reference = Vec3::Zero(), double tol = 1e-12);

/// A wrench (f; m) about point A expressed about point B (same frame).
Wrench wrench_at_point(const Wrench& w_at_A, const Vec3& A, const Vec3& B);

/// A twist (v; ω) at point A expressed at point B (same frame).
Twist twist_at_point(const Twist& t_at_A, const Vec3& A, const Vec3& B);

/// Change of frame and reference point of a twist: `t_old` is expressed in frame "old" at its
/// origin; `T_old_new` places frame "new" in "old". Returns the twist in "new" at its origin:
/// t_new = Ad(T_old_new)⁻¹ t_old.
Twist twist_to_frame(const Twist& t_old, const RigidTransform& T_old_new);

/// Change of frame and reference point of a wrench (see twist_to_frame):
/// w_new = Ad(T_old_new)ᵀ w_old (equal power).
Wrench wrench_to_frame(const Wrench& w_old, const RigidTransform& T_old_new);

/// Change of frame and reference point of a 6×6 stiffness (Gu 2020 §6): K_new = Adᵀ K_old Ad with
/// Ad = adjoint(T_old_new). \param K_old stiffness in frame "old" about its origin (twist →
/// wrench); \return the same stiffness in frame "new" about its origin.
Mat6 stiffness_to_frame(const Mat6& K_old, const RigidTransform& T_old_new);

/// Change of frame and reference point of a 6×6 compliance: C_new = Ad⁻¹ C_old Ad⁻ᵀ.
Mat6 compliance_to_frame(const Mat6& C_old, const RigidTransform& T_old_new);

/// A basis of the screws reciprocal to a screw system.
struct ReciprocalBasis {
  MatX basis;            ///< 6 × (6 − rank), orthonormal columns (Euclidean)
  int rank = 0;          ///< numerical rank of the input system
  VecX singular_values;  ///< of the input system, descending
};

/// Wrenches reciprocal to every twist in `twists` (6 × n columns, (v; ω) about one reference
/// point): the null space of twistsᵀ by SVD. Singular values below `rel_tol`·σ_max count as zero; a
/// singular value in the grey zone (rel_tol, 1e3·rel_tol]·σ_max throws SolverError because the
/// rank is then ambiguous (the pose is close to a singularity of the joint system).
/// An empty system (n = 0) returns the identity basis (rank 0).
ReciprocalBasis reciprocal_wrenches(const MatX& twists, double rel_tol = 1e-10);

/// Twists reciprocal to every wrench in `wrenches` (6 × n, (f; m)): the same null space, since the
/// product is the plain dot product. Same tolerance rules as reciprocal_wrenches.
ReciprocalBasis reciprocal_twists(const MatX& wrenches, double rel_tol = 1e-10);

}  // namespace stiffx::analytic
