// Roller guideway (Gu 2020 Appendix B): the Hertz/Palmgren contact formulas A3–A5 evaluated on
// Table A2 against the paper's printed stiffness values, and Palmgren's constant against its
// classical line-contact law.
#include "analytic/guideway.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/errors.hpp"

using namespace stiffx;
using namespace stiffx::analytic;

namespace {
double rel_dev(double a, double ref) {
  return std::abs(a - ref) / std::abs(ref);
}
}  // namespace

TEST(Guideway, PalmgrenConstantIsLineContactLawRewrittenForMicrometres) {
  // δ[mm] = 7.68e-5 Q^0.9 / l^0.8 ⇒ Q = (δ[µm]·1e-3/7.68e-5)^{10/9} l^{8/9}. The paper's 17.3 is
  // printed to 3 digits: 0.3% covers its rounding.
  EXPECT_LT(rel_dev(std::pow(1e-3 / 7.68e-5, 10.0 / 9.0), 17.3), 3e-3);
}

TEST(Guideway, EqA3ReproducesPrintedLateralStiffnessReadAsNewtonPerMicrometre) {
  // A3 on Table A2 gives 2.032e3 N/µm against the printed 2.02e3: 0.6%. 1% bounds the printed
  // 3-digit value together with the paper's evaluation of the fractional powers; the deviation
  // itself is reported.
  const GuidewayStiffness g = guideway_stiffness_from_contact(GuidewayParams{});
  const GuidewayStiffness printed = guideway_stiffness_printed();
  RecordProperty("k_tx_from_A3_N_per_m", std::to_string(g.k_tx));
  EXPECT_LT(rel_dev(g.k_tx, printed.k_tx), 0.01) << "k_tx = " << g.k_tx;
  EXPECT_DOUBLE_EQ(g.k_tz, g.k_tx);
}

TEST(Guideway, EqA5ReproducesPrintedMomentStiffnessAboutX) {
  // A5 gives 8.546e5 N·m/rad against the printed 8.5e5 (2 digits, ±0.6% rounding): 1%.
  const GuidewayStiffness g = guideway_stiffness_from_contact(GuidewayParams{});
  EXPECT_LT(rel_dev(g.k_tax, guideway_stiffness_printed().k_tax), 0.01) << g.k_tax;
}

TEST(Guideway, EqA4OverestimatesPrintedMomentStiffnessAboutRailBySixPercent) {
  // Recorded disagreement: A4 with (P_z + P_x) = 22.82 mm gives 3.474e5 N·m/rad while the paper
  // prints k_tay = 3.26e5 (−6.2% from A4). No reading of Table A2 (P_x or P_z alone, sum of
  // squares: 1.9e5, 1.8e4, 2.1e5) gives 3.26e5 — it needs a lever of 22.14 mm instead of 22.82 —
  // so the printed value is kept as the default and the gap reported.
  const GuidewayStiffness g = guideway_stiffness_from_contact(GuidewayParams{});
  const double dev = (g.k_tay - guideway_stiffness_printed().k_tay) / g.k_tay;
  RecordProperty("k_tay_from_A4_N_m_per_rad", std::to_string(g.k_tay));
  EXPECT_GT(dev, 0.05) << "A4 now matches the printed k_tay: update the report";
  EXPECT_LT(dev, 0.08) << "A4 k_tay = " << g.k_tay;
}

TEST(Guideway, SecantCoefficientOfTenNinthsLawDoublesAtFiveHundredTwelveMicrometres) {
  // c δ^{1/9}: δ = 2⁹ µm doubles the secant; δ = 1 µm is the paper's linearisation.
  EXPECT_DOUBLE_EQ(guideway_secant_coefficient(2.0e3, 1.0), 2.0e3);
  EXPECT_NEAR(guideway_secant_coefficient(2.0e3, 512.0), 4.0e3, 1e-9);
  EXPECT_THROW(guideway_secant_coefficient(2.0e3, 0.0), InputError);
}

TEST(Guideway, StiffnessMatrixIsFreeAlongTheRailOnly) {
  const Mat6 K = guideway_stiffness_matrix(guideway_stiffness_printed());
  EXPECT_EQ(K(1, 1), 0.0);
  EXPECT_EQ(K(0, 0), 2.02e9);
  EXPECT_EQ(K(4, 4), 3.26e5);
  EXPECT_EQ((K - Mat6(K.diagonal().asDiagonal())).norm(), 0.0);
}

TEST(Guideway, DegenerateGeometryIsAnInputError) {
  GuidewayParams p;
  p.l_t = p.D_W;
  EXPECT_THROW(guideway_stiffness_from_contact(p), InputError);
  p = GuidewayParams{};
  p.alpha_deg = 90;
  EXPECT_THROW(guideway_stiffness_from_contact(p), InputError);
}
