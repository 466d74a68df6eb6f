#include "fem/element/tet10_stress_stiffness.hpp"

#include <cmath>

#include "core/errors.hpp"

namespace stiffx::fem {

void compute_tet10_stress_stiffness(const Tet10Nodes& X, const Tet10QuadratureStresses& sigma,
                                    Tet10Matrix& K, long element_id) {
  using Dn = Eigen::Matrix<double, 10, 3>;
  static const std::array<Dn, 4> dN = [] {
    std::array<Dn, 4> d;
    for (int g = 0; g < 4; ++g) d[g] = tet10_shape_derivatives(tet_rule_4point()[g].xi);
    return d;
  }();
  // The scalar 10×10 A_ab = Σ_g w_g det J ∇N_aᵀ σ_g ∇N_b; K_σ = A ⊗ I₃.
  Eigen::Matrix<double, 10, 10> A = Eigen::Matrix<double, 10, 10>::Zero();
  for (int g = 0; g < 4; ++g) {
    const Mat3 J = X * dN[g];  // J_ik = ∂x_i/∂ξ_k
    const double det = J.determinant();
    STIFFX_CHECK(det > 0.0 && std::isfinite(det), BadElement,
                 "tet10 element " << element_id << ": det J = " << det
                                  << " <= 0 at a quadrature point (inverted or degenerate)");
    const Dn G = dN[g] * J.inverse();  // row a = ∇N_aᵀ
    const Vec6& s = sigma.col(g);
    Mat3 S;
    S << s(0), s(3), s(5), s(3), s(1), s(4), s(5), s(4), s(2);
    A.noalias() += (tet_rule_4point()[g].weight * det) * (G * S * G.transpose());
  }
  K.setZero();
  for (int a = 0; a < 10; ++a)
    for (int b = 0; b < 10; ++b) {
      // Mirrored from the upper triangle: symmetric bit for bit.
      const double v = a <= b ? A(a, b) : A(b, a);
      for (int i = 0; i < 3; ++i) K(3 * a + i, 3 * b + i) = v;
    }
}

void compute_tet10_stress_stiffness(const Tet10Nodes& X, const LameParameters& lame,
                                    const Tet10Vector& u, Tet10Matrix& K, long element_id) {
  compute_tet10_stress_stiffness(X, compute_tet10_quadrature_stresses(X, lame, u, element_id), K,
                                 element_id);
}

}  // namespace stiffx::fem
