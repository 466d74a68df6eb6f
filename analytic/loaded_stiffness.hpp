#pragma once
/// \file
/// The loaded (tangent) stiffness of the platform under an external wrench:
///
///   K_t = Jᵀ k J + K_G (+ K_load for a follower load).
///
/// Convention (shared with the beam FE model): K_t := ∂w/∂δx, where w(x) is the external wrench
/// (force at the reference point P, moment about P, base-frame components, [Fx Fy Fz Mx My Mz])
/// that holds the platform at pose x, with δx = (δp, δθ), p' = p + δp, R' = exp([δθ]×) R, dof
/// order [x y z θx θy θz]. P moves with the platform.
///
/// The limbs' intensities are their elastic loads (limb_loads.hpp), at the given geometry.
/// K_G is the change of the limbs' wrench systems at fixed intensities, by one of two routes:
///  - two-force legs (S…S, U…S, S-P-S; the only transmitted wrench is the force t u along the
///    line from the base joint B to the platform joint A, u = (A − B)/L, tension t > 0), closed
///    form with r = A − P:
///      string term  t/L [I; [r]×] (I − u uᵀ) [I, −[r]×]   (the leg's line turning about B),
///      rigid-arm    t [0 0; 0 [u]×[r]×]                 (the arm r turning with the platform:
///                   second-order displacement θ×r + ½θ×(θ×r) of the joint point);
///  - general limbs: the serial-chain loaded mode (chain_hessian.hpp), summed over the limbs.
/// The rigid-arm term [u]×[r]× = r uᵀ − (u·r) I is not symmetric: summed over the legs its
/// antisymmetric part is −½[m]× with m = Σ t r × u, the applied moment about P. So under a dead
/// moment m, K_t − K_tᵀ = −[m]× (rotation block only; established against finite differences of
/// a spring model in tests/analytic/loaded_stiffness_test.cpp). A pure force leaves K_t
/// symmetric.
///
/// Follower load (its components fixed in the platform frame, applied at P): the load turns with
/// the platform, δf = δθ × f, δm = δθ × m, and the tangent of the loaded system is
/// ∂(w_limbs − w_load)/∂x: K_load = [0 [f]×; 0 [m]×]; the skew part of K_t's rotation block
/// is then −½[m]× + [m]× = +½[m]×.
#include <vector>

#include "analytic/screw_model.hpp"
#include "core/types.hpp"

namespace stiffx::analytic {

/// How the applied wrench behaves when the platform moves.
enum class LoadFollowing {
  dead,      ///< fixed in the base frame (gravity, a test rig's cable)
  follower,  ///< fixed in the platform frame (a tool's reaction)
};

/// The loaded stiffness at one pose and load; every 6×6 is about P, base frame, twist (v; ω)
/// [m, rad] → wrench (f; m) [N, N·m].
struct LoadedStiffness {
  Mat6 K = Mat6::Zero();               ///< unloaded Jᵀ k J (screw model)
  Mat6 K_G = Mat6::Zero();             ///< load-induced term of the limbs (fixed intensities)
  Mat6 K_load = Mat6::Zero();          ///< the load's own term: 0 (dead) or [0 [f]×; 0 [m]×]
  Mat6 K_t = Mat6::Zero();             ///< K + K_G + K_load
  Mat6 K_string = Mat6::Zero();        ///< two-force route only: Σ string terms (symmetric)
  Mat6 K_arm = Mat6::Zero();           ///< two-force route only: Σ rigid-arm terms; K_G = sum
  std::vector<Wrench> limb_wrenches;   ///< per limb: the wrench it carries about P [N, N·m]
  std::vector<double> axial_forces;    ///< two-force route: leg tension t [N] (< 0 compression)
  Twist displacement = Twist::Zero();  ///< K⁻¹ w [m, rad]
};

/// One two-force leg: joint centres at the pose and its tension.
struct TwoForceLeg {
  Vec3 base_point = Vec3::Zero();      ///< B, base frame [m]
  Vec3 platform_point = Vec3::Zero();  ///< A, base frame [m]
  double axial_force = 0;              ///< t, tension > 0 [N]
};

/// String term of one leg about `reference` (P): t/L [I; [r]×] (I − u uᵀ) [I, −[r]×].
Mat6 two_force_string_term(const TwoForceLeg& leg, const Vec3& reference);

/// Rigid-arm term of one leg about `reference` (P): t [0 0; 0 [u]×[r]×], r = A − P.
Mat6 two_force_arm_term(const TwoForceLeg& leg, const Vec3& reference);

/// The follower load's term [0 [f]×; 0 [m]×] for `applied` (f; m) about P.
Mat6 follower_load_term(const Wrench& applied);

/// Closed-form route: every limb must be a two-force leg (its first and last joint points are B
/// and A, and its wrench system is the one force along AB). Throws InputError naming a limb that
/// is not, SingularStiffness for a mechanism (compute_limb_loads).
/// \param applied (f; m) [N, N·m] about model.reference_point, base frame
LoadedStiffness loaded_stiffness_two_force(const ScrewModel& model, const Wrench& applied,
                                           LoadFollowing load = LoadFollowing::dead);

/// General route: K_G = Σ limb_geometric_stiffness (chain_hessian.hpp) over the limbs, for any
/// limb whose free and compliant joint components span the six platform motions.
LoadedStiffness loaded_stiffness_general(const ScrewModel& model, const Wrench& applied,
                                         LoadFollowing load = LoadFollowing::dead);

}  // namespace stiffx::analytic
