#include "analytic/euler_buckling.hpp"

#include <algorithm>
#include <cmath>

#include "core/constants.hpp"
#include "core/errors.hpp"

namespace stiffx::analytic {

double euler_uniform_load(double EI, double L) {
  STIFFX_CHECK(EI > 0 && L > 0, InputError,
               "Euler load: EI and L must be > 0 (got " << EI << ", " << L << ")");
  return kPi * kPi * EI / (L * L);
}

double stepped_column_function(double P, double EI1, double L1, double EI2, double L2) {
  const double k1 = std::sqrt(P / EI1), k2 = std::sqrt(P / EI2);
  return std::sin(k1 * L1) * std::cos(k2 * L2) / k1 + std::cos(k1 * L1) * std::sin(k2 * L2) / k2;
}

double stepped_column_critical_load(double EI1, double L1, double EI2, double L2) {
  STIFFX_CHECK(EI1 > 0 && EI2 > 0 && L1 > 0 && L2 >= 0, InputError,
               "stepped column: EI1, EI2, L1 must be > 0 and L2 >= 0 (got "
                   << EI1 << ", " << L1 << ", " << EI2 << ", " << L2 << ")");
  if (L2 == 0) return euler_uniform_load(EI1, L1);
  const double L = L1 + L2;
  double a = kPi * kPi * std::min(EI1, EI2) / (L * L);
  double b = std::min(euler_uniform_load(EI1, L1), euler_uniform_load(EI2, L2));
  const auto f = [&](double P) { return stepped_column_function(P, EI1, L1, EI2, L2); };
  if (f(a) <= 0) return a;  // equal sections: the root is the lower bound itself
  if (f(b) >= 0) return b;
  // Bisection: f(a) > 0 > f(b) with one root between; 1e-14 relative is two digits above the
  // spacing of doubles, and at most ~60 halvings of a bracket of ratio EI_max/EI_min.
  while (b - a > 1e-14 * b) {
    const double m = 0.5 * (a + b);
    (f(m) > 0 ? a : b) = m;
  }
  return 0.5 * (a + b);
}

double engesser_shear_correction(double P_E, double kappa_G_A) {
  STIFFX_CHECK(
      P_E > 0 && kappa_G_A > 0, InputError,
      "Engesser correction: P_E and κGA must be > 0 (got " << P_E << ", " << kappa_G_A << ")");
  return P_E / (1 + P_E / kappa_G_A);
}

LegBuckling leg_buckling(const ElasticLimb& limb, double axial_force, bool shear) {
  const std::size_t n = limb.segments.size();
  STIFFX_CHECK(n == 1 || n == 2, InputError,
               "limb '" << limb.name << "': the buckling check takes a leg of one or two "
                        << "segments (got " << n << ")");
  double EI[2] = {0, 0}, L[2] = {0, 0}, shear_compliance = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const ElasticSegment& s = limb.segments[i];
    const double c = std::max(s.compliance[4], s.compliance[5]);
    STIFFX_CHECK(c > 0, InputError,
                 "limb '" << limb.name << "', segment " << i << ": no bending compliance");
    EI[i] = 1 / c;
    L[i] = (s.end - s.start).norm();
    shear_compliance += L[i] * std::max(s.compliance[1], s.compliance[2]);
  }
  LegBuckling out;
  out.limb = limb.name;
  out.euler_load = n == 1 ? euler_uniform_load(EI[0], L[0])
                          : stepped_column_critical_load(EI[0], L[0], EI[1], L[1]);
  out.critical_load = out.euler_load;
  if (shear && shear_compliance > 0)
    out.critical_load = engesser_shear_correction(out.euler_load, (L[0] + L[1]) / shear_compliance);
  out.compression = -axial_force;
  out.in_tension = out.compression <= 0;
  if (!out.in_tension) out.margin = out.critical_load / out.compression;
  return out;
}

}  // namespace stiffx::analytic
