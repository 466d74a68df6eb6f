// Direct reduced assembly (beams, connector springs) against the explicit sparse product Tᵀ K T
// of the full matrix (a second algorithm), the upper-triangle helpers against full-matrix
// arithmetic, and the node-graph METIS ordering against CHOLMOD's default on the same model.
#include "fem/reduced_assembly.hpp"

#include <gtest/gtest.h>

#include "fem/apps/example_models.hpp"
#include "fem/assembly.hpp"
#include "fem/cholmod_solver.hpp"
#include "fem/platform_stiffness.hpp"

namespace stiffx::fem {
namespace {

examples::BuiltModel stewart() {
  const Material steel = Material::from_E_nu("steel", 210e9, 0.3, 7850);
  return examples::gough_stewart(0.5, 0.3, 0.6, steel, Section::circle(0.03, 0.3), 5e7, 2);
}

/// The Stewart model with its dof map, elimination and directly assembled reduced stiffness.
struct Assembled {
  examples::BuiltModel b = stewart();
  DofMap dofs = build_dof_map(b.model);
  Reduction red = build_reduction(build_model_constraints(b.model, dofs));
  ReducedPattern p;
  explicit Assembled(int n_threads = 0) {
    build_reduced_pattern(b.model, dofs, red, p, n_threads);
    assemble_reduced_values(b.model, dofs, red, p, n_threads);
  }
};

TEST(ReducedAssembly, UpperTriangleEqualsTransposeTKTOfTheFullMatrixForBeamsAndSprings) {
  const Assembled a;
  const ReducedPattern& p = a.p;
  const MatX K_ref = MatX(reduce_matrix(a.red, assemble_stiffness(a.b.model, a.dofs)));
  const MatX U = MatX(SparseMatrix(full_from_upper(p.K)));
  // Same sums in a different order (Teᵀ Ke Te per element vs the global product): round-off.
  EXPECT_LT((U - K_ref).cwiseAbs().maxCoeff(), 1e-13 * K_ref.cwiseAbs().maxCoeff());
  // Only the upper triangle is stored, every column has its diagonal.
  for (Eigen::Index j = 0; j < p.K.outerSize(); ++j) {
    bool diag = false;
    for (UpperMatrix::InnerIterator it(p.K, j); it; ++it) {
      EXPECT_LE(it.row(), j);
      diag = diag || it.row() == j;
    }
    EXPECT_TRUE(diag) << "column " << j;
  }
}

TEST(ReducedAssembly, ThreadCountDoesNotChangeASingleBit) {
  const Assembled a1(1), a3(3);
  const ReducedPattern &p1 = a1.p, &p3 = a3.p;
  ASSERT_EQ(p1.K.nonZeros(), p3.K.nonZeros());
  // Elements of one colour share no entry and colours run in a fixed order: identical sums.
  for (std::int64_t k = 0; k < p1.K.nonZeros(); ++k) {
    EXPECT_EQ(p1.K.innerIndexPtr()[k], p3.K.innerIndexPtr()[k]);
    EXPECT_EQ(p1.K.valuePtr()[k], p3.K.valuePtr()[k]);
  }
}

TEST(ReducedAssembly, SymmetricProductAndNormEqualTheFullMatrixOnes) {
  const Assembled a;
  const ReducedPattern& p = a.p;
  const SparseMatrix A = full_from_upper(p.K);
  const MatX X = MatX::Random(A.rows(), 3);
  const MatX Y_ref = A * X;
  EXPECT_LT((symmetric_product(p.K, X) - Y_ref).cwiseAbs().maxCoeff(),
            1e-13 * Y_ref.cwiseAbs().maxCoeff());  // reordered sums: round-off only
  const double norm_ref = MatX(A).cwiseAbs().rowwise().sum().maxCoeff();
  EXPECT_NEAR(symmetric_inf_norm(p.K), norm_ref, 1e-14 * norm_ref);
  // upper_of inverts full_from_upper exactly.
  const UpperMatrix U2 = upper_of(A);
  ASSERT_EQ(U2.nonZeros(), p.K.nonZeros());
  for (std::int64_t k = 0; k < U2.nonZeros(); ++k) EXPECT_EQ(U2.valuePtr()[k], p.K.valuePtr()[k]);
}

TEST(ReducedAssembly, NodeGraphOrderingGivesTheDefaultOrderingsPlatformStiffness) {
  const auto b = stewart();
  PlatformStiffnessOptions by_default, by_nodes;
  by_default.node_ordering_min_dofs = 1 << 30;  // CHOLMOD's AMD/METIS choice
  by_nodes.node_ordering_min_dofs = 0;          // METIS on the node graph
  PlatformStiffnessData d1, d2;
  compute_platform_stiffness(b.model, b.reference_node, by_default, d1);
  compute_platform_stiffness(b.model, b.reference_node, by_nodes, d2);
  EXPECT_EQ(d2.solver_stats.ordering, "METIS (node graph)");
  EXPECT_NE(d1.solver_stats.ordering, "METIS (node graph)");
  // Two permutations of one SPD system: backward-stable Cholesky agrees to ~cond·eps; the K of
  // this model has cond ~1e8, so 1e-8 relative bounds the difference with margin.
  EXPECT_LT((d1.K - d2.K).cwiseAbs().maxCoeff(), 1e-8 * d1.K.cwiseAbs().maxCoeff());
}

TEST(CholmodSolver, ReleaseFreesTheFactorAndTheNextFactorizeAnalyzesAgain) {
  Assembled a;
  ReducedPattern& p = a.p;
  // Make it SPD whatever the idle modes (leg spins): K + 1e3·I (only the solver is under test).
  for (Eigen::Index j = 0; j < p.K.outerSize(); ++j)
    for (UpperMatrix::InnerIterator it(p.K, j); it; ++it)
      if (it.row() == j) it.valueRef() += 1e3;
  CholmodSolver s;
  s.factorize(p.K);
  EXPECT_TRUE(s.has_pattern_of(p.K));
  s.release();
  EXPECT_FALSE(s.factorized());
  EXPECT_FALSE(s.has_pattern_of(p.K));
  s.factorize(p.K);
  EXPECT_EQ(s.stats().n_analyze, 2);
  const MatX B = MatX::Random(p.K.rows(), 2);
  const MatX X = s.solve(B);
  const MatX R = B - symmetric_product(p.K, X);
  // Normwise backward error of a backward-stable Cholesky: c·n·eps in theory, ~1e-16 in
  // practice; 1e-14 for n ≈ 500 leaves margin.
  EXPECT_LT(R.cwiseAbs().maxCoeff() / (symmetric_inf_norm(p.K) * X.cwiseAbs().maxCoeff()), 1e-14);
}

}  // namespace
}  // namespace stiffx::fem
