#pragma once
/// \file
/// The overall-Jacobian stiffness model shared by every mechanism: each limb transmits a set of
/// unit wrenches (actuation and constraint wrenches) to the platform, each with the stiffness of
/// its chain along it, and K = Jᵀ k J (Zhang 2018 eq 26, Song 2020 eq 20, Gu 2020 eq 33).
///
/// With stiffx's orderings — twist (v; ω), wrench (f; m) — the reciprocal product of a twist and a
/// wrench is their plain dot product, so the deformation of chain i under a platform twist t is
/// δᵢ = wᵢᵀ t and the wrench it returns is kᵢ δᵢ wᵢ: K = Σ kᵢ wᵢ wᵢᵀ = Jᵀ diag(k) J with rows wᵢᵀ.
#include <string>
#include <vector>

#include "core/types.hpp"

namespace stiffx::analytic {

/// One row of the overall Jacobian.
struct LimbWrench {
  /// Unit wrench (f; m) about the platform reference point, base frame: |f| = 1 for a force-type
  /// wrench (then k is in N/m), or f = 0 and |m| = 1 for a couple (then k is in N·m/rad).
  Wrench wrench = Wrench::Zero();
  double stiffness = 0;    ///< chain stiffness along the wrench [N/m or N·m/rad], > 0
  std::string label;       ///< e.g. "limb 2 actuation", "limb 1 constraint couple about x"
  bool actuation = false;  ///< true for an actuation wrench, false for a constraint wrench
};

/// The rows of the overall Jacobian at one pose, about `reference_point` (base frame, m).
struct OverallJacobian {
  std::vector<LimbWrench> rows;
  Vec3 reference_point = Vec3::Zero();
};

/// The n×6 Jacobian J whose row i is rows[i].wrenchᵀ.
MatX jacobian_matrix(const OverallJacobian& J);

/// The diagonal chain stiffness vector k (n).
VecX chain_stiffness(const OverallJacobian& J);

/// K = Jᵀ diag(k) J, 6×6, base frame, about J.reference_point; maps a twist (v; ω) [m, rad] to
/// the wrench (f; m) [N, N·m].
Mat6 overall_stiffness(const OverallJacobian& J);

}  // namespace stiffx::analytic
