#include "analytic/eigenscrew.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "analytic/screw.hpp"
#include "core/errors.hpp"

namespace stiffx::analytic {
namespace {

TEST(Eigenscrew, UncoupledStiffnessSplitsIntoOppositePitchPairsClosedForm) {
  // K = diag(kt, kr) along each axis: K Δ (a; b) = λ (a; b) gives λ = ±√(kt kr), pitch
  // h = λ/kt = ±√(kr/kt) and spring k = λ/(2h) = kt/2 (two springs per axis, opposite pitch).
  Vec6 d;
  d << 4e7, 9e7, 1e8, 2e4, 5e4, 1e5;
  const EigenscrewDecomposition es = compute_eigenscrews(Mat6(d.asDiagonal()));
  for (const Eigenscrew& s : es.screws) {
    int axis = 0;
    s.direction.cwiseAbs().maxCoeff(&axis);
    const double kt = d(axis), kr = d(axis + 3);
    EXPECT_NEAR(std::abs(s.eigenvalue), std::sqrt(kt * kr), 1e-9 * std::sqrt(kt * kr));
    EXPECT_NEAR(std::abs(s.pitch), std::sqrt(kr / kt), 1e-12);
    EXPECT_NEAR(s.spring_stiffness, kt / 2, 1e-9 * kt);
    EXPECT_LT(s.point.norm(), 1e-12);  // every axis passes through the origin
  }
  EXPECT_LT(es.reconstruction_residual, 1e-12);
}

TEST(Eigenscrew, EigenvectorsSatisfyEq29AndReconstructK) {
  // A general SPD K (random but fixed): check K Δ w = λ w and K = Σ k w wᵀ (eq 30) directly.
  Mat6 A;
  A << 3, 1, 0.2, 0.5, -0.3, 0.1, 0.4, 2, 0.1, -0.2, 0.6, 0.3, 0.2, 0.7, 5, 0.1, 0.2, -0.4, 0.1,
      0.3, -0.5, 1, 0.2, 0.1, -0.2, 0.1, 0.3, 0.4, 0.8, 0.2, 0.5, -0.1, 0.2, 0.1, 0.3, 0.6;
  const Mat6 K = 1e7 * (A * A.transpose() + 0.1 * Mat6::Identity());
  const EigenscrewDecomposition es = compute_eigenscrews(K);
  const Mat6 D = delta_exchange();
  Mat6 R = Mat6::Zero();
  int n_positive = 0;
  for (const Eigenscrew& s : es.screws) {
    EXPECT_LT((K * D * s.wrench - s.eigenvalue * s.wrench).norm(),
              1e-9 * std::abs(s.eigenvalue) * s.wrench.norm());
    EXPECT_NEAR(s.direction.norm(), 1.0, 1e-12);
    EXPECT_GT(s.spring_stiffness, 0);
    // The axis point is consistent with the wrench: m = ρ × n + h n.
    EXPECT_LT((s.point.cross(s.direction) + s.pitch * s.direction - s.wrench.tail<3>()).norm(),
              1e-9);
    n_positive += s.eigenvalue > 0;
    R += s.spring_stiffness * s.wrench * s.wrench.transpose();
  }
  EXPECT_EQ(n_positive, 3);  // inertia of Δ
  EXPECT_LT((R - K).cwiseAbs().maxCoeff(), 1e-9 * K.cwiseAbs().maxCoeff());
}

TEST(Eigenscrew, RepeatedEigenvaluesStillReconstructK) {
  // K = diag(k, k, k, c, c, c): λ = ±√(kc) three times each and pitch ±√(c/k); any Δ-orthogonal
  // choice must still sum to K.
  Vec6 d;
  d << 1e8, 1e8, 1e8, 1e4, 1e4, 1e4;
  const Mat6 K = d.asDiagonal();
  const EigenscrewDecomposition es = compute_eigenscrews(K);
  EXPECT_LT(es.reconstruction_residual, 1e-12);
  for (const Eigenscrew& s : es.screws) {
    EXPECT_NEAR(std::abs(s.eigenvalue), 1e6, 1e-6);
    EXPECT_NEAR(std::abs(s.pitch), 1e-2, 1e-14);
  }
}

TEST(Eigenscrew, NonPositiveDefiniteStiffnessIsRejected) {
  Mat6 K = Mat6::Identity();
  K(5, 5) = 0;
  EXPECT_THROW(compute_eigenscrews(K), SingularStiffness);
}

}  // namespace
}  // namespace stiffx::analytic
