#pragma once
/// \file
/// 6×6 stiffness of a platform (reference) node of an FE model (docs/architecture.md, "FE
/// modelling"): six unit wrenches at the node, solved in one call, give the compliance C (base
/// frame, about the node); K = C⁻¹. The alternative path — six unit twists of the node with every
/// other dof free (the Schur complement of the reduced K) — gives K directly. Both are computed and
/// must agree.
#include <string>
#include <vector>

#include "fem/cholmod_solver.hpp"
#include "fem/constraints.hpp"
#include "fem/dof_map.hpp"
#include "fem/mechanism.hpp"
#include "fem/model.hpp"
#include "fem/reduced_assembly.hpp"

namespace stiffx::fem {

/// Options of compute_platform_stiffness.
struct PlatformStiffnessOptions {
  bool twist_path = true;           ///< also compute K by the unit-twist path
  bool diagnose_mechanisms = true;  ///< run diagnose_mechanisms before the solve
  MechanismOptions mechanism;       ///< its options
  /// Normwise backward error ‖K q − f‖∞ / (‖K‖∞‖q‖∞ + ‖f‖∞) above which the solve is rejected
  /// (SolverError). Backward-stable Cholesky gives ~1e-16·n^½ independent of cond(K); 1e-8 only
  /// trips on a real failure of the factor.
  double residual_tolerance = 1e-8;
  /// Iterative-refinement steps (one multi-RHS solve with the existing factor each) allowed
  /// before a residual above residual_tolerance is rejected.
  int max_refinement_steps = 3;
  /// Relative asymmetry of the 6×6 C above which it is rejected (SolverError).
  double symmetry_tolerance = 1e-8;
  /// Models with at least this many reduced dofs are ordered by METIS on the node graph
  /// (CholmodSolver::analyze with dof groups); smaller ones by CHOLMOD's default strategy.
  int node_ordering_min_dofs = 20000;
  /// Assembly threads (0: hardware concurrency, at most 8).
  int n_threads = 0;
};

/// Wall times [s] of the stages.
struct PlatformStiffnessTimings {
  double diagnose = 0, constraints = 0;
  double pattern = 0;   ///< reduced dof lists, sparsity pattern and colouring of the elements
  double assemble = 0;  ///< element matrices added into the reduced upper triangle
  double analyze = 0, factorize = 0, solve = 0, twist_path = 0, total = 0;
};

/// Results and workspace. Keep one per model topology and pass it again for the next pose: the
/// solver keeps its symbolic analysis when the sparsity pattern is unchanged.
struct PlatformStiffnessData {
  int reference_node = -1;
  Vec3 reference_point = Vec3::Zero();  ///< position of the reference node [m], base frame
  Mat6 C = Mat6::Zero();  ///< compliance, base frame, about reference_point [m/N, rad/(N·m)…]
  Mat6 K = Mat6::Zero();  ///< K = C⁻¹, symmetrized, base frame, about reference_point
  Mat6 K_twist = Mat6::Zero();  ///< K from the unit-twist path (zero if not computed)
  /// Full displacement fields (n_full × 6) of the six unit-wrench load cases [Fx Fy Fz Mx My Mz]
  /// = 1 N or 1 N·m, in full dof order (for VTK output and section forces).
  MatX displacements;
  int n_full_dofs = 0;
  int n_reduced_dofs = 0;
  DofMap dofs;                      ///< full dof numbering of the model
  Reduction reduction;              ///< u_full = T q used for the solve
  ReducedPattern assembly;          ///< pattern and values of the reduced stiffness Tᵀ K T
  double residual = 0;              ///< max normwise backward error of the 6 load cases
  int refinement_steps = 0;         ///< iterative-refinement steps taken in the last solve
  double asymmetry_C = 0;           ///< relative_asymmetry(C) before symmetrization
  double twist_path_deviation = 0;  ///< max |K_twist − K| / max |K| (0 if not computed)
  MechanismReport mechanisms;       ///< zero-mode count and suppressed idle modes
  CholmodStats solver_stats;        ///< of the main factorization
  PlatformStiffnessTimings seconds;
  bool reused_analysis = false;  ///< the last call reused a symbolic analysis

  CholmodSolver solver;        ///< workspace: main factorization (reused across poses)
  CholmodSolver solver_inner;  ///< workspace: the twist path's interior factorization
};

/// Computes the platform stiffness of `model` at `reference_node` (a 6-DOF node whose dofs are
/// not eliminated). Throws SingularStiffness for a mechanism, SolverError if the residual,
/// symmetry or positive-definiteness check fails, InputError for a bad model.
void compute_platform_stiffness(const Model& model, int reference_node,
                                const PlatformStiffnessOptions& options,
                                PlatformStiffnessData& data);

/// Static response to full nodal loads f_full (n_full × m, base frame, [N, N·m]), using the same
/// elimination and the factorization cached in `data` when the pattern is unchanged. Returns the
/// full displacements (n_full × m). Runs the mechanism diagnosis like compute_platform_stiffness.
MatX compute_static_response(const Model& model, const MatX& f_full,
                             const PlatformStiffnessOptions& options, PlatformStiffnessData& data);

}  // namespace stiffx::fem
