#include "fem/element/tet4.hpp"

#include <cmath>

#include "core/errors.hpp"

namespace stiffx::fem {
namespace {

// Physical gradients of the 4 linear shape functions (rows) and the volume.
double gradients(const Tet4Nodes& X, Eigen::Matrix<double, 4, 3>& G, long element_id) {
  Mat3 J;
  for (int k = 0; k < 3; ++k) J.col(k) = X.col(k + 1) - X.col(0);
  const double det = J.determinant();
  STIFFX_CHECK(det > 0.0 && std::isfinite(det), BadElement,
               "tet4 element " << element_id << ": det J = " << det
                               << " <= 0 (inverted or degenerate element)");
  const Mat3 Jinv = J.inverse();
  // N0 = 1 − ξ − η − ζ, N_k = ξ_k: ∂N/∂x = ∂N/∂ξ J⁻¹.
  G.row(0) = -(Jinv.row(0) + Jinv.row(1) + Jinv.row(2));
  for (int k = 0; k < 3; ++k) G.row(k + 1) = Jinv.row(k);
  return det / 6.0;
}

}  // namespace

double tet4_signed_volume(const Tet4Nodes& X) {
  Mat3 J;
  for (int k = 0; k < 3; ++k) J.col(k) = X.col(k + 1) - X.col(0);
  return J.determinant() / 6.0;
}

void compute_tet4_stiffness(const Tet4Nodes& X, const LameParameters& lame, Tet4Matrix& K,
                            long element_id) {
  Eigen::Matrix<double, 4, 3> G;
  const double V = gradients(X, G, element_id);
  const double cl = V * lame.lambda, cm = V * lame.mu;
  for (int a = 0; a < 4; ++a) {
    for (int b = 0; b < 4; ++b) {
      const double s = cm * G.row(a).dot(G.row(b));
      for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j)
          K(3 * a + i, 3 * b + j) = cl * G(a, i) * G(b, j) + cm * G(a, j) * G(b, i);
        K(3 * a + i, 3 * b + i) += s;
      }
    }
  }
}

void compute_tet4_body_force(const Tet4Nodes& X, const Vec3& b, Tet4Vector& f, long element_id) {
  Eigen::Matrix<double, 4, 3> G;
  const double V = gradients(X, G, element_id);
  for (int a = 0; a < 4; ++a) f.segment<3>(3 * a) = 0.25 * V * b;
}

Vec6 compute_tet4_stress(const Tet4Nodes& X, const LameParameters& lame, const Tet4Vector& u,
                         long element_id) {
  Eigen::Matrix<double, 4, 3> G;
  gradients(X, G, element_id);
  const Eigen::Map<const Eigen::Matrix<double, 3, 4>> U(u.data());
  const Mat3 H = U * G;
  const Mat3 eps = 0.5 * (H + H.transpose());
  Mat3 sig = 2.0 * lame.mu * eps;
  sig.diagonal().array() += lame.lambda * eps.trace();
  Vec6 s;
  s << sig(0, 0), sig(1, 1), sig(2, 2), sig(0, 1), sig(1, 2), sig(2, 0);
  return s;
}

}  // namespace stiffx::fem
