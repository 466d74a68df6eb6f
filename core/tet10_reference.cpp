#include "core/tet10_reference.hpp"

namespace stiffx::tet10_reference {
namespace {

void barycentric(const std::array<double, 3>& xi, double L[4]) {
  L[0] = 1.0 - xi[0] - xi[1] - xi[2];
  L[1] = xi[0];
  L[2] = xi[1];
  L[3] = xi[2];
}

// ∂L_a/∂ξ_k
constexpr double kDL[4][3] = {{-1, -1, -1}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};

}  // namespace

Eigen::Matrix<double, 10, 1> shape(const std::array<double, 3>& xi) {
  double L[4];
  barycentric(xi, L);
  Eigen::Matrix<double, 10, 1> N;
  for (int a = 0; a < 4; ++a) N(a) = L[a] * (2.0 * L[a] - 1.0);
  for (int e = 0; e < 6; ++e) N(4 + e) = 4.0 * L[kVtkEdges[e][0]] * L[kVtkEdges[e][1]];
  return N;
}

Eigen::Matrix<double, 10, 3> shape_derivatives(const std::array<double, 3>& xi) {
  double L[4];
  barycentric(xi, L);
  Eigen::Matrix<double, 10, 3> dN;
  for (int k = 0; k < 3; ++k) {
    for (int a = 0; a < 4; ++a) dN(a, k) = (4.0 * L[a] - 1.0) * kDL[a][k];
    for (int e = 0; e < 6; ++e) {
      const int i = kVtkEdges[e][0], j = kVtkEdges[e][1];
      dN(4 + e, k) = 4.0 * (kDL[i][k] * L[j] + L[i] * kDL[j][k]);
    }
  }
  return dN;
}

}  // namespace stiffx::tet10_reference
