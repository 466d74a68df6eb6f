#include "analytic/components.hpp"

#include <cmath>

#include "core/errors.hpp"

namespace stiffx::analytic {
namespace {

void check_positive(double v, const char* name) {
  STIFFX_CHECK(std::isfinite(v) && v > 0, InputError,
               "component stiffness: " << name << " must be positive and finite, got " << v);
}

}  // namespace

double axial_stiffness(double E, double A, double L) {
  check_positive(E, "E");
  check_positive(A, "A");
  check_positive(L, "L");
  return E * A / L;
}

double axial_stiffness_in_series(const std::vector<RodSegment>& segments) {
  STIFFX_CHECK(!segments.empty(), InputError, "axial_stiffness_in_series: no segment");
  double compliance = 0;
  for (const RodSegment& s : segments) compliance += 1.0 / axial_stiffness(s.E, s.A, s.length);
  return 1.0 / compliance;
}

double cantilever_tip_stiffness(double E, double I, double L) {
  check_positive(E, "E");
  check_positive(I, "I");
  check_positive(L, "L");
  return 3.0 * E * I / (L * L * L);
}

double stepped_cantilever_tip_stiffness(const std::vector<RodSegment>& segments_from_tip) {
  STIFFX_CHECK(!segments_from_tip.empty(), InputError,
               "stepped_cantilever_tip_stiffness: no segment");
  double compliance = 0;
  double s_in = 0;
  for (const RodSegment& seg : segments_from_tip) {
    check_positive(seg.E, "E");
    check_positive(seg.I, "I");
    check_positive(seg.length, "length");
    const double s_out = s_in + seg.length;
    // Unit-load method: δ = ∫ M m /EI with M = P s, m = s over the segment.
    compliance += (s_out * s_out * s_out - s_in * s_in * s_in) / (3.0 * seg.E * seg.I);
    s_in = s_out;
  }
  return 1.0 / compliance;
}

double song2020_kc1(double E, double r2, double r12, double I12, double I22) {
  check_positive(E, "E");
  check_positive(r12, "r12");
  check_positive(I12, "I12");
  check_positive(I22, "I22");
  STIFFX_CHECK(r2 > r12, InputError, "song2020_kc1: r2 = " << r2 << " must exceed r12 = " << r12);
  const double r22 = r2 - r12;
  return 3.0 * E / (r12 * r12 * r12 / I12 + r22 * (r2 * r2 + r12 * r12 + r2 * r12) / I22);
}

double song2020_kc2(double E, double r2, double r12, double I12, double I22) {
  check_positive(E, "E");
  check_positive(r12, "r12");
  check_positive(I12, "I12");
  check_positive(I22, "I22");
  STIFFX_CHECK(r2 > r12, InputError, "song2020_kc2: r2 = " << r2 << " must exceed r12 = " << r12);
  const double r22 = r2 - r12;
  return 3.0 * E / (r22 * r22 * r22 / I22 + (r12 * r12 * r12 + 3.0 * r22 * r2 * r12) / I12);
}

double torsion_stiffness(double G, double J, double L) {
  check_positive(G, "G");
  check_positive(J, "J");
  check_positive(L, "L");
  return G * J / L;
}

double bending_rotation_stiffness(double E, double I, double L) {
  check_positive(E, "E");
  check_positive(I, "I");
  check_positive(L, "L");
  return E * I / L;
}

double springs_in_series(const std::vector<double>& k) {
  STIFFX_CHECK(!k.empty(), InputError, "springs_in_series: no spring");
  double c = 0;
  for (double ki : k) {
    check_positive(ki, "spring stiffness");
    c += 1.0 / ki;
  }
  return 1.0 / c;
}

double springs_in_parallel(const std::vector<double>& k) {
  STIFFX_CHECK(!k.empty(), InputError, "springs_in_parallel: no spring");
  double sum = 0;
  for (double ki : k) {
    STIFFX_CHECK(std::isfinite(ki) && ki >= 0, InputError,
                 "springs_in_parallel: stiffness must be >= 0, got " << ki);
    sum += ki;
  }
  return sum;
}

}  // namespace stiffx::analytic
