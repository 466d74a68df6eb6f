#pragma once
/// \file
/// Stage "modal" (docs/architecture.md, "Data flow", modal): natural frequencies and mode shapes
/// of the built models at a pose. Analytic: the rigid platform on the limbs' static stiffness,
/// eig(K_analytic, M_platform) — six modes, massless limbs. Beam and solid: the built FE model
/// (not changed: a copy gets the masses) with the platform's rigid mass at its reference node and
/// the materials' densities, the lowest N modes by fem::compute_modes. Each FE mode is paired
/// with an analytic mode by the MAC of the platform twists (mass-weighted by the platform mass),
/// cluster by cluster (modes within kClusterTolerance: the subspace MAC), and called a platform
/// mode when the platform holds at least kPlatformEnergyFloor of its kinetic energy (a limb mode
/// gets no MAC). The analytic estimate is also re-solved with the legs' Rayleigh mass.
#include "crossval/results.hpp"

namespace stiffx::crossval {

/// Number of modes the run asks for: options.modes if ≥ 0, else the case's modal.modes.
int modal_mode_count(const Case& c, const RunOptions& opt);

/// The platform's rigid mass (platform + the point masses it carries; not those on limb joints)
/// about the reference point, base frame, at placement `pl`.
Mat6 platform_mass_matrix(const Case& c, const Placement& pl);

/// Rayleigh's leg mass: the share of each leg's mass that moves with its platform joint, as a
/// rigid point mass there, about the reference point (base frame). A leg pinned at its base joint
/// whose points move at (s/L) times the platform joint's velocity (s from the base joint: a rigid
/// rotation about the base plus a uniform axial strain) has kinetic energy ½ (Σ ρA (s₂³ − s₁³) /
/// (3L²)) v² over its segments [s₁, s₂]: m_leg/3 for a uniform leg; a point mass on a limb joint
/// at s adds m (s/L)². \param total_kg optional, receives Σ of the lumped masses.
Mat6 rayleigh_leg_mass(const Case& c, const Placement& pl, double* total_kg = nullptr);

/// Fills pose.modal for the models built at the pose (pose.analytic, pose.beam_model,
/// pose.solid_model). A model whose modal solve fails is unavailable with the reason.
/// \throws InputError when modes are asked but the case gives no platform mass (never zeros).
void compute_modal(const Case& c, const RunOptions& opt, PoseRun& pose);

}  // namespace stiffx::crossval
