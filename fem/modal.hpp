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
  /// Each mode's relative residual ‖Kφ − λMφ‖₂ / (λ ‖Mφ‖₂) must stay below this (SolverError
  /// otherwise). Unlike the backward error it bounds the eigenvalue: for M = m·I exactly
  /// |λ − λ_true| / λ ≤ ρ (Bauer–Fike for the symmetric K/m), i.e. the frequency to ρ/2; for a
  /// general M the same holds in the M⁻¹ norm, ‖r‖_{M⁻¹} ≤ ‖r‖₂ / √μ_min(M), so the 2-norm form
  /// is an estimate. 1e-6 keeps the frequencies to ~5e-7, far inside every cross-validation
  /// tolerance; a converged Lanczos gives 1e-16 … 7.4e-9 here (the largest: the solid models,
  /// Zhang and Stewart; tests/fem/modal_test.cpp, tests/crossval/stages/modal_test.cpp).
  /// Rigid-body modes (allow_zero_modes, |λ| ≤ 1e-6 · max λ) are not gated by it (reported 0).
  double relative_residual_tolerance = 1e-6;
  /// After the solve, count the eigenvalues below σ = λ_N (1 + sturm_margin) by the inertia of
  /// K − σM (Sylvester): a count other than the modes found means a mode was missed and is a
  /// SolverError naming the counts. The margin 1e-6 sits far above the Ritz values' error
  /// (tolerance 1e-12) and below the split of a physical pair (the Stewart solid's degenerate
  /// pair: 5.5e-6). When the count exceeds the modes found, a second count at λ_N (1 − margin)
  /// tells a cut cluster (λ_{N+1} within the margin of λ_N: an exactly degenerate pair of a
  /// symmetric model, its partner simply not asked for; passed, the partners are reported) from
  /// a missed mode below (failed).
  bool sturm_check = true;
  double sturm_margin = 1e-6;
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

/// The Sturm count of compute_modes: the inertia of K − σM on the reduced dofs.
struct SturmCount {
  bool computed = false;  ///< false when not asked (ModalOptions::sturm_check) or no λ_N > 0
  double sigma = 0;       ///< σ [rad²/s²]
  long negative = 0;      ///< negative pivots of K − σM = eigenvalues of (K, M) below σ
  long zero = 0;          ///< zero pivots (count not conclusive)
  int found = 0;          ///< modes found below σ
  /// Eigenvalues in [λ_N (1 − margin), σ) not among those found: partners of the last mode in a
  /// cluster cut by N (counted at λ_N (1 − margin), where every eigenvalue was found); 0 when the
  /// first count matches.
  long cut_cluster_partners = 0;
  bool missed = false;  ///< an eigenvalue below the last found cluster was not found
  double seconds = 0;   ///< wall time of the LDLᵀ factorization(s)
  /// Every eigenvalue below σ was found, but for partners of a cluster cut at the last mode.
  bool passed() const { return computed && zero == 0 && !missed; }
};

/// Results and workspace of compute_modes.
struct ModalData {
  std::vector<double> omega2;        ///< ω² [rad²/s²], ascending
  std::vector<double> frequency_hz;  ///< f = √ω² / 2π [Hz] (0 for a zero mode)
  /// Mode shapes, full dofs (n_full × n_modes), mass-normalized: φᵀ M φ = 1 [1/√kg].
  MatX shapes;
  std::vector<double> residual;  ///< per mode, the normwise backward error (ModalOptions)
  /// Per mode, the relative residual ‖Kφ − λMφ‖₂ / (λ ‖Mφ‖₂) (ModalOptions); 0 for a zero mode.
  std::vector<double> relative_residual;
  SturmCount sturm;            ///< the check that no mode below the last one was missed
  DofMap dofs;                 ///< full dof numbering
  Reduction reduction;         ///< u_full = T q
  MechanismReport mechanisms;  ///< zero-mode count and suppressed idle modes
  SparseMatrix M_full;         ///< full mass (for energies and effective masses)
  SparseMatrix M_reduced;      ///< Tᵀ M T
  ReducedPattern assembly;     ///< reduced stiffness Tᵀ K T (upper)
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
///         SolverError if Lanczos does not converge, a residual is too large or the Sturm
///         count finds more eigenvalues below the last mode than modes found (data is then
///         filled, data.sturm says what was counted).
void compute_modes(const Model& model, const ModalOptions& options, ModalData& data);

/// Sturm count for the eigenvalues `omega2` (of data's reduced K and M, as compute_modes leaves
/// them): σ = max(omega2) (1 + margin), the negative pivots of the LDLᵀ of K − σM against the
/// number of omega2 below σ; if more, again at max(omega2) (1 − margin) to tell a cut cluster from
/// a missed mode. Not computed (computed = false) when max(omega2) ≤ 0.
SturmCount sturm_count(const ModalData& data, const std::vector<double>& omega2, double margin);

/// \throws SolverError naming σ and the counts when a computed count did not pass (a missed mode
/// or a zero pivot); what compute_modes does with its own count.
void check_sturm(const SturmCount& s);

/// Effective modal masses about `point` [kg, kg·m²]: per mode i (row) and direction j
/// (column, [x y z θx θy θz] base frame), (φ_iᵀ M R_j)² for mass-normalized φ_i, R the
/// rigid-body modes about point (fem/mass_assembly.hpp). Summed over all modes they give the
/// diagonal of the rigid-body mass.
MatX effective_modal_masses(const Model& model, const ModalData& data, const Vec3& point);

}  // namespace stiffx::fem
