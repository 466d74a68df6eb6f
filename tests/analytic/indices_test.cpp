// Stiffness indices against hand computations on small matrices whose inverse, eigenvalues and
// determinants are known in closed form.
#include "analytic/indices.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/errors.hpp"

using namespace stiffx;
using namespace stiffx::analytic;

namespace {

// All quantities below are a few floating-point operations on O(1)…O(1e6) numbers; 1e-12
// relative covers the round-off of a 6×6 eigen-decomposition (≈ 6·ε·cond, cond ≤ 1e3 here).
constexpr double kRel = 1e-12;

Mat6 diag6(double a, double b, double c, double d, double e, double f) {
  Vec6 v;
  v << a, b, c, d, e, f;
  return v.asDiagonal();
}

}  // namespace

TEST(Indices, SingleLoadStiffnessIsSchurComplementWhenXCouplesToThetaY) {
  // K couples x and θy: K_xx = a, K_xθy = c, K_θyθy = b. Applying only F_x: the platform also
  // rotates, so 1/C_xx = a − c²/b (Schur complement), while K_xx = a.
  const double a = 3.0e7, b = 2.0e4, c = 7.0e5;
  Mat6 K = diag6(a, 1e7, 1e7, 1e4, b, 1e4);
  K(0, 4) = K(4, 0) = c;
  const Vec6 kd = diagonal_stiffness(K);
  const Vec6 ks = single_load_stiffness(K);
  EXPECT_DOUBLE_EQ(kd(0), a);
  EXPECT_NEAR(ks(0), a - c * c / b, kRel * a);
  EXPECT_NEAR(ks(4), b - c * c / a, kRel * b);
  EXPECT_NEAR(ks(1), 1e7, kRel * 1e7);  // uncoupled direction: both conventions agree
}

TEST(Indices, KsiOfDiagonalStiffnessIsSqrtOfExtremeRatio) {
  EXPECT_NEAR(ksi(diag6(4, 2, 3, 16, 5, 64)), std::sqrt(2.0 / 64.0), kRel);
}

TEST(Indices, BlockEigenvaluesOfTwoByTwoCouplingAreSumAndDifference) {
  // Translational block [[2,1,0],[1,2,0],[0,0,5]] → eigenvalues 1, 3, 5; rotational diag(7,8,9).
  Mat6 K = diag6(2, 2, 5, 7, 8, 9);
  K(0, 1) = K(1, 0) = 1;
  const Vec3 lt = translational_block_eigenvalues(K);
  const Vec3 lr = rotational_block_eigenvalues(K);
  EXPECT_NEAR(lt(0), 1, kRel);
  EXPECT_NEAR(lt(1), 3, kRel);
  EXPECT_NEAR(lt(2), 5, kRel);
  EXPECT_NEAR(lr(0), 7, kRel);
  EXPECT_NEAR(lr(2), 9, kRel);
  const Vec6 l = stiffness_eigenvalues(K);
  EXPECT_NEAR(l(0), 1, kRel);
  EXPECT_NEAR(l(5), 9, kRel);
}

TEST(Indices, TlsiAndTasiOfBlockDiagonalAreGeometricMeansOfBlockStiffness) {
  // Block-diagonal K: c_tt = diag(1/k), so 1/∛det(c_tt) = ∛(k1 k2 k3).
  const Mat6 K = diag6(1e6, 8e6, 2.7e7, 1e3, 1e3, 8e3);
  EXPECT_NEAR(tlsi(K), std::cbrt(1e6 * 8e6 * 2.7e7), kRel * 6e6);
  EXPECT_NEAR(tasi(K), std::cbrt(1e3 * 1e3 * 8e3), kRel * 2e3);
}

TEST(Indices, TlsiUsesCompliancePlanarCouplingNotStiffnessDiagonal) {
  // With x–θz coupling the compliance block differs from the inverse of the stiffness block:
  // c_tt(0,0) = 1/(a − c²/b). Hand: det(c_tt) = 1/((a − c²/b) k2 k3).
  const double a = 4e6, b = 1e3, c = 5e4, k2 = 2e6, k3 = 3e6;
  Mat6 K = diag6(a, k2, k3, 1e3, 1e3, b);
  K(0, 5) = K(5, 0) = c;
  EXPECT_NEAR(tlsi(K), std::cbrt((a - c * c / b) * k2 * k3), 1e-10 * 3e6);
}

TEST(Indices, PlanarComplianceScalesThetaZColumnAndZColumnByCharacteristicLength) {
  const double dc = 0.4;
  const Mat6 K = diag6(2e6, 5e6, 4e6, 3e4, 6e4, 1e4);
  const PlanarCompliance pc = planar_compliance(K, dc);
  EXPECT_NEAR(pc.C_act(0, 0), 1 / 2e6, kRel / 2e6);
  EXPECT_NEAR(pc.C_act(2, 2), dc / 1e4, kRel * dc / 1e4);
  EXPECT_NEAR(pc.C_con(0, 0), 1 / (4e6 * dc), kRel / 4e6);
  EXPECT_NEAR(pc.C_con(2, 2), 1 / 6e4, kRel / 6e4);
  EXPECT_NEAR(active_compliance_measure(K, dc), std::cbrt(dc / (2e6 * 5e6 * 1e4)), kRel * 1e-5);
  EXPECT_NEAR(constraint_compliance_measure(K, dc), std::cbrt(1 / (4e6 * dc * 3e4 * 6e4)),
              kRel * 1e-5);
}

TEST(Indices, PlanarComplianceKeepsOffDiagonalActiveEntries) {
  // x–y coupling only: C_act(0,1) = −k12/(k11 k22 − k12²).
  Mat6 K = diag6(3, 2, 1, 1, 1, 1);
  K(0, 1) = K(1, 0) = 1;
  const PlanarCompliance pc = planar_compliance(K, 1.0);
  EXPECT_NEAR(pc.C_act(0, 1), -1.0 / 5.0, kRel);
  EXPECT_NEAR(pc.C_act(1, 1), 3.0 / 5.0, kRel);
}

TEST(Indices, PathAverageWeightsByArcLength) {
  // Values 0, 0, 3 at s = 0, 3, 4 (segments of length 3 and 1): ∫v ds = 0 + 1.5, ∫ds = 4.
  const std::vector<Vec3> pts = {Vec3(0, 0, 0), Vec3(3, 0, 0), Vec3(3, 1, 0)};
  EXPECT_NEAR(path_average({0, 0, 3}, pts), 1.5 / 4.0, kRel);
}

TEST(Indices, AsiOfConstantStiffnessAlongPathIsThePointValue) {
  const Mat6 K = diag6(2e6, 5e6, 4e6, 3e4, 6e4, 1e4);
  const std::vector<Mat6> Ks(3, K);
  const std::vector<Vec3> pts = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 2, 0)};
  EXPECT_NEAR(asi(Ks, pts, 1.0), std::cbrt(1.0 / (2e6 * 5e6 * 1e4)), kRel * 1e-5);
  EXPECT_NEAR(csi(Ks, pts, 1.0), std::cbrt(1.0 / (4e6 * 3e4 * 6e4)), kRel * 1e-5);
}

TEST(Indices, RvrIsRangeOverMinimumInPercent) {
  EXPECT_NEAR(rvr_percent({2.5, 2.0, 3.0}), 50.0, kRel * 50);
  EXPECT_THROW(rvr_percent({}), InputError);
  EXPECT_THROW(rvr_percent({0.0, 1.0}), InputError);
}

TEST(Indices, DeflectionUnderWrenchIsReproducedByStiffness) {
  Mat6 K = diag6(3e7, 2e7, 1e7, 4e4, 5e4, 6e4);
  K(0, 4) = K(4, 0) = 2e5;
  K(1, 3) = K(3, 1) = -3e5;
  const Wrench w = Wrench::Ones();
  const Twist d = deflection_under(K, w);
  EXPECT_LT((K * d - w).norm(), 1e-9);
}

TEST(Indices, SingularStiffnessIsReportedWithTheFreeDirection) {
  const Mat6 K = diag6(1e6, 1e6, 1e6, 1e3, 1e3, 0);
  try {
    compliance_of(K);
    FAIL() << "expected SingularStiffness";
  } catch (const SingularStiffness& e) {
    EXPECT_NE(std::string(e.what()).find("θz"), std::string::npos) << e.what();
  }
  EXPECT_THROW(planar_compliance(diag6(1, 1, 1, 1, 1, 1), 0.0), InputError);
}

TEST(Indices, AllInOneIndicesEqualTheSingleIndexFunctions) {
  // Second route to every field: the single-index functions (each with its own decomposition).
  Mat6 K = diag6(3e7, 2e7, 1e7, 4e4, 5e4, 6e4);
  K(0, 4) = K(4, 0) = 2e5;
  K(1, 5) = K(5, 1) = -3e5;
  const StiffnessIndices r = compute_indices(K, 0.7);
  EXPECT_NEAR(r.ksi, ksi(K), kRel);
  EXPECT_NEAR(r.tlsi, tlsi(K), kRel * tlsi(K));
  EXPECT_NEAR(r.tasi, tasi(K), kRel * tasi(K));
  EXPECT_NEAR(r.active_measure, active_compliance_measure(K, 0.7),
              kRel * active_compliance_measure(K, 0.7));
  EXPECT_NEAR(r.constraint_measure, constraint_compliance_measure(K, 0.7),
              kRel * constraint_compliance_measure(K, 0.7));
  EXPECT_LT((r.single_load - single_load_stiffness(K)).cwiseAbs().maxCoeff(), kRel * 3e7);
  EXPECT_LT((r.eigenvalues - stiffness_eigenvalues(K)).cwiseAbs().maxCoeff(), kRel * 3e7);
  EXPECT_LT((K * r.C - Mat6::Identity()).cwiseAbs().maxCoeff(), 1e-10);
}
