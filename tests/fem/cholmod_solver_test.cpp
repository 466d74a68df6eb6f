// CHOLMOD wrapper against Eigen's dense LDLT on the same matrices (a second algorithm), pattern
// reuse, and the positive-definiteness check.
#include "fem/cholmod_solver.hpp"

#include <dlfcn.h>
#include <gtest/gtest.h>

#include "core/errors.hpp"

namespace stiffx::fem {
namespace {

/// SPD test matrix: 2D grid Laplacian (n × n nodes) plus `shift` on the diagonal; the
/// off-diagonal values are scaled by `w` so two matrices share a pattern but not values.
SparseMatrix grid_matrix(int n, double shift, double w) {
  std::vector<Triplet> t;
  auto id = [n](int i, int j) { return i * n + j; };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      t.emplace_back(id(i, j), id(i, j), 4.0 * w + shift);
      if (i + 1 < n) {
        t.emplace_back(id(i, j), id(i + 1, j), -w);
        t.emplace_back(id(i + 1, j), id(i, j), -w);
      }
      if (j + 1 < n) {
        t.emplace_back(id(i, j), id(i, j + 1), -w);
        t.emplace_back(id(i, j + 1), id(i, j), -w);
      }
    }
  SparseMatrix A(n * n, n * n);
  A.setFromTriplets(t.begin(), t.end());
  return A;
}

TEST(CholmodSolver, ManyRightHandSidesMatchDenseLdlt) {
  const SparseMatrix A = grid_matrix(20, 0.1, 1.0);
  const MatX B = MatX::Random(A.rows(), 6);
  CholmodSolver s;
  s.factorize(A);
  const MatX X = s.solve(B);
  const MatX X_ref = MatX(A).ldlt().solve(B);
  // cond(A) ≈ 8/0.1 = 80: both solutions agree to ~1e-14; 1e-12 leaves margin.
  EXPECT_LT((X - X_ref).cwiseAbs().maxCoeff(), 1e-12 * X_ref.cwiseAbs().maxCoeff());
  EXPECT_TRUE(s.stats().supernodal || s.stats().nnz_L > 0);
  EXPECT_GE(s.stats().nnz_L, A.rows());
  EXPECT_GT(s.stats().flops, 0);
}

TEST(CholmodSolver, SamePatternReusesTheAnalysisAndNewValuesAreUsed) {
  const SparseMatrix A1 = grid_matrix(15, 0.1, 1.0), A2 = grid_matrix(15, 0.5, 2.0);
  CholmodSolver s;
  s.analyze(A1);
  EXPECT_TRUE(s.has_pattern_of(A2));
  s.factorize(A1);
  s.factorize(A2);
  EXPECT_EQ(s.stats().n_analyze, 1);
  EXPECT_EQ(s.stats().n_factorize, 2);
  const MatX B = MatX::Random(A2.rows(), 2);
  EXPECT_LT((s.solve(B) - MatX(A2).ldlt().solve(B)).cwiseAbs().maxCoeff(), 1e-12);
  // A different pattern triggers a new analysis.
  const SparseMatrix A3 = grid_matrix(16, 0.1, 1.0);
  EXPECT_FALSE(s.has_pattern_of(A3));
  s.factorize(A3);
  EXPECT_EQ(s.stats().n_analyze, 2);
}

TEST(CholmodSolver, IndefiniteMatrixThrowsSolverError) {
  const SparseMatrix A = grid_matrix(10, -1.0, 1.0);  // λ_min = 4 − 4cos(π/11)… − 1 < 0
  CholmodSolver s;
  EXPECT_THROW(s.factorize(A), SolverError);
  EXPECT_THROW(s.solve(MatX::Ones(A.rows(), 1)), SolverError);  // no factor to solve with
}

TEST(CholmodSolver, SmallFactorizationLeavesOpenBlasOnOneThreadOnlyWhenAskedUntilRestored) {
  // OpenBLAS's own thread count, read as the solver sets it (dlsym). stiffx runs on OpenBLAS
  // (scripts/setup.sh selects it): another BLAS is a failure here, not a skip.
  auto get = reinterpret_cast<int (*)()>(dlsym(RTLD_DEFAULT, "openblas_get_num_threads"));
  auto set = reinterpret_cast<void (*)(int)>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"));
  ASSERT_TRUE(get != nullptr && set != nullptr) << "the BLAS is not OpenBLAS (scripts/setup.sh)";
  const int before = get();
  set(2);  // what a 2-core machine starts with; the test needs a count above one
  const SparseMatrix A = grid_matrix(10, 0.1, 1.0);  // ~1e4 flops: far below 2e11
  const MatX B = MatX::Ones(A.rows(), 1);
  CholmodSolver plain, leaving;
  plain.factorize(A);
  plain.solve(B);
  EXPECT_EQ(get(), 2);  // restored after each call
  CholmodSolver::Options o;
  o.leave_blas_single_threaded = true;
  leaving.set_options(o);
  leaving.factorize(A);
  EXPECT_EQ(get(), 1);  // left on one thread
  const MatX X = leaving.solve(B);
  EXPECT_EQ(get(), 1);
  plain.factorize(A);  // a small factorization of a plain solver keeps it there too
  EXPECT_EQ(get(), 1);
  restore_blas_threads();
  EXPECT_EQ(get(), 2);
  restore_blas_threads();  // nothing left to restore
  EXPECT_EQ(get(), 2);
  // The same numbers either way: both ran their BLAS on one thread.
  EXPECT_TRUE((X.array() == plain.solve(B).array()).all());
  set(before);
}

}  // namespace
}  // namespace stiffx::fem
