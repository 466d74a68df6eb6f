#pragma once
/// \file
/// Natural modes of a rigid platform on the limbs' static stiffness (docs/architecture.md,
/// "Modal"): K φ = ω² M φ with the 6×6 platform stiffness K and the platform's rigid-body mass
/// M, both about the same reference point in the same frame. The limbs are massless in this
/// model (their mass is not in M); the optional Rayleigh correction lumps a stated share of each
/// limb's mass at its platform joint, which is added to M by the caller (it is a rigid mass on
/// the platform).
#include "core/types.hpp"

namespace stiffx::analytic {

/// The six modes of a rigid platform.
struct RigidPlatformModes {
  Vec6 omega2 = Vec6::Zero();        ///< ω² [rad²/s²], ascending
  Vec6 frequency_hz = Vec6::Zero();  ///< √ω² / 2π [Hz]
  Mat6 twists = Mat6::Zero();        ///< column i: mode i's platform twist (v; ω), φᵀ M φ = 1
};

/// Solves K φ = ω² M φ (generalized symmetric-definite, 6×6).
/// \param K platform stiffness [N/m, N, N·m/rad], about the reference point, base frame; SPD
/// \param M platform rigid-body mass about the same point, same frame [kg, kg·m, kg·m²]; SPD
/// \throws InputError if M is not positive definite; SingularStiffness if K is not.
RigidPlatformModes compute_rigid_platform_modes(const Mat6& K, const Mat6& M);

/// 6×6 rigid-body mass about `point` of a body of mass m [kg] with centre of mass `com` and
/// inertia J_c about it (all base frame, [m], [kg·m²]): [[m I, −m[c]×], [m[c]×, J_c − m[c]×²]],
/// c = com − point.
Mat6 rigid_body_mass_about(double m, const Vec3& com, const Mat3& J_c, const Vec3& point);

}  // namespace stiffx::analytic
