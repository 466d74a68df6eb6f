#include "fem/element/tet4_stress_stiffness.hpp"

#include <cmath>

#include "core/errors.hpp"

namespace stiffx::fem {

void compute_tet4_stress_stiffness(const Tet4Nodes& X, const Vec6& s, Tet4Matrix& K,
                                   long element_id) {
  Mat3 J;  // columns x_k − x_0: ∂x/∂ξ of the linear map
  for (int k = 0; k < 3; ++k) J.col(k) = X.col(k + 1) - X.col(0);
  const double V = J.determinant() / 6.0;
  STIFFX_CHECK(
      V > 0.0 && std::isfinite(V), BadElement,
      "tet4 element " << element_id << ": signed volume " << V << " <= 0 (inverted or degenerate)");
  Eigen::Matrix<double, 4, 3> dN;  // ∂N_a/∂ξ_k of N = (1 − ξ − η − ζ, ξ, η, ζ)
  dN << -1, -1, -1, 1, 0, 0, 0, 1, 0, 0, 0, 1;
  const Eigen::Matrix<double, 4, 3> G = dN * J.inverse();
  Mat3 S;
  S << s(0), s(3), s(5), s(3), s(1), s(4), s(5), s(4), s(2);
  const Eigen::Matrix4d A = V * (G * S * G.transpose());
  K.setZero();
  for (int a = 0; a < 4; ++a)
    for (int b = 0; b < 4; ++b) {
      const double v = a <= b ? A(a, b) : A(b, a);  // symmetric bit for bit
      for (int i = 0; i < 3; ++i) K(3 * a + i, 3 * b + i) = v;
    }
}

void compute_tet4_stress_stiffness(const Tet4Nodes& X, const LameParameters& lame,
                                   const Tet4Vector& u, Tet4Matrix& K, long element_id) {
  compute_tet4_stress_stiffness(X, compute_tet4_stress(X, lame, u, element_id), K, element_id);
}

}  // namespace stiffx::fem
