#include "fem/element/tet4.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <vector>

#include "core/errors.hpp"

namespace stiffx::fem {
namespace {

constexpr double kE = 70e9, kNu = 0.33;

Tet4Nodes skewed_tet4() {
  Tet4Nodes X;
  X << 0.0, 0.9, 0.2, 0.1,  //
      0.0, 0.1, 0.8, 0.3,   //
      0.0, -0.05, 0.1, 1.1;
  return 0.02 * X;
}

TEST(Tet4, StiffnessEqualsVolumeTimesBTransposeDBAndIsSymmetric) {
  const Tet4Nodes X = skewed_tet4();
  Tet4Matrix K;
  compute_tet4_stiffness(X, lame_from_young_poisson(kE, kNu), K);
  // Independent: gradients from the inverse of the 4×4 matrix [1 x y z] of the nodes.
  Eigen::Matrix4d P;
  for (int a = 0; a < 4; ++a) P.row(a) << 1.0, X.col(a).transpose();
  const Eigen::Matrix4d C = P.inverse();  // N_a(x) = C(0,a) + C(1:3,a)·x
  Eigen::Matrix<double, 6, 12> B = Eigen::Matrix<double, 6, 12>::Zero();
  for (int a = 0; a < 4; ++a) {
    const double gx = C(1, a), gy = C(2, a), gz = C(3, a);
    B(0, 3 * a) = gx;
    B(1, 3 * a + 1) = gy;
    B(2, 3 * a + 2) = gz;
    B(3, 3 * a) = gy;
    B(3, 3 * a + 1) = gx;
    B(4, 3 * a + 1) = gz;
    B(4, 3 * a + 2) = gy;
    B(5, 3 * a + 2) = gx;
    B(5, 3 * a) = gz;
  }
  const double V = std::abs(P.determinant()) / 6.0;
  const Tet4Matrix Kref = V * B.transpose() * isotropic_elasticity_matrix(kE, kNu) * B;
  EXPECT_NEAR(tet4_signed_volume(X), V, 1e-15);
  // Round-off of two summation orders: 1e-13 relative.
  EXPECT_LT((K - Kref).cwiseAbs().maxCoeff() / Kref.cwiseAbs().maxCoeff(), 1e-13);
  EXPECT_LT((K - K.transpose()).cwiseAbs().maxCoeff() / K.cwiseAbs().maxCoeff(), 1e-15);
}

TEST(Tet4, FreeElementHasExactlySixRigidBodyModes) {
  Tet4Matrix K;
  compute_tet4_stiffness(skewed_tet4(), lame_from_young_poisson(kE, kNu), K);
  Eigen::SelfAdjointEigenSolver<Tet4Matrix> es(K);
  const auto& ev = es.eigenvalues();
  const double lmax = ev.cwiseAbs().maxCoeff();
  int n_zero = 0;
  for (int i = 0; i < 12; ++i) n_zero += std::abs(ev(i)) < 1e-10 * lmax;
  EXPECT_EQ(n_zero, 6);
  EXPECT_GT(ev(6), 1e-4 * lmax);
}

TEST(Tet4, InvertedElementThrowsBadElementNamingItsId) {
  Tet4Nodes X = skewed_tet4();
  X.col(1).swap(X.col(2));
  Tet4Matrix K;
  try {
    compute_tet4_stiffness(X, lame_from_young_poisson(kE, kNu), K, 99);
    FAIL() << "inverted element was accepted";
  } catch (const BadElement& e) {
    EXPECT_NE(std::string(e.what()).find("99"), std::string::npos);
  }
}

TEST(Tet4, BodyForceSplitsEquallyOverTheFourNodes) {
  const Tet4Nodes X = skewed_tet4();
  Tet4Vector f;
  const Vec3 b(1.0, -2.0, -7.7e4);
  compute_tet4_body_force(X, b, f);
  for (int a = 0; a < 4; ++a)
    EXPECT_LT((f.segment<3>(3 * a) - 0.25 * tet4_signed_volume(X) * b).norm(), 1e-15 * b.norm());
}

TEST(Tet4, ConstantStrainPatchTestPassesToOneInTenBillion) {
  // Cube [0,2]³ of 8 cells × 6 Kuhn tets, centre vertex moved off-centre.
  std::vector<Vec3> x;
  auto vid = [](int i, int j, int k) { return i + 3 * j + 9 * k; };
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i) x.emplace_back(i, j, k);
  x[vid(1, 1, 1)] = Vec3(0.87, 1.12, 0.95);
  const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  const int n = 27;
  MatX K = MatX::Zero(3 * n, 3 * n);
  const LameParameters lame = lame_from_young_poisson(kE, kNu);
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i)
        for (const auto& p : perms) {
          int o[3] = {i, j, k};
          std::array<int, 4> c;
          c[0] = vid(o[0], o[1], o[2]);
          for (int s = 0; s < 3; ++s) {
            o[p[s]] += 1;
            c[s + 1] = vid(o[0], o[1], o[2]);
          }
          Tet4Nodes X;
          for (int a = 0; a < 4; ++a) X.col(a) = x[c[a]];
          if (tet4_signed_volume(X) < 0) {
            std::swap(c[1], c[2]);
            X.col(1).swap(X.col(2));
          }
          Tet4Matrix Ke;
          compute_tet4_stiffness(X, lame, Ke);
          for (int a = 0; a < 4; ++a)
            for (int b = 0; b < 4; ++b)
              K.block<3, 3>(3 * c[a], 3 * c[b]) += Ke.block<3, 3>(3 * a, 3 * b);
        }
  Mat3 A;
  A << 1.0, 0.3, -0.2, 0.4, -0.7, 0.25, -0.1, 0.6, 0.5;
  A *= 1e-4;
  VecX ub(3 * 26);
  int r = 0;
  for (int i = 0; i < n; ++i)
    if (i != vid(1, 1, 1)) ub.segment<3>(3 * (r++)) = A * x[i];
  MatX Kii = K.block<3, 3>(3 * vid(1, 1, 1), 3 * vid(1, 1, 1));
  MatX Kib(3, 3 * 26);
  r = 0;
  for (int i = 0; i < n; ++i)
    if (i != vid(1, 1, 1)) Kib.block<3, 3>(0, 3 * (r++)) = K.block<3, 3>(3 * vid(1, 1, 1), 3 * i);
  const Vec3 ui = Kii.ldlt().solve(-Kib * ub);
  EXPECT_LT((ui - A * x[vid(1, 1, 1)]).cwiseAbs().maxCoeff() / ub.cwiseAbs().maxCoeff(), 1e-10);
}

}  // namespace
}  // namespace stiffx::fem
