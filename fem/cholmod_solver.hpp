#pragma once
/// \file
/// CHOLMOD supernodal Cholesky wrapper: analyze a pattern once, factorize numerically many times
/// with the same pattern, solve many right-hand sides in one call (libigl's precompute/solve
/// shape, DESIGN §4-5).
#include <memory>
#include <string>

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
  std::string ordering;          ///< fill-reducing ordering CHOLMOD selected (AMD, METIS, ...)
};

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
  /// Numeric factorization A = L Lᵀ with the pattern of the last analyze (analyzes first if none
  /// or if the pattern differs). Throws SolverError if A is not positive definite (CHOLMOD's
  /// detection; do not rely on it for mechanisms, see fem/mechanism.hpp).
  void factorize(const SparseMatrix& A);
  /// Solves A X = B for all columns of B (n × m) in one call.
  MatX solve(const MatX& B);

  /// True if a symbolic analysis exists for exactly the pattern (upper triangle) of A.
  bool has_pattern_of(const SparseMatrix& A) const;
  /// True once factorize succeeded.
  bool factorized() const;
  /// Statistics so far.
  const CholmodStats& stats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace stiffx::fem
