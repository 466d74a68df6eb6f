#include "analytic/components.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/errors.hpp"

namespace stiffx::analytic {
namespace {

// Every expected value below is worked by hand from the formula in the comment; tolerances are
// round-off (1e-12 relative) since the functions are closed forms.
constexpr double kRel = 1e-12;

TEST(Components, AxialStiffnessEqualsEAOverL) {
  // 2.06e11 · 7.06e-4 / 0.9 = 1.616044444…e8 N/m (Zhang 2018 leg at home).
  EXPECT_NEAR(axial_stiffness(2.06e11, 7.06e-4, 0.9), 1.4543600e8 / 0.9, 1.6e8 * kRel);
}

TEST(Components, RodsInSeriesAddCompliances) {
  // 1/k = 0.4/(2e11·1e-3) + 0.6/(1e11·2e-3) = 2e-9 + 3e-9 = 5e-9 → k = 2e8.
  const std::vector<RodSegment> s = {{2e11, 1e-3, 1e-8, 0.4}, {1e11, 2e-3, 1e-8, 0.6}};
  EXPECT_NEAR(axial_stiffness_in_series(s), 2e8, 2e8 * kRel);
}

TEST(Components, UniformCantileverIsThreeEIOverLCubed) {
  // 3 · 2.06e11 · 3.97e-8 / 0.9³ = 24534.6 / 0.729 = 33655.144… N/m.
  EXPECT_NEAR(cantilever_tip_stiffness(2.06e11, 3.97e-8, 0.9), 24534.6 / 0.729, 3.4e4 * kRel);
}

TEST(Components, SteppedCantileverWithEqualSegmentsIsUniform) {
  const double E = 2.11e11, I = 1.256e-7;
  const std::vector<RodSegment> s = {{E, 1e-3, I, 0.7}, {E, 1e-3, I, 0.96}};
  EXPECT_NEAR(stepped_cantilever_tip_stiffness(s), cantilever_tip_stiffness(E, I, 1.66),
              2e4 * kRel);
}

TEST(Components, SteppedCantileverMatchesUnitLoadHandComputation) {
  // Tip segment L1 = 1, I1 = 1; root segment L2 = 1, I2 = 2; E = 3:
  // δ/P = (1³ − 0)/(3·3·1) + (2³ − 1³)/(3·3·2) = 1/9 + 7/18 = 1/2 → k = 2.
  const std::vector<RodSegment> s = {{3, 1, 1, 1}, {3, 1, 2, 1}};
  EXPECT_NEAR(stepped_cantilever_tip_stiffness(s), 2.0, 2.0 * kRel);
}

TEST(Components, Song2020Eq13IsSteppedCantileverPistonAtLoadedEnd) {
  const double E = 2.11e11, r2 = 1.66, r12 = 0.7, I12 = 1.0e-7, I22 = 1.6e-7;
  const std::vector<RodSegment> s = {{E, 1, I12, r12}, {E, 1, I22, r2 - r12}};
  EXPECT_NEAR(song2020_kc1(E, r2, r12, I12, I22), stepped_cantilever_tip_stiffness(s), 1e5 * kRel);
  // And by hand: 3E / [0.343/1e-7 + 0.96·(2.7556 + 0.49 + 1.162)/1.6e-7].
  const double hand = 3 * E / (0.343 / 1e-7 + 0.96 * (2.7556 + 0.49 + 1.162) / 1.6e-7);
  EXPECT_NEAR(song2020_kc1(E, r2, r12, I12, I22), hand, hand * kRel);
}

TEST(Components, Song2020Eq16IsSteppedCantileverCylinderAtLoadedEnd) {
  const double E = 2.11e11, r2 = 1.66, r12 = 0.7, I12 = 1.0e-7, I22 = 1.6e-7;
  const std::vector<RodSegment> s = {{E, 1, I22, r2 - r12}, {E, 1, I12, r12}};
  EXPECT_NEAR(song2020_kc2(E, r2, r12, I12, I22), stepped_cantilever_tip_stiffness(s), 1e5 * kRel);
  // Equal sections: both reduce to 3EI/r2³.
  EXPECT_NEAR(song2020_kc2(E, r2, r12, I12, I12), cantilever_tip_stiffness(E, I12, r2), 1e5 * kRel);
}

TEST(Components, TorsionAndEndMomentStiffness) {
  // G J / L = 7.69e10 · 7.94e-8 / 0.9 = 6105.86 / 0.9; E I / L = 2.06e11 · 3.97e-8 / 0.9.
  EXPECT_NEAR(torsion_stiffness(7.69e10, 7.94e-8, 0.9), 6105.86 / 0.9, 1e4 * kRel);
  EXPECT_NEAR(bending_rotation_stiffness(2.06e11, 3.97e-8, 0.9), 8178.2 / 0.9, 1e4 * kRel);
}

TEST(Components, SpringsInSeriesAndParallel) {
  EXPECT_NEAR(springs_in_series({2.0, 3.0, 6.0}), 1.0, kRel);  // 1/2 + 1/3 + 1/6 = 1
  EXPECT_NEAR(springs_in_parallel({2.0, 3.0, 6.0}), 11.0, 11 * kRel);
}

TEST(Components, NonPositiveInputsAreRejected) {
  EXPECT_THROW(axial_stiffness(2e11, 0.0, 1.0), InputError);
  EXPECT_THROW(cantilever_tip_stiffness(2e11, 1e-8, -1.0), InputError);
  EXPECT_THROW(springs_in_series({}), InputError);
  EXPECT_THROW(springs_in_series({1.0, 0.0}), InputError);
  EXPECT_THROW(song2020_kc1(2e11, 0.5, 0.7, 1e-7, 1e-7), InputError);
}

}  // namespace
}  // namespace stiffx::analytic
