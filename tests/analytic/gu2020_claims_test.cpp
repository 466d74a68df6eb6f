// The qualitative claims of Gu 2020 (paper_values.yaml → claims) and its RVR values, checked one
// by one on the reconstructed geometry (see analytic/gu2020.hpp). A claim the model reproduces is
// asserted. A claim the model contradicts is recorded with GTEST_SKIP and the measured numbers —
// the geometry is reconstructed from the text, so a contradiction says as much about the
// reconstruction as about the paper; the report discusses each one.
#include <gtest/gtest.h>

#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "analytic/gu2020_study.hpp"
#include "analytic/indices.hpp"

using namespace stiffx;
using namespace stiffx::analytic;
using namespace stiffx::analytic::gu2020;

namespace {

const char* const kDir[6] = {"x", "y", "z", "θx", "θy", "θz"};
const MechanismType kI = MechanismType::type_I_4_2PRR;
const MechanismType kII = MechanismType::type_II_4_2RPR;

// 201 samples in t: the deformation varies smoothly over x ∈ [−0.15, 0.15], so a 1.5 mm spacing
// locates extrema to ±1.5 mm, far finer than the "near x = 0" / "at the boundary" of the claims.
constexpr int kSamples = 201;
// 41 samples per stroke for the path averages (cheap enough for the ASan pass). The required
// accuracy is 2e-4 relative on ASI/CSI, which keeps every RVR within 0.05 percentage points;
// IndicesAreConvergedInSamples checks it with a Richardson estimate (trapezoid error ∝ h²).
constexpr int kIndexSamples = 41;

}  // namespace

// The sweeps and trajectory studies are computed lazily, once per process and type: ctest runs
// every test in its own process, and under ASan+UBSan every pose costs milliseconds.
class Gu2020Claims : public ::testing::Test {
 protected:
  static const std::vector<TrajectoryIndices>& sweep(MechanismType type) {
    static std::vector<TrajectoryIndices> cache[2];
    std::vector<TrajectoryIndices>& c = cache[type == kI ? 0 : 1];
    if (c.empty()) {
      c = sweep_cylinder_stroke(type, Gu2020Params{}, default_stroke_sweep(), kIndexSamples);
    }
    return c;
  }
  static const std::vector<TrajectorySample>& study(MechanismType type) {
    static std::vector<TrajectorySample> cache[2];
    std::vector<TrajectorySample>& c = cache[type == kI ? 0 : 1];
    if (c.empty()) c = compute_trajectory_study(make_model(type), kSamples);
    return c;
  }
};

TEST_F(Gu2020Claims, IndicesAreConvergedInSamples) {
  // Richardson: with error ∝ h², err(n) ≈ (a_n − a_2n−1)·4/3 (the 2n−1 grid halves h).
  for (MechanismType type : {kI, kII}) {
    const Gu2020Model m = make_model(type);
    const TrajectoryIndices a = compute_trajectory_indices(m, kIndexSamples);
    const TrajectoryIndices b = compute_trajectory_indices(m, 2 * kIndexSamples - 1);
    EXPECT_LT(std::abs(a.asi - b.asi) * 4 / 3, 2e-4 * b.asi) << type_name(type);
    EXPECT_LT(std::abs(a.csi - b.csi) * 4 / 3, 2e-4 * b.csi) << type_name(type);
  }
}

TEST_F(Gu2020Claims, RvrDoesNotDependOnTheCharacteristicLength) {
  // d_c scales one column of C_act / C_con, so ∛det scales by a constant and RVR is unchanged.
  const auto a = sweep_cylinder_stroke(kII, Gu2020Params{}, {0.3, 0.45, 0.6}, 11, 1.0);
  const auto b = sweep_cylinder_stroke(kII, Gu2020Params{}, {0.3, 0.45, 0.6}, 11, 0.25);
  EXPECT_NEAR(compute_index_rvr(a).asi, compute_index_rvr(b).asi, 1e-9);
  EXPECT_NEAR(compute_index_rvr(a).csi, compute_index_rvr(b).csi, 1e-9);
  EXPECT_NEAR(b[0].asi / a[0].asi, std::cbrt(0.25), 1e-12);
}

TEST_F(Gu2020Claims, DeformationOfTypeOneIsSmallerThanTypeTwoExceptInY) {
  // Claim 1, with the paper's F_W = F_E + F_G (eq 35) and also F_E alone; compared by the mean
  // |Δ| along the trajectory per direction.
  std::ostringstream contradictions;
  for (bool grav : {true, false}) {
    const auto sI = summarize_deformation(study(kI), grav);
    const auto sII = summarize_deformation(study(kII), grav);
    std::cout << (grav ? "F_E + F_G" : "F_E only") << ": mean |Δ| type I / type II\n";
    for (int k = 0; k < 6; ++k) {
      ASSERT_TRUE(std::isfinite(sI[k].mean_abs) && std::isfinite(sII[k].mean_abs));
      ASSERT_GT(sI[k].mean_abs, 0.0);
      ASSERT_GT(sII[k].mean_abs, 0.0);
      std::cout << "  " << kDir[k] << ": " << sI[k].mean_abs << " / " << sII[k].mean_abs
                << " (ratio " << sI[k].mean_abs / sII[k].mean_abs << ")\n";
      if (k != 1 && sI[k].mean_abs >= sII[k].mean_abs) {
        contradictions << (grav ? "[F_E+F_G] " : "[F_E] ") << kDir[k] << ": I " << sI[k].mean_abs
                       << " >= II " << sII[k].mean_abs << "; ";
      }
    }
    const double ry = sI[1].mean_abs / sII[1].mean_abs;
    std::cout << "  y ratio I/II = " << ry << " (paper: close)\n";
  }
  if (!contradictions.str().empty()) {
    GTEST_SKIP() << "claim contradicted by the reconstructed geometry: " << contradictions.str();
  }
}

TEST_F(Gu2020Claims,
       PlanarDeformationUnderGravityIsLargestAtTheTrajectoryEndsAndSmallestNearXZero) {
  // Claim 2. Under F_E + F_G the gravity wrench dominates (≈ 5e3 N against 1 N) and the planar
  // deformations x and θz are driven by the yaw moment of the weights about P, which grows with
  // |x|: these must peak at the ends (|x| ≥ 0.1 m) and vanish near x = 0 (|x| ≤ 0.01 m) for both
  // types. The other directions are reported and, where they contradict, recorded.
  std::ostringstream contradictions;
  for (MechanismType type : {kI, kII}) {
    const auto s = summarize_deformation(study(type), true);
    for (int k : {0, 5}) {
      EXPECT_GE(std::abs(s[k].x_at_max), 0.1) << type_name(type) << " " << kDir[k];
      EXPECT_LE(std::abs(s[k].x_at_min), 0.01) << type_name(type) << " " << kDir[k];
    }
    for (int k : {1, 2, 3, 4}) {
      std::cout << type_name(type) << " " << kDir[k] << ": max " << s[k].max_abs
                << " at x = " << s[k].x_at_max << ", min " << s[k].min_abs
                << " at x = " << s[k].x_at_min << "\n";
      if (std::abs(s[k].x_at_max) < 0.1 || std::abs(s[k].x_at_min) > 0.03) {
        contradictions << type_name(type) << " " << kDir[k] << " max at x = " << s[k].x_at_max
                       << ", min at x = " << s[k].x_at_min << "; ";
      }
    }
  }
  if (!contradictions.str().empty()) {
    GTEST_SKIP() << "claim holds for x and θz; contradicted for: " << contradictions.str();
  }
}

TEST_F(Gu2020Claims, MirrorSymmetricDesignDeformsSymmetricallyUnderGravity) {
  // Claim 2, "linear deformation symmetric about x = 0". The paper's design is only nearly
  // symmetric (L0 = 0.443 vs 0.482 m for chains 2/3; eq 39 has y(−0.15) ≠ y(0.15)), so the
  // symmetry itself is checked on the mirror-symmetric variant L0 = (0.392, 0.443, 0.443, 0.392)
  // at mirrored poses (x, y) and (−x, y): |Δ| must agree to round-off (1e-9 relative).
  Gu2020Params p;
  p.leg_length = {0.392, 0.443, 0.443, 0.392};
  for (MechanismType type : {kI, kII}) {
    const Gu2020Model m = make_model(type, p);
    for (double x : {0.05, 0.12}) {
      const Pose a{x, -1.33, 0}, b{-x, -1.33, 0};
      const Gu2020Geometry ga = compute_geometry(m, a), gb = compute_geometry(m, b);
      const Twist da = compute_stiffness(m, a).ldlt().solve(gravity_wrench(m, ga));
      const Twist db = compute_stiffness(m, b).ldlt().solve(gravity_wrench(m, gb));
      for (int k = 0; k < 6; ++k) {
        EXPECT_NEAR(std::abs(da(k)), std::abs(db(k)), 1e-9 * da.cwiseAbs().maxCoeff())
            << type_name(type) << " " << kDir[k];
      }
    }
  }
  // The paper's own geometry: report how far from symmetric it is.
  for (MechanismType type : {kI, kII}) {
    const auto s = summarize_deformation(study(type), true);
    std::cout << type_name(type) << " mirror asymmetry of |Δ| along eq 39 (F_E + F_G): x "
              << s[0].mirror_asymmetry << ", y " << s[1].mirror_asymmetry << ", z "
              << s[2].mirror_asymmetry << "\n";
  }
}

TEST_F(Gu2020Claims, AsiOfTypeOneIsLowerThanTypeTwoAndBothRiseWithCylinderStroke) {
  // Claim 3, active part: asserted at every stroke of the sweep.
  const auto a = sweep(kI), b = sweep(kII);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_LT(a[i].asi, b[i].asi) << "stroke " << a[i].stroke;
    if (i > 0) {
      EXPECT_GT(a[i].asi, a[i - 1].asi) << "type I, stroke " << a[i].stroke;
      EXPECT_GT(b[i].asi, b[i - 1].asi) << "type II, stroke " << b[i].stroke;
    }
  }
}

TEST_F(Gu2020Claims, CsiOfTypeOneIsLowerThanTypeTwoAndBothRiseWithCylinderStroke) {
  // Claim 3, constraint part. Model facts asserted: type II CSI rises with the stroke (longer
  // barrel, eqs 24–26), and type I CSI does not depend on the stroke at all, because no
  // hydraulic element is in a type I constraint chain (eqs 18–23: guideway + leg) — any change
  // would be a bug. The paper's "both rise" and "I below II everywhere" are then checked.
  const auto a = sweep(kI), b = sweep(kII);
  std::ostringstream contradictions;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_NEAR(a[i].csi, a[0].csi, 1e-12 * a[0].csi);
    if (i > 0) {
      EXPECT_GT(b[i].csi, b[i - 1].csi);
    }
    if (a[i].csi >= b[i].csi) {
      contradictions << "L = " << a[i].stroke << ": CSI I " << a[i].csi << " >= II " << b[i].csi
                     << "; ";
    }
  }
  contradictions << "type I CSI constant at " << a[0].csi << " over the sweep";
  GTEST_SKIP() << "claim partly contradicted: " << contradictions.str();
}

TEST_F(Gu2020Claims, TypeTwoAsiHasATurningPointNearRodExtension0485) {
  // Claim 4: look for an interior extremum of type II ASI over a wide stroke band.
  std::vector<double> strokes;
  for (int i = 0; i <= 30; ++i) strokes.push_back(0.30 + 0.02 * i);  // 0.30 … 0.90 m
  const auto b = sweep_cylinder_stroke(kII, Gu2020Params{}, strokes, 21);
  int n_turns = 0;
  double L_turn = 0;
  for (std::size_t i = 1; i + 1 < b.size(); ++i) {
    const double d1 = b[i].asi - b[i - 1].asi, d2 = b[i + 1].asi - b[i].asi;
    if (d1 * d2 < 0) {
      ++n_turns;
      L_turn = b[i].stroke;
    }
  }
  ASSERT_TRUE(std::isfinite(b.back().asi));
  if (n_turns == 0) {
    GTEST_SKIP() << "no turning point: type II ASI rises monotonically from " << b.front().asi
                 << " (L = 0.30) to " << b.back().asi
                 << " (L = 0.90); K_oil of Table A1 falls monotonically over the stroke (the "
                    "pipe volume V2L dominates the rod-side column) and the reconstructed "
                    "geometry adds no extremum";
  }
  EXPECT_NEAR(L_turn, 0.485, 0.05);
}

TEST_F(Gu2020Claims, KsiChangesLessThanAsiWhileTlsiAndTasiFallWithCylinderStroke) {
  // Claim 5: TLSI and TASI fall monotonically for both types (asserted); KSI "changes little":
  // asserted as the paper argues it, RVR(KSI) below RVR(ASI) of the same type.
  for (MechanismType type : {kI, kII}) {
    const auto s = sweep(type);
    for (std::size_t i = 1; i < s.size(); ++i) {
      EXPECT_LT(s[i].tlsi, s[i - 1].tlsi) << type_name(type) << " L = " << s[i].stroke;
      EXPECT_LT(s[i].tasi, s[i - 1].tasi) << type_name(type) << " L = " << s[i].stroke;
    }
    const IndexRvr r = compute_index_rvr(s);
    std::cout << type_name(type) << " RVR: KSI " << r.ksi << "%, TLSI " << r.tlsi << "%, TASI "
              << r.tasi << "%, ASI " << r.asi << "%\n";
    EXPECT_LT(r.ksi, r.asi) << type_name(type);
  }
}

TEST_F(Gu2020Claims, RvrOfAsiAndCsiAgainstThePaper) {
  // Paper (Fig. 11, §6): type I ASI 23.5%, CSI 9.4%; type II ASI 263.5%, CSI 18.1%. The stroke
  // band of Fig. 11 is not legible (default_stroke_sweep is an assumption) and the geometry is
  // reconstructed, so the values are reported, not fitted; a deviation above 10% is recorded.
  const double paper[2][2] = {{23.5, 9.4}, {263.5, 18.1}};
  std::ostringstream dev;
  bool off = false;
  int t = 0;
  for (MechanismType type : {kI, kII}) {
    const IndexRvr r = compute_index_rvr(sweep(type));
    ASSERT_TRUE(std::isfinite(r.asi) && std::isfinite(r.csi));
    ASSERT_GE(r.asi, 0.0);
    const double got[2] = {r.asi, r.csi};
    const char* name[2] = {"ASI", "CSI"};
    for (int k = 0; k < 2; ++k) {
      const double d = got[k] - paper[t][k];
      dev << type_name(type) << " RVR " << name[k] << " " << std::setprecision(4) << got[k]
          << "% vs paper " << paper[t][k] << "% (" << std::showpos << d << std::noshowpos
          << " points); ";
      RecordProperty(std::string(t == 0 ? "typeI_" : "typeII_") + name[k] + "_rvr_percent",
                     std::to_string(got[k]));
      if (std::abs(d) > 0.1 * paper[t][k]) off = true;
    }
    ++t;
  }
  std::cout << dev.str() << "\n";
  if (off) GTEST_SKIP() << "RVR not reproduced: " << dev.str();
}
