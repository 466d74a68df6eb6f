#include "fem/element/solid_common.hpp"

#include <cmath>

#include "core/errors.hpp"

namespace stiffx::fem {

LameParameters lame_from_young_poisson(double E, double nu) {
  STIFFX_CHECK(E > 0.0 && std::isfinite(E), InputError,
               "Young's modulus must be positive and finite, got E = " << E << " Pa");
  STIFFX_CHECK(nu > -1.0 && nu < 0.5, InputError,
               "Poisson's ratio must lie in (-1, 0.5), got nu = " << nu);
  LameParameters p;
  p.mu = E / (2.0 * (1.0 + nu));
  p.lambda = E * nu / ((1.0 + nu) * (1.0 - 2.0 * nu));
  return p;
}

Mat6 isotropic_elasticity_matrix(double E, double nu) {
  const LameParameters p = lame_from_young_poisson(E, nu);
  Mat6 D = Mat6::Zero();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) D(i, j) = p.lambda;
    D(i, i) = p.lambda + 2.0 * p.mu;
    D(i + 3, i + 3) = p.mu;
  }
  return D;
}

double von_mises(const Vec6& s) {
  const double dxy = s(0) - s(1), dyz = s(1) - s(2), dzx = s(2) - s(0);
  return std::sqrt(0.5 * (dxy * dxy + dyz * dyz + dzx * dzx) +
                   3.0 * (s(3) * s(3) + s(4) * s(4) + s(5) * s(5)));
}

const std::array<TetQuadraturePoint, 4>& tet_rule_4point() {
  static const std::array<TetQuadraturePoint, 4> rule = [] {
    // a = (5 + 3√5)/20, b = (5 − √5)/20: the points lie on the lines from the centroid to the
    // vertices.
    const double a = (5.0 + 3.0 * std::sqrt(5.0)) / 20.0;
    const double b = (5.0 - std::sqrt(5.0)) / 20.0;
    const double w = 1.0 / 24.0;
    return std::array<TetQuadraturePoint, 4>{{{{b, b, b}, w},  // nearest vertex 0
                                              {{a, b, b}, w},
                                              {{b, a, b}, w},
                                              {{b, b, a}, w}}};
  }();
  return rule;
}

}  // namespace stiffx::fem
