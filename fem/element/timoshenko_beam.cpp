#include "fem/element/timoshenko_beam.hpp"

#include <cmath>

#include "core/errors.hpp"

namespace stiffx::fem {

Mat3 beam_local_axes(const Vec3& xa, const Vec3& xb, const Vec3& orientation) {
  const Vec3 d = xb - xa;
  const double L = d.norm();
  STIFFX_CHECK(L > 0 && std::isfinite(L), InputError, "beam has zero or non-finite length");
  const Vec3 ex = d / L;
  const Vec3 y_raw = orientation - orientation.dot(ex) * ex;
  STIFFX_CHECK(y_raw.norm() > 1e-6 * orientation.norm() && orientation.norm() > 0, InputError,
               "beam orientation vector (" << orientation.transpose()
                                           << ") is parallel to the beam axis (" << ex.transpose()
                                           << ")");
  Mat3 R;
  R.col(0) = ex;
  R.col(1) = y_raw.normalized();
  R.col(2) = ex.cross(R.col(1));
  return R;
}

Mat12 timoshenko_local_stiffness(const Material& mat, const Section& s, double L) {
  STIFFX_CHECK(L > 0, InputError, "beam length must be > 0");
  const double E = mat.E, G = mat.G;
  // Φ = 12 E I / (κ G A L²); κ = 0 means shear-rigid (Φ = 0).
  const double phi_y = s.ky > 0 ? 12.0 * E * s.Iz / (G * s.ky * s.A * L * L) : 0.0;
  const double phi_z = s.kz > 0 ? 12.0 * E * s.Iy / (G * s.kz * s.A * L * L) : 0.0;
  Mat12 K = Mat12::Zero();
  const double L2 = L * L, L3 = L2 * L;

  const double ka = E * s.A / L;  // axial
  K(0, 0) = K(6, 6) = ka;
  K(0, 6) = K(6, 0) = -ka;
  const double kt = G * s.J / L;  // torsion
  K(3, 3) = K(9, 9) = kt;
  K(3, 9) = K(9, 3) = -kt;

  // Bending in the x-y plane: dofs v (1, 7) and θz (5, 11); θz = +dv/dx.
  {
    const double c = E * s.Iz / ((1.0 + phi_y) * L3);
    const int v_a = 1, t_a = 5, v_b = 7, t_b = 11;
    K(v_a, v_a) = K(v_b, v_b) = 12 * c;
    K(v_a, v_b) = K(v_b, v_a) = -12 * c;
    K(v_a, t_a) = K(t_a, v_a) = K(v_a, t_b) = K(t_b, v_a) = 6 * L * c;
    K(v_b, t_a) = K(t_a, v_b) = K(v_b, t_b) = K(t_b, v_b) = -6 * L * c;
    K(t_a, t_a) = K(t_b, t_b) = (4 + phi_y) * L2 * c;
    K(t_a, t_b) = K(t_b, t_a) = (2 - phi_y) * L2 * c;
  }
  // Bending in the x-z plane: dofs w (2, 8) and θy (4, 10); θy = −dw/dx flips the coupling signs.
  {
    const double c = E * s.Iy / ((1.0 + phi_z) * L3);
    const int w_a = 2, t_a = 4, w_b = 8, t_b = 10;
    K(w_a, w_a) = K(w_b, w_b) = 12 * c;
    K(w_a, w_b) = K(w_b, w_a) = -12 * c;
    K(w_a, t_a) = K(t_a, w_a) = K(w_a, t_b) = K(t_b, w_a) = -6 * L * c;
    K(w_b, t_a) = K(t_a, w_b) = K(w_b, t_b) = K(t_b, w_b) = 6 * L * c;
    K(t_a, t_a) = K(t_b, t_b) = (4 + phi_z) * L2 * c;
    K(t_a, t_b) = K(t_b, t_a) = (2 - phi_z) * L2 * c;
  }
  return K;
}

Mat12 beam_global_to_local(const Mat3& R) {
  Mat12 T = Mat12::Zero();
  for (int k = 0; k < 4; ++k) T.block<3, 3>(3 * k, 3 * k) = R.transpose();
  return T;
}

namespace {
struct BeamGeometry {
  Mat3 R;
  double L;
};
BeamGeometry geometry(const Model& model, const BeamElement& beam) {
  const Vec3& xa = model.nodes[beam.node_a].x;
  const Vec3& xb = model.nodes[beam.node_b].x;
  return {beam_local_axes(xa, xb, beam.orientation), (xb - xa).norm()};
}
}  // namespace

Mat12 timoshenko_global_stiffness(const Model& model, const BeamElement& beam) {
  const BeamGeometry g = geometry(model, beam);
  const Mat12 T = beam_global_to_local(g.R);
  const Mat12 K_local =
      timoshenko_local_stiffness(model.materials[beam.material], model.sections[beam.section], g.L);
  return T.transpose() * K_local * T;
}

Vec12 timoshenko_gravity_load(const Model& model, const BeamElement& beam, const Vec3& gravity) {
  const BeamGeometry g = geometry(model, beam);
  const double mass_per_length =
      model.materials[beam.material].rho * model.sections[beam.section].A;
  const Vec3 q = g.R.transpose() * (mass_per_length * gravity);  // local load per length
  const double L = g.L;
  Vec12 f = Vec12::Zero();
  f(0) = f(6) = q.x() * L / 2;
  f(1) = f(7) = q.y() * L / 2;
  f(2) = f(8) = q.z() * L / 2;
  f(5) = q.y() * L * L / 12;  // x-y plane: θz = +dv/dx
  f(11) = -q.y() * L * L / 12;
  f(4) = -q.z() * L * L / 12;  // x-z plane: θy = −dw/dx
  f(10) = q.z() * L * L / 12;
  return beam_global_to_local(g.R).transpose() * f;
}

BeamSectionForces compute_beam_section_forces(const Model& model, const BeamElement& beam,
                                              const Vec12& u_e) {
  const BeamGeometry g = geometry(model, beam);
  const Mat12 T = beam_global_to_local(g.R);
  const Mat12 K_local =
      timoshenko_local_stiffness(model.materials[beam.material], model.sections[beam.section], g.L);
  const Vec12 f = K_local * (T * u_e);  // end forces the nodes apply to the element, local axes
  BeamSectionForces out;
  out.at_a = -f.head<6>();
  out.at_b = f.tail<6>();
  return out;
}

Mat6 timoshenko_cantilever_compliance(const Material& m, const Section& s, double L) {
  const double E = m.E, G = m.G;
  // A shear factor of 0 means shear-rigid (Section).
  const double shear_y = s.ky > 0 ? L / (G * s.ky * s.A) : 0.0;
  const double shear_z = s.kz > 0 ? L / (G * s.kz * s.A) : 0.0;
  Mat6 C = Mat6::Zero();
  C(0, 0) = L / (E * s.A);
  C(3, 3) = L / (G * s.J);
  C(1, 1) = L * L * L / (3 * E * s.Iz) + shear_y;
  C(1, 5) = C(5, 1) = L * L / (2 * E * s.Iz);
  C(5, 5) = L / (E * s.Iz);
  C(2, 2) = L * L * L / (3 * E * s.Iy) + shear_z;
  C(2, 4) = C(4, 2) = -L * L / (2 * E * s.Iy);
  C(4, 4) = L / (E * s.Iy);
  return C;
}

}  // namespace stiffx::fem
