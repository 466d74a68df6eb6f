#pragma once
/// \file
/// The rows of the overall Jacobian (overall_jacobian.hpp) of one elastic limb: its stiffness on
/// the platform, W (Wᵀ C W)⁻¹ Wᵀ, written as Σ kᵢ wᵢ wᵢᵀ over the eigenvectors of Wᵀ C W. With
/// M = Wᵀ C W = Q Λ Qᵀ the rows are wᵢ = W qᵢ with kᵢ = 1/λᵢ, rescaled to the papers' unit
/// wrenches (|f| = 1 for a force-type row, else |m| = 1) — the K = Jᵀ k J form of Zhang 2018
/// eq 26, Song 2020 eq 20, Gu 2020 eq 33, with rows that need not be pure forces or couples.
#include <vector>

#include "analytic/elastic_limb.hpp"
#include "analytic/limb_wrench_basis.hpp"
#include "analytic/overall_jacobian.hpp"

namespace stiffx::analytic {

/// The eigen-rows of a limb.
/// \param limb  the limb (its name labels the rows: "<name> force" / "<name> couple")
/// \param basis its wrench basis about the reference point (compute_limb_wrench_basis)
/// \param M     basis.wrenches.cols() square compliance Wᵀ C W (limb_compliance)
/// \return one row per column of basis.wrenches, about the same reference point; a row is
///         flagged `actuation` when it does work on an actuated twist (|tᵀ w| > 1e-6).
/// Throws SolverError naming the limb if M is not positive definite (a wrench of the system
/// meets no compliance, e.g. every component of the limb is rigid).
std::vector<LimbWrench> limb_eigen_rows(const ElasticLimb& limb, const LimbWrenchBasis& basis,
                                        const MatX& M);

}  // namespace stiffx::analytic
