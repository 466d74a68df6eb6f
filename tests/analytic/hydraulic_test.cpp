// Hydraulic cylinder (Gu 2020 Appendix A): the linear oil-column springs against the secant of
// the exact compressibility law, hand arithmetic from Table A1, and the readings of the garbled
// units.
#include "analytic/hydraulic.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/errors.hpp"

using namespace stiffx;
using namespace stiffx::analytic;

TEST(Hydraulic, OilColumnStiffnessEqualsSecantOfExactCompressibilityLaw) {
  // Independent route: the bulk-modulus law dp = −β dV/V integrated exactly, p = β ln(V0/V).
  // Pushing the piston by δ towards the cap compresses chamber 1 by A1 δ and expands chamber 2 by
  // A2 δ; the restoring force is A1 p1 + A2 |p2|. Its secant F/δ tends to K1 + K2 with a relative
  // error of order A δ / V ≈ 1e-6 for δ = 1e-7 m, so 1e-5 relative is a safe bound.
  const HydraulicCylinderParams p;
  const double delta = 1e-7;
  for (double x : {0.0, 0.1, 0.2, p.L - p.L1}) {
    const double V1 = p.A1 * (p.L1 + x) + p.V1L;
    const double V2 = p.A2 * (p.L - p.L1 - x) + p.V2L;
    const double F = p.A1 * p.beta_e * std::log(V1 / (V1 - p.A1 * delta)) +
                     p.A2 * p.beta_e * std::log((V2 + p.A2 * delta) / V2);
    const double K = hydraulic_oil_stiffness(p, x).K_oil;
    EXPECT_NEAR(F / delta, K, 1e-5 * K) << "x = " << x;
  }
}

TEST(Hydraulic, OilStiffnessAtCapEndMatchesHandArithmeticFromTableA1) {
  // Hand, from Table A1 as printed: V1 = 1.96e-3·0.026 + 1.9e-4 = 2.4096e-4 m³,
  // K1 = 1.8e9·(1.96e-3)²/V1 = 6914.88/2.4096e-4 = 2.86973e7 N/m;
  // V2 = 2.8e-4·(0.38 − 0.026) + 1e-4 = 1.9912e-4 m³, K2 = 1.8e9·(2.8e-4)²/V2 = 141.12/1.9912e-4
  // = 7.08718e5 N/m. Six significant digits → 1e-5 relative.
  const OilColumnStiffness o = hydraulic_oil_stiffness(HydraulicCylinderParams{}, 0.0);
  EXPECT_NEAR(o.K1, 2.86973e7, 1e-5 * 2.86973e7);
  EXPECT_NEAR(o.K2, 7.08718e5, 1e-5 * 7.08718e5);
  EXPECT_DOUBLE_EQ(o.K_oil, o.K1 + o.K2);
}

TEST(Hydraulic, RodSegmentsInSeriesAreSofterThanEitherAndPrintedSumIsStiffer) {
  // Hand: E A_AB/l_AB = 2.1e11·6.154e-4/0.45 = 2.87187e8 N/m; E A_BC/l_BC = 2.1e11·1.9625e-3/0.05
  // = 8.2425e9 N/m. Series 1/(1/2.87187e8 + 1/8.2425e9) = 2.77517e8; printed sum 8.52969e9.
  HydraulicCylinderParams p;
  EXPECT_NEAR(hydraulic_rod_stiffness(p), 2.77517e8, 1e-5 * 2.8e8);
  p.rod_segments_in_series = false;
  EXPECT_NEAR(hydraulic_rod_stiffness(p), 8.52969e9, 1e-5 * 8.5e9);
}

TEST(Hydraulic, AxialStiffnessIsOilDominatedSeriesOfRodBarrelAndOil) {
  // The reading E = 2.1e11 Pa makes the steel parts 10–50× stiffer than the oil, so k_a lies
  // just below K_oil; the series sum must be below its softest member and within 15% of it.
  const HydraulicCylinderParams p;
  for (double x : {0.0, 0.177, 0.354}) {
    const double k = hydraulic_axial_stiffness(p, x);
    const double ko = hydraulic_oil_stiffness(p, x).K_oil;
    const double expected =
        1.0 / (1.0 / hydraulic_rod_stiffness(p) + 1.0 / hydraulic_barrel_stiffness(p) + 1.0 / ko);
    EXPECT_NEAR(k, expected, 1e-12 * expected);
    EXPECT_LT(k, ko);
    EXPECT_GT(k, 0.85 * ko);
  }
}

TEST(Hydraulic, OilStiffnessFallsMonotonicallyOverTheStrokeWithTableA1Volumes) {
  // dK_oil/dx = β(−A1³/V1² + A2³/V2²) vanishes only where V2/V1 = (A2/A1)^{3/2} ≈ 0.054; with the
  // pipe volume V2L = 1e-4 m³ ≥ 0.054·V1 everywhere, Table A1 gives no interior minimum.
  const HydraulicCylinderParams p;
  double prev = hydraulic_oil_stiffness(p, 0.0).K_oil;
  for (int i = 1; i <= 50; ++i) {
    const double x = (p.L - p.L1) * i / 50.0;
    const double k = hydraulic_oil_stiffness(p, x).K_oil;
    EXPECT_LT(k, prev) << "x = " << x;
    prev = k;
  }
}

TEST(Hydraulic, LongerStrokeKeepsRodOverhangAndSoftensTheCylinderAtMidStroke) {
  const HydraulicCylinderParams p;
  const HydraulicCylinderParams q = hydraulic_with_stroke(p, 0.6);
  EXPECT_DOUBLE_EQ(q.L, 0.6);
  EXPECT_NEAR(q.l_AB - q.L, p.l_AB - p.L, 1e-15);
  EXPECT_LT(hydraulic_axial_stiffness(q, 0.5 * (q.L - q.L1)),
            hydraulic_axial_stiffness(p, 0.5 * (p.L - p.L1)));
}

TEST(Hydraulic, SectionPropertiesOfRodAndBarrelMatchCircleFormulas) {
  // Rod: π·0.014⁴/4 = 3.01719e-8 m⁴. Bore radius √(1.9625e-3/π) = 0.0249936 m (3.14 vs π in
  // the printed area); barrel π(0.032⁴ − 0.0249936⁴)/4 = 5.1706e-7 m⁴.
  const HydraulicCylinderParams p;
  EXPECT_NEAR(hydraulic_rod_second_moment(p), 3.01719e-8, 1e-5 * 3.0e-8);
  EXPECT_NEAR(hydraulic_bore_radius(p), 0.0249936, 1e-6);
  EXPECT_NEAR(hydraulic_barrel_second_moment(p), 5.1706e-7, 1e-4 * 5.17e-7);
}

TEST(Hydraulic, PistonTravelOutsideStrokeIsAnInputError) {
  const HydraulicCylinderParams p;
  EXPECT_THROW(hydraulic_oil_stiffness(p, -0.01), InputError);
  EXPECT_THROW(hydraulic_oil_stiffness(p, p.L - p.L1 + 0.01), InputError);
  EXPECT_THROW(hydraulic_with_stroke(p, 0.01), InputError);
}
