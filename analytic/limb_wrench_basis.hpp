#pragma once
/// \file
/// The transmitted wrench system of an elastic limb (elastic_limb.hpp): the wrenches the limb
/// can carry with its actuators locked are those reciprocal to every passive joint twist; the
/// constraint wrenches among them are reciprocal to the actuated twists as well. Both are null
/// spaces taken by reciprocal_wrenches (screw.hpp), so a pose near a singularity of the joint
/// system, where the rank is ambiguous, throws instead of silently picking a rank.
///
/// Unlike compute_limb_wrenches (limb.hpp), no geometric basis is chosen: the exact model
/// K = W (Wᵀ C W)⁻¹ Wᵀ does not depend on the basis of the span of W.
#include <vector>

#include "analytic/elastic_limb.hpp"
#include "core/types.hpp"

namespace stiffx::analytic {

/// A limb's joint twists and transmitted wrench basis about one reference point (base frame).
struct LimbWrenchBasis {
  MatX passive_twists;              ///< 6 × n unit passive twists (v; ω), joint order
  std::vector<int> twist_joint;     ///< index in ElasticLimb::joints of each passive twist column
  MatX actuated_twists;             ///< 6 × n_a unit actuated twists, one per actuated joint
  std::vector<int> actuated_joint;  ///< joint index of each actuated twist column
  /// 6 × m orthonormal (Euclidean) basis (f; m) of the wrenches reciprocal to every passive
  /// twist: constraint and actuation wrenches together (m = 6 − rank of passive_twists).
  MatX wrenches;
  int n_constraints = 0;  ///< 6 − rank of [passive_twists actuated_twists]
};

/// Twists and transmitted wrenches of `limb` about `reference` (base frame, m).
/// \param rel_tol relative singular-value threshold of both ranks (see reciprocal_wrenches)
/// Throws SolverError when a rank is ambiguous (the pose is near a singularity of the limb's
/// joint system) and InputError for a bad actuated component.
LimbWrenchBasis compute_limb_wrench_basis(const ElasticLimb& limb, const Vec3& reference,
                                          double rel_tol = 1e-10);

}  // namespace stiffx::analytic
