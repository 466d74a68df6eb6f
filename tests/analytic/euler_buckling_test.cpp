// Euler buckling of a leg as a pinned-pinned strut (analytic/euler_buckling.hpp) against the
// stepped-column equation itself, its limits and Engesser's formula.
#include "analytic/euler_buckling.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "core/constants.hpp"
#include "core/errors.hpp"
#include "core/section.hpp"

namespace stiffx::analytic {
namespace {

constexpr double kE = 210e9, kNu = 0.3, kG = kE / (2 * (1 + kNu));

double circle_I(double d) {
  return kPi * std::pow(d, 4) / 64;
}
double tube_I(double d, double d_in) {
  return circle_I(d) - circle_I(d_in);
}

/// The case's stepped leg at home: steel tube d 50/40 mm over 400 mm, rod d 25 mm over the rest
/// of |A1 − B1| = 0.663470 m (cases/stewart_6sps.yaml).
constexpr double kL1 = 0.4, kL2 = 0.663470 - 0.4;
const double kEI1 = kE * tube_I(0.050, 0.040), kEI2 = kE * circle_I(0.025);

/// Bisection of g on [a, b] with g(a) g(b) < 0, written for the tests (not the library's).
template <class F>
double bisect(F g, double a, double b) {
  for (int i = 0; i < 200; ++i) {
    const double m = 0.5 * (a + b);
    ((g(a) > 0) == (g(m) > 0) ? a : b) = m;
  }
  return 0.5 * (a + b);
}

TEST(EulerBuckling, UniformStrutIsPiSquaredEIOverLSquared) {
  EXPECT_DOUBLE_EQ(euler_uniform_load(2.0e4, 0.8), kPi * kPi * 2.0e4 / 0.64);
  EXPECT_THROW(euler_uniform_load(0, 1), InputError);
}

TEST(EulerBuckling, StepMatchesTimoshenkoGereRoot) {
  const double P = stepped_column_critical_load(kEI1, kL1, kEI2, kL2);
  const double k1 = std::sqrt(P / kEI1), k2 = std::sqrt(P / kEI2);
  // The published form k₂ tan(k₁L₁) + k₁ tan(k₂L₂) = 0, relative to its two terms: the root is
  // found to 1e-14 in P, the terms' slope in P is O(1/P) of their size.
  const double a = k2 * std::tan(k1 * kL1), b = k1 * std::tan(k2 * kL2);
  const double residual = std::abs(a + b) / (std::abs(a) + std::abs(b));
  // And the root bracketed to 1e-8 relative: the equation changes sign across P(1 ∓ 1e-8).
  const auto g = [&](double p) { return stepped_column_function(p, kEI1, kL1, kEI2, kL2); };
  std::printf("[ measured ] stepped root %.10e N, equation residual %.2e\n", P, residual);
  EXPECT_LT(residual, 1e-8);
  EXPECT_GT(g(P * (1 - 1e-8)), 0);
  EXPECT_LT(g(P * (1 + 1e-8)), 0);
  // Rayleigh: between the uniform struts of the weaker and the stiffer section.
  EXPECT_GT(P, euler_uniform_load(kEI2, kL1 + kL2));
  EXPECT_LT(P, euler_uniform_load(kEI1, kL1 + kL2));
}

TEST(EulerBuckling, StepLimitsAreTheUniformStrut) {
  // L₂ → 0: the first section alone; the load moves by O(L₂/L₁), so L₂ = 1e-10 L₁ is within
  // 1e-9. Equal sections: π²EI/L² to the 1e-14 bisection tolerance (kept at 1e-12).
  const double P0 = euler_uniform_load(kEI1, kL1);
  const double e_short =
      std::abs(stepped_column_critical_load(kEI1, kL1, kEI2, 1e-10 * kL1) / P0 - 1);
  const double P1 = euler_uniform_load(kEI2, kL1 + kL2);
  const double e_equal = std::abs(stepped_column_critical_load(kEI2, kL1, kEI2, kL2) / P1 - 1);
  EXPECT_EQ(stepped_column_critical_load(kEI1, kL1, kEI2, 0), P0);
  std::printf("[ measured ] L2->0: %.2e, EI1 = EI2: %.2e\n", e_short, e_equal);
  EXPECT_LT(e_short, 1e-9);
  EXPECT_LT(e_equal, 1e-12);
}

TEST(EulerBuckling, RigidArmAndCantileverLimits) {
  // EI₁ → ∞: a rigid arm L₁ on a flexible rod L₂, tan(k₂L₂) = −k₂L₁ (the equation with
  // k₁ → 0), solved here by bisection in k₂ on (π/2, π)/L₂. EI₁ = 1e12 EI₂ leaves terms
  // O(k₁L₁)² ~ 1e-12.
  const double L1 = 0.3, L2 = 0.5, EI2 = 1.0e4;
  const double k2 = bisect([&](double k) { return std::sin(k * L2) + k * L1 * std::cos(k * L2); },
                           0.5 * kPi / L2 + 1e-12, kPi / L2 - 1e-12);
  const double P_rigid = k2 * k2 * EI2;
  const double e_rigid =
      std::abs(stepped_column_critical_load(1e12 * EI2, L1, EI2, L2) / P_rigid - 1);
  // A rigid arm much longer than the rod turns by O(L₂/L₁) only: the rod is held at zero slope
  // at the step and free to sway there, a cantilever's condition, π²EI/(2L₂)². The load moves by
  // O(L₂/L₁) = 1e-6 (EI₁ = 1e20 EI₂ keeps the arm itself rigid).
  const double P_cant = kPi * kPi * EI2 / (4 * L2 * L2);
  const double e_cant =
      std::abs(stepped_column_critical_load(1e20 * EI2, 1e6 * L2, EI2, L2) / P_cant - 1);
  std::printf("[ measured ] rigid arm: %.2e, cantilever: %.2e\n", e_rigid, e_cant);
  EXPECT_LT(e_rigid, 1e-9);
  EXPECT_LT(e_cant, 2e-6);
}

TEST(EulerBuckling, EngesserFactorIsItsFormula) {
  const double PE = 1.2e5, kGA = 3.0e7;
  EXPECT_DOUBLE_EQ(engesser_shear_correction(PE, kGA), PE / (1 + PE / kGA));
  EXPECT_DOUBLE_EQ(engesser_shear_correction(PE, std::numeric_limits<double>::infinity()), PE);
  EXPECT_THROW(engesser_shear_correction(PE, 0), InputError);
}

/// A leg of the given segments (axis z), no joints needed for the check.
ElasticLimb leg(const std::string& name, std::initializer_list<ElasticSegment> segments) {
  ElasticLimb l;
  l.name = name;
  l.segments = segments;
  return l;
}

ElasticSegment segment(double z0, double z1, double d, double d_in) {
  const double A = kPi / 4 * (d * d - d_in * d_in), I = tube_I(d, d_in);
  const double kappa =
      cowper_shear_factor(d_in > 0 ? SectionShape::tube : SectionShape::circle, kNu, d_in / d);
  return {Vec3(0, 0, z0), Vec3(0, 0, z1), Mat3::Identity(),
          beam_section_compliance(kE, kG, A, I, I, 2 * I, kappa)};
}

TEST(LegBuckling, UniformLegMarginIsShearCorrectedEulerOverCompression) {
  const ElasticLimb l = leg("rod", {segment(0, 0.8, 0.025, 0)});
  const double PE = euler_uniform_load(kE * circle_I(0.025), 0.8);
  const double kGA = 1 / l.segments[0].compliance[1];
  const LegBuckling b = leg_buckling(l, -2000);
  // Same formulas, the same operations: to a few ulps.
  EXPECT_NEAR(b.euler_load, PE, 1e-12 * PE);
  EXPECT_NEAR(b.critical_load, PE / (1 + PE / kGA), 1e-12 * PE);
  EXPECT_NEAR(b.margin, b.critical_load / 2000, 1e-12 * b.margin);
  EXPECT_FALSE(b.in_tension);
  const LegBuckling t = leg_buckling(l, 500);
  EXPECT_TRUE(t.in_tension);
  EXPECT_TRUE(std::isinf(t.margin));
}

TEST(LegBuckling, StewartLegIsTheSteppedRootAndBadLegsAreRefusedByName) {
  const ElasticLimb l =
      leg("leg1", {segment(0, kL1, 0.050, 0.040), segment(kL1, kL1 + kL2, 0.025, 0)});
  const LegBuckling b = leg_buckling(l, -184.2972, false);
  EXPECT_DOUBLE_EQ(b.euler_load, stepped_column_critical_load(kEI1, kL1, kEI2, kL2));
  const LegBuckling bs = leg_buckling(l, -184.2972);
  std::printf("[ measured ] Stewart leg: P_E %.1f N, with shear %.1f N, margin at 184.3 N %.1f\n",
              b.euler_load, bs.critical_load, bs.margin);
  EXPECT_LT(bs.critical_load, b.euler_load);
  try {
    leg_buckling(leg("bare", {}), -1);
    FAIL() << "a leg without segments was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'bare'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace stiffx::analytic
