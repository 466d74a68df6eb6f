#include "fem/element/beam_geometric_stiffness.hpp"

#include <array>
#include <cmath>

#include "core/errors.hpp"

namespace stiffx::fem {

namespace {

/// d/dx of the Timoshenko element's transverse shape functions (interdependent interpolation) at
/// ξ = x/L, for the dofs (v_a, θ_a, v_b, θ_b) with θ = +dv/dx at Φ = 0.
Eigen::Vector4d transverse_shape_slopes(double xi, double L, double phi) {
  const double s = 1.0 / (1.0 + phi);
  Eigen::Vector4d d;
  d(0) = s * (6 * xi * xi - 6 * xi - phi) / L;
  d(1) = s * (3 * xi * xi - (4 + phi) * xi + (1 + phi / 2));
  d(2) = s * (-6 * xi * xi + 6 * xi + phi) / L;
  d(3) = s * (3 * xi * xi - (2 - phi) * xi - phi / 2);
  return d;
}

/// ∫ N(x) (v'² + w'²) dx with N linear from N_a to N_b: 3-point Gauss is exact (the integrand is
/// a quintic in x).
void add_axial_force_terms(double L, double phi_y, double phi_z, double N_a, double N_b, Mat12& K) {
  const double g = std::sqrt(0.6) / 2;
  const std::array<double, 3> xi{0.5 - g, 0.5, 0.5 + g};
  const std::array<double, 3> w{5.0 / 18, 8.0 / 18, 5.0 / 18};
  // x-y plane: v (1, 7), θz (5, 11), θz = +dv/dx. x-z plane: w (2, 8), θy (4, 10), θy = −dw/dx,
  // so w = N₁w_a − N₂θy_a + N₃w_b − N₄θy_b.
  const std::array<int, 4> xy{1, 5, 7, 11}, xz{2, 4, 8, 10};
  const std::array<double, 4> xz_sign{1, -1, 1, -1};
  for (int q = 0; q < 3; ++q) {
    const double N = N_a + (N_b - N_a) * xi[q];
    const double c = w[q] * L * N;
    const Eigen::Vector4d dy = transverse_shape_slopes(xi[q], L, phi_y);
    const Eigen::Vector4d dz = transverse_shape_slopes(xi[q], L, phi_z);
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) {
        K(xy[i], xy[j]) += c * dy(i) * dy(j);
        K(xz[i], xz[j]) += c * xz_sign[i] * xz_sign[j] * dz(i) * dz(j);
      }
  }
}

/// Torsion, bending-moment and Wagner terms of McGuire, Gallagher & Ziemian eq 9.18 (upper
/// triangle, then mirrored). M*1 are the end forces on the element at a (= −section force), M*2
/// at b (= section force); Mx2 the torque.
void add_moment_terms(const Section& s, double L, double N, double Mx2, double My1, double Mz1,
                      double My2, double Mz2, Mat12& K) {
  Mat12 U = Mat12::Zero();
  U(1, 3) = My1 / L;
  U(1, 4) = Mx2 / L;
  U(1, 9) = My2 / L;
  U(1, 10) = -Mx2 / L;
  U(2, 3) = Mz1 / L;
  U(2, 5) = Mx2 / L;
  U(2, 9) = Mz2 / L;
  U(2, 11) = -Mx2 / L;
  U(3, 4) = -(2 * Mz1 - Mz2) / 6;
  U(3, 5) = (2 * My1 - My2) / 6;
  U(3, 7) = -My1 / L;
  U(3, 8) = -Mz1 / L;
  U(3, 10) = -(Mz1 + Mz2) / 6;
  U(3, 11) = (My1 + My2) / 6;
  U(4, 7) = -Mx2 / L;
  U(4, 9) = -(Mz1 + Mz2) / 6;
  U(4, 11) = Mx2 / 2;
  U(5, 8) = -Mx2 / L;
  U(5, 9) = (My1 + My2) / 6;
  U(5, 10) = -Mx2 / 2;
  U(7, 9) = -My2 / L;
  U(7, 10) = Mx2 / L;
  U(8, 9) = -Mz2 / L;
  U(8, 11) = Mx2 / L;
  U(9, 10) = (Mz1 - 2 * Mz2) / 6;
  U(9, 11) = -(My1 - 2 * My2) / 6;
  K += U + U.transpose();
  const double wagner = N * (s.Iy + s.Iz) / (s.A * L);
  K(3, 3) += wagner;
  K(9, 9) += wagner;
  K(3, 9) -= wagner;
  K(9, 3) -= wagner;
}

}  // namespace

Mat12 beam_local_geometric_stiffness(const Section& s, double L, double phi_y, double phi_z,
                                     const BeamSectionForces& f) {
  STIFFX_CHECK(L > 0 && std::isfinite(L), InputError, "geometric stiffness: beam length " << L);
  STIFFX_CHECK(phi_y >= 0 && phi_z >= 0, InputError, "geometric stiffness: negative shear term");
  Mat12 K = Mat12::Zero();
  add_axial_force_terms(L, phi_y, phi_z, f.at_a(0), f.at_b(0), K);
  const double N = 0.5 * (f.at_a(0) + f.at_b(0));
  add_moment_terms(s, L, N, f.at_b(3), -f.at_a(4), -f.at_a(5), f.at_b(4), f.at_b(5), K);
  return K;
}

Mat12 beam_geometric_stiffness(const Model& model, const BeamElement& beam,
                               const BeamSectionForces& f) {
  const Vec3& xa = model.nodes[beam.node_a].x;
  const Vec3& xb = model.nodes[beam.node_b].x;
  const double L = (xb - xa).norm();
  const Mat12 T = beam_global_to_local(beam_local_axes(xa, xb, beam.orientation));
  const Material& m = model.materials[beam.material];
  const Section& s = model.sections[beam.section];
  // The Φ of timoshenko_local_stiffness (κ = 0: shear-rigid).
  const double phi_y = s.ky > 0 ? 12.0 * m.E * s.Iz / (m.G * s.ky * s.A * L * L) : 0.0;
  const double phi_z = s.kz > 0 ? 12.0 * m.E * s.Iy / (m.G * s.kz * s.A * L * L) : 0.0;
  return T.transpose() * beam_local_geometric_stiffness(s, L, phi_y, phi_z, f) * T;
}

}  // namespace stiffx::fem
