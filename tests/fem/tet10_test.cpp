#include "fem/element/tet10.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <functional>
#include <map>
#include <vector>

#include "core/errors.hpp"

namespace stiffx::fem {
namespace {

constexpr double kE = 210e9, kNu = 0.3;

Tet10Nodes straight_tet10(const Eigen::Matrix<double, 3, 4>& C) {
  static const int edge[6][2] = {{0, 1}, {1, 2}, {2, 0}, {0, 3}, {1, 3}, {2, 3}};
  Tet10Nodes X;
  X.leftCols<4>() = C;
  for (int e = 0; e < 6; ++e) X.col(4 + e) = 0.5 * (C.col(edge[e][0]) + C.col(edge[e][1]));
  return X;
}

Tet10Nodes skewed_tet10() {
  Eigen::Matrix<double, 3, 4> C;
  C << 0.0, 0.9, 0.2, 0.1,  //
      0.0, 0.1, 0.8, 0.3,   //
      0.0, -0.05, 0.1, 1.1;
  return straight_tet10(C * 0.01);  // a 1 cm element
}

// Curved: midside nodes pushed off the chords, as gmsh does on a curved boundary.
Tet10Nodes curved_tet10() {
  Tet10Nodes X = skewed_tet10();
  X.col(4) += Vec3(0.0, -0.0008, 0.0004);
  X.col(5) += Vec3(0.0006, 0.0005, 0.0);
  X.col(9) += Vec3(-0.0003, 0.0007, 0.0002);
  return X;
}

// Reference stiffness by the textbook B-matrix product with the 6×6 D, an independent second
// algorithm to the index-form kernel of compute_tet10_stiffness.
Tet10Matrix reference_stiffness(const Tet10Nodes& X) {
  const Mat6 D = isotropic_elasticity_matrix(kE, kNu);
  Tet10Matrix K = Tet10Matrix::Zero();
  for (const auto& q : tet_rule_4point()) {
    const Eigen::Matrix<double, 10, 3> dN = tet10_shape_derivatives(q.xi);
    const Mat3 J = X * dN;
    const Eigen::Matrix<double, 10, 3> G = dN * J.inverse();
    Eigen::Matrix<double, 6, 30> B = Eigen::Matrix<double, 6, 30>::Zero();
    for (int a = 0; a < 10; ++a) {
      B(0, 3 * a) = G(a, 0);
      B(1, 3 * a + 1) = G(a, 1);
      B(2, 3 * a + 2) = G(a, 2);
      B(3, 3 * a) = G(a, 1);  // γxy
      B(3, 3 * a + 1) = G(a, 0);
      B(4, 3 * a + 1) = G(a, 2);  // γyz
      B(4, 3 * a + 2) = G(a, 1);
      B(5, 3 * a + 2) = G(a, 0);  // γzx
      B(5, 3 * a) = G(a, 2);
    }
    K += q.weight * J.determinant() * B.transpose() * D * B;
  }
  return K;
}

TEST(Tet10, FourPointRuleIntegratesEveryQuadraticMonomialExactly) {
  // ∫_T ξ^a η^b ζ^c = a! b! c! / (a + b + c + 3)!
  auto fact = [](int n) {
    double f = 1;
    for (int i = 2; i <= n; ++i) f *= i;
    return f;
  };
  for (int a = 0; a <= 2; ++a)
    for (int b = 0; a + b <= 2; ++b)
      for (int c = 0; a + b + c <= 2; ++c) {
        double s = 0;
        for (const auto& q : tet_rule_4point())
          s += q.weight * std::pow(q.xi[0], a) * std::pow(q.xi[1], b) * std::pow(q.xi[2], c);
        EXPECT_NEAR(s, fact(a) * fact(b) * fact(c) / fact(a + b + c + 3), 1e-16);
      }
}

TEST(Tet10, ShapeFunctionsAreKroneckerAtNodesAndSumToOne) {
  const std::array<std::array<double, 3>, 10> nodes = {{{0, 0, 0},
                                                        {1, 0, 0},
                                                        {0, 1, 0},
                                                        {0, 0, 1},
                                                        {0.5, 0, 0},
                                                        {0.5, 0.5, 0},
                                                        {0, 0.5, 0},
                                                        {0, 0, 0.5},
                                                        {0.5, 0, 0.5},
                                                        {0, 0.5, 0.5}}};
  for (int a = 0; a < 10; ++a) {
    const auto N = tet10_shape(nodes[a]);
    for (int b = 0; b < 10; ++b) EXPECT_NEAR(N(b), a == b ? 1.0 : 0.0, 1e-15);
  }
  // Derivatives against central finite differences (truncation O(h²) is zero for quadratics;
  // 1e-9 covers the round-off of h = 1e-4).
  const std::array<double, 3> xi = {0.21, 0.17, 0.33};
  const auto dN = tet10_shape_derivatives(xi);
  for (int k = 0; k < 3; ++k) {
    auto p = xi, m = xi;
    p[k] += 1e-4;
    m[k] -= 1e-4;
    const Eigen::Matrix<double, 10, 1> fd = (tet10_shape(p) - tet10_shape(m)) / 2e-4;
    EXPECT_LT((fd - dN.col(k)).cwiseAbs().maxCoeff(), 1e-9);
  }
  EXPECT_NEAR(tet10_shape(xi).sum(), 1.0, 1e-15);
}

TEST(Tet10, StiffnessEqualsBTransposeDBProductAndIsSymmetric) {
  for (const Tet10Nodes& X : {skewed_tet10(), curved_tet10()}) {
    Tet10Matrix K;
    compute_tet10_stiffness(X, lame_from_young_poisson(kE, kNu), K);
    const Tet10Matrix Kref = reference_stiffness(X);
    // Both sum the same products in a different order: round-off ~1e-15 relative.
    EXPECT_LT((K - Kref).cwiseAbs().maxCoeff() / Kref.cwiseAbs().maxCoeff(), 1e-13);
    EXPECT_LT((Kref - Kref.transpose()).cwiseAbs().maxCoeff() / Kref.cwiseAbs().maxCoeff(), 1e-14);
    EXPECT_EQ((K - K.transpose()).cwiseAbs().maxCoeff(), 0.0);
  }
}

TEST(Tet10, FreeElementHasExactlySixRigidBodyModes) {
  for (const Tet10Nodes& X : {skewed_tet10(), curved_tet10()}) {
    Tet10Matrix K;
    compute_tet10_stiffness(X, lame_from_young_poisson(kE, kNu), K);
    Eigen::SelfAdjointEigenSolver<Tet10Matrix> es(K);
    const auto& ev = es.eigenvalues();
    const double lmax = ev.cwiseAbs().maxCoeff();
    int n_zero = 0;
    for (int i = 0; i < 30; ++i) n_zero += std::abs(ev(i)) < 1e-10 * lmax;
    EXPECT_EQ(n_zero, 6);
    // The smallest non-zero eigenvalue is far from round-off: the rank deficiency is exactly 6
    // and not a near-mechanism (hourglass) of the 4-point rule.
    EXPECT_GT(ev(6), 1e-4 * lmax);
    // And the rigid motions themselves produce no force.
    for (int m = 0; m < 6; ++m) {
      Tet10Vector u;
      for (int a = 0; a < 10; ++a) {
        const Vec3 x = X.col(a);
        Vec3 d = Vec3::Zero();
        if (m < 3)
          d(m) = 1e-3;
        else
          d = (1e-1 * Vec3::Unit(m - 3)).cross(x);
        u.segment<3>(3 * a) = d;
      }
      EXPECT_LT((K * u).norm(), 1e-10 * lmax * u.norm());
    }
  }
}

TEST(Tet10, InvertedElementThrowsBadElementNamingItsId) {
  Tet10Nodes X = skewed_tet10();
  // Swap corners 1 and 2 (and their edge midsides accordingly) to invert the element.
  Eigen::Matrix<double, 3, 4> C = X.leftCols<4>();
  C.col(1).swap(C.col(2));
  X = straight_tet10(C);
  Tet10Matrix K;
  try {
    compute_tet10_stiffness(X, lame_from_young_poisson(kE, kNu), K, 4711);
    FAIL() << "inverted element was accepted";
  } catch (const BadElement& e) {
    EXPECT_NE(std::string(e.what()).find("4711"), std::string::npos);
  }
  // A degenerate (flat) element too.
  C.col(3) = 0.5 * (C.col(0) + C.col(1));
  EXPECT_THROW(compute_tet10_stiffness(straight_tet10(C), lame_from_young_poisson(kE, kNu), K, 1),
               BadElement);
  EXPECT_LE(tet10_min_scaled_jacobian(X), 0.0);
  EXPECT_NEAR(tet10_min_scaled_jacobian(skewed_tet10()), 1.0, 1e-12);
}

TEST(Tet10, ConsistentBodyForceGivesMinusOneTwentiethToCornersAndOneFifthToMidsides) {
  const Tet10Nodes X = skewed_tet10();
  const Vec3 b(0.0, 0.0, -7850.0 * 9.81);
  Tet10Vector f;
  compute_tet10_body_force(X, b, f);
  Mat3 J;
  for (int k = 0; k < 3; ++k) J.col(k) = X.col(k + 1) - X.col(0);
  const double V = J.determinant() / 6.0;
  EXPECT_NEAR(compute_tet10_volume(X), V, 1e-15 * V);
  for (int a = 0; a < 10; ++a) {
    const Vec3 expected = (a < 4 ? -1.0 / 20.0 : 1.0 / 5.0) * V * b;
    EXPECT_LT((f.segment<3>(3 * a) - expected).norm(), 1e-12 * (V * b).norm());
  }
}

// A conforming tet10 mesh of the cube [0,2]³: 8 unit cubes, 6 Kuhn tets each, interior vertex
// moved off-centre so the elements are distorted (edges stay straight).
struct PatchMesh {
  std::vector<Vec3> x;
  std::vector<std::array<int, 10>> tets;
};

PatchMesh patch_mesh() {
  PatchMesh m;
  auto vid = [](int i, int j, int k) { return i + 3 * j + 9 * k; };
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i) m.x.emplace_back(i, j, k);
  m.x[vid(1, 1, 1)] = Vec3(1.13, 0.91, 1.07);
  std::map<std::pair<int, int>, int> mid;
  auto midside = [&](int a, int b) {
    const auto key = std::minmax(a, b);
    auto it = mid.find(key);
    if (it != mid.end()) return it->second;
    m.x.push_back(0.5 * (m.x[a] + m.x[b]));
    return mid[key] = static_cast<int>(m.x.size()) - 1;
  };
  const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  static const int edge[6][2] = {{0, 1}, {1, 2}, {2, 0}, {0, 3}, {1, 3}, {2, 3}};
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
          Mat3 J;
          for (int s = 0; s < 3; ++s) J.col(s) = m.x[c[s + 1]] - m.x[c[0]];
          if (J.determinant() < 0) std::swap(c[1], c[2]);
          std::array<int, 10> t;
          for (int s = 0; s < 4; ++s) t[s] = c[s];
          for (int e = 0; e < 6; ++e) t[4 + e] = midside(c[edge[e][0]], c[edge[e][1]]);
          m.tets.push_back(t);
        }
  return m;
}

// Solves the patch with the exact field prescribed on the boundary nodes; returns the largest
// interior-node error relative to the largest displacement.
double patch_error(const PatchMesh& m, const std::function<Vec3(const Vec3&)>& exact) {
  const int n = static_cast<int>(m.x.size());
  MatX K = MatX::Zero(3 * n, 3 * n);
  const LameParameters lame = lame_from_young_poisson(kE, kNu);
  for (std::size_t e = 0; e < m.tets.size(); ++e) {
    Tet10Nodes X;
    for (int a = 0; a < 10; ++a) X.col(a) = m.x[m.tets[e][a]];
    Tet10Matrix Ke;
    compute_tet10_stiffness(X, lame, Ke, static_cast<long>(e));
    for (int a = 0; a < 10; ++a)
      for (int b = 0; b < 10; ++b)
        K.block<3, 3>(3 * m.tets[e][a], 3 * m.tets[e][b]) += Ke.block<3, 3>(3 * a, 3 * b);
  }
  std::vector<int> in, bd;
  for (int i = 0; i < n; ++i) {
    const Vec3& p = m.x[i];
    const bool boundary = (p.array() < 1e-12).any() || (p.array() > 2.0 - 1e-12).any();
    for (int d = 0; d < 3; ++d) (boundary ? bd : in).push_back(3 * i + d);
  }
  VecX ub(bd.size()), ue(in.size());
  for (std::size_t r = 0; r < bd.size(); ++r) ub(r) = exact(m.x[bd[r] / 3])(bd[r] % 3);
  for (std::size_t r = 0; r < in.size(); ++r) ue(r) = exact(m.x[in[r] / 3])(in[r] % 3);
  MatX Kii(in.size(), in.size()), Kib(in.size(), bd.size());
  for (std::size_t r = 0; r < in.size(); ++r) {
    for (std::size_t c = 0; c < in.size(); ++c) Kii(r, c) = K(in[r], in[c]);
    for (std::size_t c = 0; c < bd.size(); ++c) Kib(r, c) = K(in[r], bd[c]);
  }
  const VecX ui = Kii.ldlt().solve(-Kib * ub);
  EXPECT_GT(in.size(), 50u);  // the patch really has interior unknowns
  return (ui - ue).cwiseAbs().maxCoeff() / ub.cwiseAbs().maxCoeff();
}

TEST(Tet10, ConstantStrainPatchTestPassesToOneInTenBillion) {
  const PatchMesh m = patch_mesh();
  Mat3 A;
  A << 1.0, 0.3, -0.2, 0.4, -0.7, 0.25, -0.1, 0.6, 0.5;
  A *= 1e-4;
  const Vec3 c(1e-5, -2e-5, 3e-5);
  EXPECT_LT(patch_error(m, [&](const Vec3& x) { return Vec3(c + A * x); }), 1e-10);
  // The stress recovered in a distorted element equals D ε of the field.
  const Mat3 eps = 0.5 * (A + A.transpose());
  Vec6 e6;
  e6 << eps(0, 0), eps(1, 1), eps(2, 2), 2 * eps(0, 1), 2 * eps(1, 2), 2 * eps(2, 0);
  const Vec6 s_exact = isotropic_elasticity_matrix(kE, kNu) * e6;
  Tet10Nodes X;
  Tet10Vector u;
  for (int a = 0; a < 10; ++a) {
    X.col(a) = m.x[m.tets[7][a]];
    u.segment<3>(3 * a) = c + A * X.col(a);
  }
  const auto S = compute_tet10_quadrature_stresses(X, lame_from_young_poisson(kE, kNu), u);
  for (int g = 0; g < 4; ++g)
    EXPECT_LT((S.col(g) - s_exact).cwiseAbs().maxCoeff(), 1e-10 * s_exact.cwiseAbs().maxCoeff());
}

TEST(Tet10, PureBendingQuadraticFieldIsReproducedExactly) {
  // Exact elasticity solution of pure bending (σxx = E κ z, all else 0, no body force). The field
  // is quadratic, so it lies in the tet10 space and Galerkin with exact quadrature recovers it.
  const double k = 1e-4;
  auto exact = [&](const Vec3& x) {
    return Vec3(k * x(0) * x(2), -kNu * k * x(1) * x(2),
                -0.5 * k * (x(0) * x(0) + kNu * (x(2) * x(2) - x(1) * x(1))));
  };
  EXPECT_LT(patch_error(patch_mesh(), exact), 1e-10);
}

}  // namespace
}  // namespace stiffx::fem
