#pragma once
/// \file
/// CHOLMOD supernodal Cholesky wrapper: analyze a pattern once, factorize numerically many times
/// with the same pattern, solve many right-hand sides in one call (libigl's precompute/solve
/// shape, docs/architecture.md, "FE modelling").
#include <memory>
#include <string>
#include <vector>

#include "core/types.hpp"
#include "fem/constraints.hpp"

namespace stiffx::fem {

/// Statistics of the last analyze / factorize / solve.
struct CholmodStats {
  int n = 0;                     ///< matrix order
  long nnz_A = 0;                ///< nonzeros of the stored (upper) triangle of A
  double nnz_L = 0;              ///< nonzeros of the factor L
  double flops = 0;              ///< floating-point operations of one numeric factorization
  double analyze_seconds = 0;    ///< wall time of the last analyze
  double factorize_seconds = 0;  ///< wall time of the last factorize
  double solve_seconds = 0;      ///< wall time of the last solve
  int n_analyze = 0;             ///< number of analyze calls so far
  int n_factorize = 0;           ///< number of factorize calls so far
  bool supernodal = false;       ///< factor is supernodal
  std::string ordering;  ///< fill-reducing ordering used (AMD, METIS, METIS (node graph)…)
};

/// Inertia of a symmetric matrix: the signs of D in A = L D Lᵀ (Sylvester's law of inertia).
struct Inertia {
  long negative = 0;   ///< pivots < 0
  long zero = 0;       ///< pivots that are exactly zero (or not finite)
  long positive = 0;   ///< pivots > 0
  double seconds = 0;  ///< wall time of analyze + factorize
};

/// Inertia of the symmetric matrix whose upper triangle is U, by CHOLMOD's simplicial LDLᵀ (AMD
/// ordering, no pivoting: CHOLMOD 3.0 has no supernodal LDLᵀ). Without pivoting the factorization
/// of an indefinite matrix exists when the ordered leading minors are nonsingular; its D is that
/// of a nearby matrix, so the count is exact unless an eigenvalue of A lies within round-off of
/// zero. Used for the Sturm count of a shifted pencil K − σM (fem/modal.hpp). A zero pivot is
/// counted in `zero` (the count is then not conclusive), never thrown.
/// \throws SolverError if CHOLMOD fails for another reason (out of memory).
Inertia ldl_inertia(const UpperMatrix& U);

/// Restores the OpenBLAS thread count that a small factorization with
/// Options::leave_blas_single_threaded left at one (a no-op if none did).
void restore_blas_threads();

/// Owns a CHOLMOD workspace and one factor. Movable, not copyable.
class CholmodSolver {
 public:
  /// Starts a CHOLMOD workspace (64-bit indices, supernodal, printing off).
  CholmodSolver();
  /// Frees the factor and the workspace.
  ~CholmodSolver();
  /// Moves the workspace; the moved-from solver may only be destroyed or assigned to.
  CholmodSolver(CholmodSolver&&) noexcept;
  /// Moves the workspace; the moved-from solver may only be destroyed or assigned to.
  CholmodSolver& operator=(CholmodSolver&&) noexcept;
  CholmodSolver(const CholmodSolver&) = delete;
  CholmodSolver& operator=(const CholmodSolver&) = delete;

  /// Symbolic analysis (fill-reducing ordering, supernodes) of the pattern of the symmetric
  /// matrix A (n×n, both triangles or only the upper stored; only the upper is read).
  void analyze(const SparseMatrix& A);
  /// Symbolic analysis of the symmetric matrix whose upper triangle is U (read in place).
  /// \param dof_group optional, per dof a group id ≥ 0 (e.g. its node). Given, the ordering is
  ///   METIS nested dissection of the group graph (the dof graph compressed by node: 9× fewer
  ///   edges for 3-dof nodes), each group's dofs kept consecutive, so supernodes align with
  ///   nodes. Empty: CHOLMOD's default (AMD, then METIS when AMD's fill is poor).
  void analyze(const UpperMatrix& U, const std::vector<int>& dof_group = {});
  /// Numeric factorization A = L Lᵀ with the pattern of the last analyze (analyzes first if none
  /// or if the pattern differs). Throws SolverError if A is not positive definite (CHOLMOD's
  /// detection; do not rely on it for mechanisms, see fem/mechanism.hpp).
  void factorize(const SparseMatrix& A);
  /// As factorize(SparseMatrix) for the upper triangle U, read in place (no copy).
  void factorize(const UpperMatrix& U);
  /// Solves A X = B for all columns of B (n × m) in one call.
  MatX solve(const MatX& B);
  /// Frees the factor (and its analysis), keeping the workspace.
  void release();

  /// True if a symbolic analysis exists for exactly the pattern (upper triangle) of A.
  bool has_pattern_of(const SparseMatrix& A) const;
  /// True if a symbolic analysis exists for exactly the pattern of U.
  bool has_pattern_of(const UpperMatrix& U) const;
  /// Tuning of the numeric factorization.
  struct Options {
    /// Factorizations of fewer floating-point operations than this run their BLAS (OpenBLAS) on
    /// one thread. Measured here (bench/solid, 2-core VM): at 8e4 dofs (3e10 flops) one thread
    /// factors 1.5–2× faster than two, whose spin-wait synchronisation (sched_yield) costs more
    /// than the small supernodes gain; at ≥ 2.9e5 dofs (≥ 4.6e11 flops) two threads win. 0:
    /// always the BLAS default.
    double single_thread_below_flops = 2e11;
    /// A factorization below single_thread_below_flops (and its solves) leaves OpenBLAS on one
    /// thread instead of restoring its count after each call, until a larger one or
    /// restore_blas_threads(): switching costs more than a small factorization (bench/sweep:
    /// 0.42 against 0.16 ms for a 188-dof beam pose). For a sweep of small models.
    bool leave_blas_single_threaded = false;
  };
  /// Sets the options (kept across analyze/factorize calls).
  void set_options(const Options& options);
  /// True once factorize succeeded.
  bool factorized() const;
  /// Statistics so far.
  const CholmodStats& stats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace stiffx::fem
