#pragma once
// Closed-form references shared by the fem tests (independent of the element code: written from
// the textbook formulas, not from fem/element/timoshenko_beam.cpp).
#include "core/spatial.hpp"
#include "fem/model.hpp"

namespace stiffx::fem::testing {

/// Tip compliance (6×6, base frame, about the tip) of a prismatic Timoshenko cantilever clamped
/// at `root` with its tip at `tip`, local y along the part of `y_hint` normal to the beam:
/// u_x = L/EA F_x; u_y = (L³/3EI_z + L/κGA) F_y + L²/2EI_z M_z; θ_z = L²/2EI_z F_y + L/EI_z M_z;
/// u_z = (L³/3EI_y + L/κGA) F_z − L²/2EI_y M_y; θ_y = −L²/2EI_y F_z + L/EI_y M_y; θ_x = L/GJ M_x.
inline Mat6 cantilever_tip_compliance(const Material& m, const Section& s, const Vec3& root,
                                      const Vec3& tip, const Vec3& y_hint) {
  const Vec3 ex = (tip - root).normalized();
  const double L = (tip - root).norm();
  const Vec3 ey = (y_hint - y_hint.dot(ex) * ex).normalized();
  Mat3 R;
  R << ex, ey, ex.cross(ey);
  const double E = m.E, G = m.G;
  const double sy = s.ky > 0 ? L / (s.ky * G * s.A) : 0.0;
  const double sz = s.kz > 0 ? L / (s.kz * G * s.A) : 0.0;
  Mat6 C = Mat6::Zero();
  C(0, 0) = L / (E * s.A);
  C(1, 1) = L * L * L / (3 * E * s.Iz) + sy;
  C(1, 5) = C(5, 1) = L * L / (2 * E * s.Iz);
  C(5, 5) = L / (E * s.Iz);
  C(2, 2) = L * L * L / (3 * E * s.Iy) + sz;
  C(2, 4) = C(4, 2) = -L * L / (2 * E * s.Iy);
  C(4, 4) = L / (E * s.Iy);
  C(3, 3) = L / (G * s.J);
  const Mat6 R6 = rotate6(R);
  return R6 * C * R6.transpose();
}

}  // namespace stiffx::fem::testing
