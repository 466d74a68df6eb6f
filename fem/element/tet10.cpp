#include "fem/element/tet10.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/errors.hpp"

namespace stiffx::fem {
namespace {

using Dn = Eigen::Matrix<double, 10, 3>;

struct Precomputed {
  std::array<Dn, 4> dN;  // at the 4 quadrature points
  std::array<Eigen::Matrix<double, 10, 1>, 4> N;
  std::array<double, 4> w;
};

const Precomputed& precomputed() {
  static const Precomputed p = [] {
    Precomputed q;
    const auto& rule = tet_rule_4point();
    for (int g = 0; g < 4; ++g) {
      q.dN[g] = tet10_shape_derivatives(rule[g].xi);
      q.N[g] = tet10_shape(rule[g].xi);
      q.w[g] = rule[g].weight;
    }
    return q;
  }();
  return p;
}

// Gradients of the shape functions in physical space, G = dN J⁻¹, and det J.
inline double physical_gradients(const Tet10Nodes& X, const Dn& dN, Dn& G, long element_id) {
  const Mat3 J = X * dN;  // J_ik = ∂x_i/∂ξ_k
  const double det = J.determinant();
  STIFFX_CHECK(det > 0.0 && std::isfinite(det), BadElement,
               "tet10 element " << element_id << ": det J = " << det
                                << " <= 0 at a quadrature point (inverted or degenerate element)");
  G.noalias() = dN * J.inverse();
  return det;
}

}  // namespace

void compute_tet10_stiffness(const Tet10Nodes& X, const LameParameters& lame, Tet10Matrix& K,
                             long element_id) {
  const Precomputed& p = precomputed();
  K.setZero();
  Dn G;
  for (int g = 0; g < 4; ++g) {
    const double c = p.w[g] * physical_gradients(X, p.dN[g], G, element_id);
    const double cl = c * lame.lambda, cm = c * lame.mu;
    // Isotropic BᵀDB in index form: K_ab,ij = λ G_ai G_bj + μ G_aj G_bi + μ δ_ij (G_a · G_b).
    // Upper block triangle only, mirrored below; ~3× fewer flops than the B-matrix product.
    for (int a = 0; a < 10; ++a) {
      for (int b = a; b < 10; ++b) {
        const double s = cm * (G(a, 0) * G(b, 0) + G(a, 1) * G(b, 1) + G(a, 2) * G(b, 2));
        for (int i = 0; i < 3; ++i) {
          for (int j = 0; j < 3; ++j) {
            K(3 * a + i, 3 * b + j) += cl * G(a, i) * G(b, j) + cm * G(a, j) * G(b, i);
          }
          K(3 * a + i, 3 * b + i) += s;
        }
      }
    }
  }
  // Mirror so that K is symmetric bit for bit (CHOLMOD reads one triangle; assembly may read
  // either).
  for (int a = 0; a < 10; ++a) {
    for (int i = 0; i < 3; ++i)
      for (int j = i + 1; j < 3; ++j) K(3 * a + j, 3 * a + i) = K(3 * a + i, 3 * a + j);
    for (int b = a + 1; b < 10; ++b)
      K.block<3, 3>(3 * b, 3 * a) = K.block<3, 3>(3 * a, 3 * b).transpose();
  }
}

void compute_tet10_body_force(const Tet10Nodes& X, const Vec3& b, Tet10Vector& f, long element_id) {
  const Precomputed& p = precomputed();
  f.setZero();
  Dn G;
  for (int g = 0; g < 4; ++g) {
    const double c = p.w[g] * physical_gradients(X, p.dN[g], G, element_id);
    for (int a = 0; a < 10; ++a) f.segment<3>(3 * a) += (c * p.N[g](a)) * b;
  }
}

double compute_tet10_volume(const Tet10Nodes& X, long element_id) {
  const Precomputed& p = precomputed();
  double v = 0.0;
  Dn G;
  for (int g = 0; g < 4; ++g) v += p.w[g] * physical_gradients(X, p.dN[g], G, element_id);
  return v;
}

double tet10_min_scaled_jacobian(const Tet10Nodes& X) {
  const auto& rule = tet_rule_4point();
  double vol = 0.0, min_det = std::numeric_limits<double>::infinity();
  for (const auto& q : rule) {
    const double d = (X * tet10_shape_derivatives(q.xi)).determinant();
    vol += q.weight * d;
    min_det = std::min(min_det, d);
  }
  for (const auto& xi : tet10_reference::kVtkNodeCoordinates)
    min_det = std::min(min_det, (X * tet10_shape_derivatives(xi)).determinant());
  if (!(vol > 0.0)) return min_det > 0.0 ? 0.0 : -1.0;
  return min_det / (6.0 * vol);
}

Vec6 compute_tet10_stress(const Tet10Nodes& X, const LameParameters& lame, const Tet10Vector& u,
                          const std::array<double, 3>& xi, long element_id) {
  const Dn dN = tet10_shape_derivatives(xi);
  Dn G;
  physical_gradients(X, dN, G, element_id);
  // Displacement gradient H_ij = ∂u_i/∂x_j.
  const Eigen::Map<const Eigen::Matrix<double, 3, 10>> U(u.data());
  const Mat3 H = U * G;
  const Mat3 eps = 0.5 * (H + H.transpose());
  const double tr = eps.trace();
  Mat3 sig = 2.0 * lame.mu * eps;
  sig.diagonal().array() += lame.lambda * tr;
  Vec6 s;
  s << sig(0, 0), sig(1, 1), sig(2, 2), sig(0, 1), sig(1, 2), sig(2, 0);
  return s;
}

Eigen::Matrix<double, 6, 4> compute_tet10_quadrature_stresses(const Tet10Nodes& X,
                                                              const LameParameters& lame,
                                                              const Tet10Vector& u,
                                                              long element_id) {
  Eigen::Matrix<double, 6, 4> S;
  const auto& rule = tet_rule_4point();
  for (int g = 0; g < 4; ++g) S.col(g) = compute_tet10_stress(X, lame, u, rule[g].xi, element_id);
  return S;
}

}  // namespace stiffx::fem
