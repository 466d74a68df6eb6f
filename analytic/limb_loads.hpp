#pragma once
/// \file
/// The load each limb carries when an external wrench is applied to the platform: the elastic
/// distribution of the screw model (screw_model.hpp). The platform twist is δx = K⁻¹ w and limb L
/// carries w_L = W_L (W_Lᵀ C_L W_L)⁻¹ W_Lᵀ δx, so Σ_L w_L = w. For a non-redundant mechanism this
/// is the unique static solution; for an over-constrained or redundantly actuated one it is the
/// distribution the limbs' compliances give (never a pseudo-inverse of the wrench system).
/// These are the intensities of the loaded-mode stiffness (loaded_stiffness.hpp).
#include <vector>

#include "analytic/screw_model.hpp"
#include "core/types.hpp"

namespace stiffx::analytic {

/// The limb loads of one applied wrench.
struct LimbLoads {
  ScrewModelData model;  ///< the unloaded screw model at the pose (K, wrench bases)
  /// Small platform twist (v; ω) at the reference point [m, rad], base frame: K⁻¹ w.
  Twist displacement = Twist::Zero();
  /// Per limb (model order): the part of the applied wrench it carries, (f; m) [N, N·m] about
  /// the reference point, base frame; the limb's joints and links see this wrench.
  std::vector<Wrench> limb_wrenches;
};

/// Limb loads under `applied` (f; m) [N, N·m] about model.reference_point, base frame.
/// Throws SingularStiffness (naming the free twist and the joints that move) for a mechanism,
/// SolverError when K cannot be solved to 1e-9 relative residual, InputError for a non-finite
/// wrench.
LimbLoads compute_limb_loads(const ScrewModel& model, const Wrench& applied);

}  // namespace stiffx::analytic
