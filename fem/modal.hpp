#pragma once
/// \file
/// Natural frequencies and mode shapes of an FE model (docs/architecture.md, "FE modelling",
/// modal): K φ = ω² M φ on the reduced dofs (u = T q; Tᵀ K T and Tᵀ M T), the n lowest modes by
/// shift-invert Lanczos (Spectra's SymGEigsShiftSolver) over one CHOLMOD factorization of
/// K − σM (factor once, solve many: every Lanczos step is one solve with that factor).
///
/// The shift σ ≤ 0 keeps K − σM positive definite, so the Cholesky factor exists: σ = 0 (the
/// default) factors K itself, a model that statics accepts; a free structure (rigid-body modes,
/// allow_zero_modes) needs σ < 0. Mechanisms and idle modes are diagnosed exactly as in statics
/// (fem/mechanism.hpp): a mechanism is refused by name (SingularStiffness), an idle leg spin is
/// suppressed and listed. A model without mass is refused (InputError), never given zeros.
#include <string>
#include <vector>

#include "fem/cholmod_solver.hpp"
#include "fem/constraints.hpp"
#include "fem/dof_map.hpp"
#include "fem/element/beam_mass.hpp"
#include "fem/mechanism.hpp"
#include "fem/model.hpp"
#include "fem/reduced_assembly.hpp"

namespace stiffx::fem {

/// Options of compute_modes.
struct ModalOptions {
  int n_modes = 10;    ///< number of lowest modes wanted (≥ 1)
  double shift = 0.0;  ///< σ [rad²/s²], ≤ 0 (K − σM must be positive definite)
  MassOptions mass;    ///< element mass formulation
  /// Run the mechanism diagnosis (SingularStiffness for a mechanism, idle modes suppressed).
  /// Off for a deliberately free structure (with allow_zero_modes and σ < 0).
  bool diagnose_mechanisms = true;
  MechanismOptions mechanism;  ///< its options (reference_node: see MechanismOptions)
  /// Accept (near-)zero eigenvalues (rigid-body modes of a free structure); otherwise a mode
  /// with ω² ≤ zero_mode_tolerance · max ω² is a SingularStiffness.
  bool allow_zero_modes = false;
  double zero_mode_tolerance = 1e-10;  ///< relative, see allow_zero_modes
  /// Lanczos convergence tolerance on the Ritz values (Spectra's tol) and iteration cap.
  double tolerance = 1e-12;
  int max_iterations = 1000;
  int ncv = 0;  ///< Lanczos basis size (0: min(n, max(2·n_modes + 1, n_modes + 20)))
  /// Each mode's normwise backward error ‖Kφ − ω²Mφ‖∞ / ((‖K‖∞ + ω²‖M‖∞) ‖φ‖∞) must stay below
  /// this (SolverError otherwise): backward-stable Cholesky and a converged Lanczos give ~1e-14.
  double residual_tolerance = 1e-8;
  /// Models with at least this many reduced dofs are ordered by METIS on the node graph.
  int node_ordering_min_dofs = 20000;
  int n_threads = 0;  ///< assembly threads (0: as reduced_assembly)
  /// When fewer reduced dofs carry mass than the Lanczos basis would hold (massless legs on a
  /// rigid platform: six), Lanczos cannot run on M; the problem is then condensed exactly onto
  /// those dofs (one multi-column solve with the factor, then a dense generalized
  /// eigenproblem; its error grows as cond(K)·ε with their number). −1 = that automatic rule;
  /// ≥ 0 = condense when at most this many dofs carry mass.
  int dense_max_massive_dofs = -1;
  double dense_max_entries = 2e7;  ///< …and when n_reduced × n_massive stays below this
};

/// Wall times [s].
struct ModalTimings {
  double diagnose = 0, constraints = 0, assemble_K = 0, assemble_M = 0, reduce_M = 0, analyze = 0,
         factorize = 0, eigen = 0, total = 0;
};

/// Results and workspace of compute_modes.
struct ModalData {
  std::vector<double> omega2;        ///< ω² [rad²/s²], ascending
  std::vector<double> frequency_hz;  ///< f = √ω² / 2π [Hz] (0 for a zero mode)
  /// Mode shapes, full dofs (n_full × n_modes), mass-normalized: φᵀ M φ = 1 [1/√kg].
  MatX shapes;
  std::vector<double> residual;  ///< per mode, the normwise backward error (ModalOptions)
  DofMap dofs;                   ///< full dof numbering
  Reduction reduction;           ///< u_full = T q
  MechanismReport mechanisms;    ///< zero-mode count and suppressed idle modes
  SparseMatrix M_full;           ///< full mass (for energies and effective masses)
  SparseMatrix M_reduced;        ///< Tᵀ M T
  ReducedPattern assembly;       ///< reduced stiffness Tᵀ K T (upper)
  int n_reduced_dofs = 0;
  int n_iterations = 0;             ///< Lanczos restarts
  bool dense_condensation = false;  ///< solved by exact condensation onto the massive dofs
  int n_operations = 0;             ///< solves with the factor of K − σM
  CholmodStats solver_stats;        ///< of the factorization of K − σM
  ModalTimings seconds;
  CholmodSolver solver;  ///< workspace
};

/// Computes the options.n_modes lowest modes of `model`.
/// \throws InputError for a bad model or options, or a model without mass;
///         SingularStiffness for a mechanism (or a zero mode without allow_zero_modes);
///         SolverError if Lanczos does not converge or a residual is too large.
void compute_modes(const Model& model, const ModalOptions& options, ModalData& data);

/// Effective modal masses about `point` [kg, kg·m²]: per mode i (row) and direction j
/// (column, [x y z θx θy θz] base frame), (φ_iᵀ M R_j)² for mass-normalized φ_i, R the
/// rigid-body modes about point (fem/mass_assembly.hpp). Summed over all modes they give the
/// diagonal of the rigid-body mass.
MatX effective_modal_masses(const Model& model, const ModalData& data, const Vec3& point);

}  // namespace stiffx::fem
