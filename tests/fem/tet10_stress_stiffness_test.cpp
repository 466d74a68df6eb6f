// Stress (geometric) stiffness of the tet10 and tet4 (fem/element/tet10_stress_stiffness.hpp,
// tet4_stress_stiffness.hpp) against two references written here, not from the element code:
//  - the closed form of a uniform stress under rigid rotations: the rotation φ_i = e_i × x has
//    H = [e_i]× exactly (isoparametric elements reproduce linear fields), so
//    φ_iᵀ K_σ φ_j = ∫ σ : H_iᵀ H_j dV = V (δ_ij tr σ − σ_ij);
//  - the second derivative of the second-order work W(u) = ½ Σ_g w_g det J_g σ_g : H_gᵀ H_g
//    by central differences. W is exactly quadratic in u, so the four-point central difference
//    with a step of the order of u is exact up to round-off (no truncation error).
#include "fem/element/tet10_stress_stiffness.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "core/errors.hpp"
#include "core/spatial.hpp"
#include "fem/element/tet4_stress_stiffness.hpp"

namespace stiffx::fem {
namespace {

Tet10Nodes straight_tet10(const Eigen::Matrix<double, 3, 4>& C) {
  static const int edge[6][2] = {{0, 1}, {1, 2}, {2, 0}, {0, 3}, {1, 3}, {2, 3}};
  Tet10Nodes X;
  X.leftCols<4>() = C;
  for (int e = 0; e < 6; ++e) X.col(4 + e) = 0.5 * (C.col(edge[e][0]) + C.col(edge[e][1]));
  return X;
}

Eigen::Matrix<double, 3, 4> skewed_corners() {
  Eigen::Matrix<double, 3, 4> C;
  C << 0.0, 0.9, 0.2, 0.1,  //
      0.0, 0.1, 0.8, 0.3,   //
      0.0, -0.05, 0.1, 1.1;
  return 0.01 * C;  // a 1 cm element
}

/// Curved (isoparametric) variant: midside nodes moved off their edges by ~5% of the size.
Tet10Nodes curved_tet10() {
  Tet10Nodes X = straight_tet10(skewed_corners());
  Eigen::Matrix<double, 3, 6> d;
  d << 0.3, -0.2, 0.1, 0.4, -0.3, 0.2,  //
      -0.1, 0.3, 0.2, -0.2, 0.1, 0.3,   //
      0.2, 0.1, -0.3, 0.1, 0.2, -0.1;
  X.rightCols<6>() += 0.5e-3 * d;
  return X;
}

Vec6 sample_stress() {
  Vec6 s;
  s << -3.0e6, 1.2e6, 0.7e6, 0.4e6, -0.9e6, 0.25e6;  // [xx yy zz xy yz zx] Pa
  return s;
}

Mat3 tensor(const Vec6& s) {
  Mat3 S;
  S << s(0), s(3), s(5), s(3), s(1), s(4), s(5), s(4), s(2);
  return S;
}

/// W(u) = ½ Σ_g w_g det J σ_g : HᵀH, H = U ∂N/∂x, from the reference shape functions directly.
double tet10_second_order_work(const Tet10Nodes& X, const Tet10QuadratureStresses& sigma,
                               const Tet10Vector& u) {
  const Eigen::Map<const Eigen::Matrix<double, 3, 10>> U(u.data());
  double W = 0;
  for (int g = 0; g < 4; ++g) {
    const auto& q = tet_rule_4point()[g];
    const Eigen::Matrix<double, 10, 3> dN = tet10_shape_derivatives(q.xi);
    const Mat3 J = X * dN;
    const Mat3 H = U * dN * J.inverse();
    W += 0.5 * q.weight * J.determinant() *
         (tensor(sigma.col(g)).cwiseProduct(H.transpose() * H)).sum();
  }
  return W;
}

TEST(Tet10StressStiffness, UniformStressUnderRigidRotationsEqualsClosedForm) {
  for (const Tet10Nodes& X : {straight_tet10(skewed_corners()), curved_tet10()}) {
    const Vec6 s = sample_stress();
    Tet10QuadratureStresses S;
    S.colwise() = s;
    Tet10Matrix K;
    compute_tet10_stress_stiffness(X, S, K);
    const double V = compute_tet10_volume(X);
    Eigen::Matrix<double, 30, 3> phi;
    for (int i = 0; i < 3; ++i)
      for (int a = 0; a < 10; ++a) phi.block<3, 1>(3 * a, i) = Vec3::Unit(i).cross(X.col(a));
    const Mat3 got = phi.transpose() * K * phi;
    const Mat3 want = V * (tensor(s).trace() * Mat3::Identity() - tensor(s));
    // Round-off only: the identity is exact for any element geometry (H is exact); 1e-10 of
    // the entries' scale V·|σ| leaves ~6 orders of margin over double round-off.
    EXPECT_LT((got - want).cwiseAbs().maxCoeff(), 1e-10 * V * s.cwiseAbs().maxCoeff());
    // Translations carry no second-order work: K_σ t = 0 for a rigid translation t.
    for (int i = 0; i < 3; ++i) {
      Tet10Vector t = Tet10Vector::Zero();
      for (int a = 0; a < 10; ++a) t(3 * a + i) = 1.0;
      EXPECT_LT((K * t).cwiseAbs().maxCoeff(), 1e-10 * K.cwiseAbs().maxCoeff());
    }
  }
}

TEST(Tet10StressStiffness, EqualsSecondDerivativeOfTheSecondOrderWorkOfAVaryingStress) {
  const Tet10Nodes X = curved_tet10();
  const LameParameters lame = lame_from_young_poisson(210e9, 0.3);
  Tet10Vector u;
  for (int k = 0; k < 30; ++k) u(k) = 1e-6 * std::sin(1.7 * k + 0.3);  // a non-uniform stress
  const Tet10QuadratureStresses S = compute_tet10_quadrature_stresses(X, lame, u);
  Tet10Matrix K, K_from_u;
  compute_tet10_stress_stiffness(X, S, K);
  compute_tet10_stress_stiffness(X, lame, u, K_from_u);
  EXPECT_EQ(K, K_from_u);
  EXPECT_EQ(K, K.transpose());  // bit for bit
  const double h = 1e-3;        // any step: W is quadratic
  Tet10Matrix fd;
  for (int p = 0; p < 30; ++p)
    for (int q = 0; q < 30; ++q) {
      Tet10Vector a = Tet10Vector::Zero(), b = Tet10Vector::Zero();
      a(p) += h;
      b(q) += h;
      fd(p, q) = (tet10_second_order_work(X, S, a + b) - tet10_second_order_work(X, S, a - b) -
                  tet10_second_order_work(X, S, b - a) + tet10_second_order_work(X, S, -a - b)) /
                 (4 * h * h);
    }
  // Round-off of W (~1e-16 relative of terms of size |K| h²) divided by h²: ~1e-15 of |K|.
  EXPECT_LT((K - fd).cwiseAbs().maxCoeff(), 1e-10 * K.cwiseAbs().maxCoeff());
}

TEST(Tet4StressStiffness, UniformStressUnderRigidRotationsEqualsClosedFormAndMatchesTet10) {
  const Eigen::Matrix<double, 3, 4> C = skewed_corners();
  const Vec6 s = sample_stress();
  Tet4Matrix K4;
  compute_tet4_stress_stiffness(C, s, K4);
  EXPECT_EQ(K4, K4.transpose());
  const double V = tet4_signed_volume(C);
  Eigen::Matrix<double, 12, 3> phi;
  for (int i = 0; i < 3; ++i)
    for (int a = 0; a < 4; ++a) phi.block<3, 1>(3 * a, i) = Vec3::Unit(i).cross(C.col(a));
  const Mat3 want = V * (tensor(s).trace() * Mat3::Identity() - tensor(s));
  EXPECT_LT((phi.transpose() * K4 * phi - want).cwiseAbs().maxCoeff(),
            1e-10 * V * s.cwiseAbs().maxCoeff());
  // For a linear displacement field both elements store the same work: u_tet10 = the tet4
  // field interpolated at the tet10 nodes, W = ½ uᵀ K u (exact for the uniform σ on both).
  Tet4Vector u4;
  for (int k = 0; k < 12; ++k) u4(k) = std::cos(0.9 * k + 0.2);
  const Tet10Nodes X = straight_tet10(C);
  Tet10Vector u10;
  u10.head<12>() = u4;
  static const int edge[6][2] = {{0, 1}, {1, 2}, {2, 0}, {0, 3}, {1, 3}, {2, 3}};
  for (int e = 0; e < 6; ++e)
    u10.segment<3>(12 + 3 * e) =
        0.5 * (u4.segment<3>(3 * edge[e][0]) + u4.segment<3>(3 * edge[e][1]));
  Tet10QuadratureStresses S;
  S.colwise() = s;
  Tet10Matrix K10;
  compute_tet10_stress_stiffness(X, S, K10);
  const double w4 = u4.dot(K4 * u4), w10 = u10.dot(K10 * u10);
  EXPECT_NEAR(w10, w4, 1e-10 * std::abs(w4));
}

TEST(Tet10StressStiffness, InvertedElementThrowsBadElement) {
  Eigen::Matrix<double, 3, 4> C = skewed_corners();
  C.col(1).swap(C.col(2));
  Tet10QuadratureStresses S;
  S.colwise() = sample_stress();
  Tet10Matrix K;
  EXPECT_THROW(compute_tet10_stress_stiffness(straight_tet10(C), S, K, 7), BadElement);
  Tet4Matrix K4;
  EXPECT_THROW(compute_tet4_stress_stiffness(C, sample_stress(), K4, 7), BadElement);
}

}  // namespace
}  // namespace stiffx::fem
