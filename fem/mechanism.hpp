#pragma once
/// \file
/// Mechanism diagnosis before the solve (docs/architecture.md, "FE modelling").
///
/// A zero-energy motion of the flexible model strains no element, so every connected group of
/// elements — a *body*, connected through beams, solids, rigid and distributing couplings — moves
/// rigidly. The zero-energy modes are therefore exactly the null space of a small dense system
/// with one twist (6 dofs) per body and one row per rigid or spring component of every connector
/// and per fixed dof of every support. Its SVD gives them. A null twist of one body alone that
/// spins it about the line through its two joint points is an *idle mode* (a spherical–spherical
/// leg spinning): it is suppressed by making that rotation of one of its joints rigid, and
/// reported. Anything else is a mechanism and throws SingularStiffness.
///
/// A pose far from every singularity is settled without the SVD (a sweep evaluates thousands):
/// the idle spins are found by their residual ‖A t‖ alone, and a Cholesky factorization of
/// AᵀA − μI, with μ = m² trace(AᵀA) and m = 1e4 · tolerance, succeeding proves σ_min(A) > m
/// σ_max(A) for the system with the suppressions (trace(AᵀA) ≥ σ_max², and m² is 1e4 above the Gram
/// matrix's round-off). That is the SVD's own verdict with 1e4 to spare, so the report (idle
/// modes, zero-mode count) is the SVD's. Anything less certain (the Cholesky fails, or a spin's
/// residual lies within 1e3 of the tolerance) takes the SVD, whose report and error message are
/// those of the full diagnosis.
#include <string>
#include <vector>

#include "fem/constraints.hpp"
#include "fem/model.hpp"

namespace stiffx::fem {

/// Bodies of a model: connected groups of nodes.
struct BodyPartition {
  std::vector<int> body_of_node;  ///< per node
  int n_bodies = 0;
};

/// Groups nodes connected by beams, superelements, solids, rigid and distributing couplings
/// (connectors and supports do not connect). Every node belongs to exactly one body.
BodyPartition compute_bodies(const Model& model);

/// Result of the diagnosis.
struct MechanismReport {
  BodyPartition bodies;
  int n_zero_modes = 0;                   ///< zero-energy modes before suppression
  std::vector<IdleModeSuppression> idle;  ///< idle modes found and how each is suppressed
  /// Of the scaled rigid-body system, descending; empty when the rank certificate settled the
  /// diagnosis (`certified`).
  std::vector<double> singular_values;
  bool certified = false;  ///< settled by the rank certificate, without the SVD
};

/// Options of the diagnosis.
struct MechanismOptions {
  /// A singular value below tolerance · σ_max counts as zero (the system is scaled to be
  /// dimensionless with the model size, so this is a relative rank tolerance).
  double tolerance = 1e-9;
  bool suppress_idle_modes = true;  ///< false: an idle mode is an error too
  /// A node whose body must never be treated as idle (the platform reference node: a platform
  /// turning about the line through two of its joints is a real mechanism). −1 = none;
  /// compute_platform_stiffness sets it.
  int reference_node = -1;
  /// Settle a pose far from any singularity by the rank certificate (no SVD; see the file
  /// comment). false: always the SVD.
  bool rank_certificate = true;
};

/// Diagnoses the model. Returns the idle modes to suppress (pass them to
/// build_model_constraints). Throws SingularStiffness naming the joints adjacent to the moving
/// bodies and the twist of the free motion, if a real mechanism remains.
MechanismReport diagnose_mechanisms(const Model& model, const MechanismOptions& options = {});

}  // namespace stiffx::fem
