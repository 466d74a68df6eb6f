// The loaded-state stage (crossval/stages/loaded.hpp, issue #19): the beam FE model's change of
// the platform stiffness under a preload against the analytic closed form, the dead moment's
// antisymmetric part, the beam buckling factors against the legs' Euler margins, the linearity
// of the buckling factors in the preload, and a case without `loaded:` unchanged.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "crossval/beam_builder.hpp"
#include "crossval/case.hpp"
#include "crossval/output/results_json.hpp"
#include "crossval/run.hpp"
#include "crossval/stages/loaded.hpp"
#include "crossval/stages/models.hpp"
#include "crossval/stages/place.hpp"

using namespace stiffx;
using namespace stiffx::crossval;

namespace {

const std::string kStewart = std::string(STIFFX_SOURCE_DIR) + "/cases/stewart_6sps.yaml";
constexpr double kDeg = 3.14159265358979323846 / 180;

std::string sci(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3e", v);
  return b;
}

// The Stewart case with a second, tilted and shifted pose (all six coordinates given, so the leg
// lengths follow): every leg at a different length and inclination, the load shared unevenly.
Case stewart_with_tilted_pose() {
  Case c = load_case(kStewart);
  PoseSpec p = c.poses.at(0);
  p.name = "tilted";
  p.given = {{"x", 0.02},         {"y", -0.015},       {"z", 0.62},
             {"alpha", 6 * kDeg}, {"beta", -4 * kDeg}, {"gamma", 5 * kDeg}};
  c.poses.push_back(p);
  return c;
}

RunOptions analytic_and_beam() {
  RunOptions o;
  o.models = {};
  o.models[index_of(ModelKind::analytic)] = true;
  o.models[index_of(ModelKind::beam)] = true;
  o.attribution = false;
  o.coupling_attribution = false;
  o.modes = 0;
  return o;
}

// The stages the loaded state needs, at pose `p`.
PoseRun loaded_pose(const Case& c, int p) {
  const RunOptions o = analytic_and_beam();
  PoseRun pose = place_pose(c, p, o);
  compute_analytic_model(c, o, pose);
  compute_beam_model(c, o, pose);
  compute_loaded_state(c, o, pose);
  return pose;
}

Mat6 skew_part(const Mat6& K) {
  return 0.5 * (K - K.transpose());
}

}  // namespace

TEST(LoadedState, BeamChangeOfStiffnessEqualsAnalyticClosedFormAtHomeAndTilted) {
  // S-P-S legs are two-force members: the analytic K_t − K is the exact closed form (string
  // term t/L (I − uuᵀ) + rigid arm t[u]×[r]× per leg, −½[m]× from the dead moment). The beam
  // model's is the same physics by another route (beam K_G of each element from its section
  // forces, RBE2 arm terms, condensation of K + K_G): a pinned-pinned leg's bending modes carry
  // no K_G coupling to its rigid rotation (∫ w_r' w_b' = w_r'·[w_b] = 0), so the condensed
  // change is the string term to round-off. 1e-6 of the change (the brief's bound): measured
  // 6.9e-11 (home) and 4.9e-11 (tilted), round-off of the change (~1e4) taken out of K (~1e8).
  const Case c = stewart_with_tilted_pose();
  for (int p = 0; p < 2; ++p) {
    SCOPED_TRACE(c.poses[p].name);
    const PoseRun pose = loaded_pose(c, p);
    ASSERT_TRUE(pose.loaded);
    const PoseLoaded& l = *pose.loaded;
    ASSERT_TRUE(l.analytic.status.ok()) << l.analytic.status;
    ASSERT_TRUE(l.beam.status.ok()) << l.beam.status;
    EXPECT_NE(l.analytic.method.find("two-force"), std::string::npos);
    const double dev = relative_deviation(l.beam.delta, l.analytic.delta);
    RecordProperty("change_deviation_" + c.poses[p].name, sci(dev));
    EXPECT_LT(dev, 1e-6);
    EXPECT_DOUBLE_EQ(dev, l.change_deviation);
    // The same leg forces: one linear solve of the same two-force mechanism, 1e-9 relative.
    for (std::size_t i = 0; i < l.limbs.size(); ++i)
      EXPECT_NEAR(l.beam.limb_forces[i], l.analytic.limb_forces[i],
                  1e-9 * std::abs(l.analytic.limb_forces[i]));
  }
}

TEST(LoadedState, AntisymmetricPartOfEachModelsTangentIsMinusHalfTheDeadMomentCross) {
  // K_t − K_tᵀ = −[m]× for the dead moment m held at P (both headers; established by finite
  // differences in tests/analytic and tests/fem). 1e-9 relative to |½[m]×|: the symmetric part
  // is ~1e8 and the skew one 1e2, so round-off of K (1e-16·1e8) is 1e-10 of it; measured
  // 7.3e-12 / 6.2e-12 (analytic: the rigid-arm terms summed over the legs). The beam's is 0:
  // fem adds −½[m]× to its symmetric condensation by construction (fem/buckling.hpp), so here
  // it pins that the stage passes the platform tangent through unchanged.
  const Case c = stewart_with_tilted_pose();
  for (int p = 0; p < 2; ++p) {
    SCOPED_TRACE(c.poses[p].name);
    const PoseRun pose = loaded_pose(c, p);
    const PoseLoaded& l = *pose.loaded;
    const Mat6 expect = dead_moment_skew(l.preload.tail<3>());
    ASSERT_GT(expect.norm(), 0);
    for (const LoadedModel* m : {&l.analytic, &l.beam}) {
      ASSERT_TRUE(m->status.ok());
      const double dev = (skew_part(m->K_t) - expect).norm() / expect.norm();
      RecordProperty(
          std::string("skew_deviation_") + (m == &l.beam ? "beam_" : "analytic_") + c.poses[p].name,
          sci(dev));
      EXPECT_LT(dev, 1e-9);
    }
  }
}

namespace {

// The lowest Euler margin over the legs (the most compressed leg's, the legs being alike).
double lowest_margin(const LoadedModel& analytic) {
  double m = std::numeric_limits<double>::infinity();
  for (const LegMargin& g : analytic.legs) m = std::min(m, g.margin);
  return m;
}

// The beam model of the case at pose `pl` with n elements per segment, its lowest load factor.
double lowest_factor(const Case& c, const Placement& pl, int n, const Wrench& w,
                     bool shear = true) {
  BeamOptions bo;
  bo.elements_per_segment = n;
  bo.shear = shear;
  const BeamModel bm = build_beam_model(c, pl, bo);
  const LoadedModel m = beam_loaded_state(c, bm, c.loaded, w);
  return m.buckling.at(0).load_factor;
}

}  // namespace

TEST(LoadedState, LowestBeamBucklingFactorConvergesToTheWeakestLegsEulerMargin) {
  // The legs buckle before the platform sways (string terms t/L ~ 2.5e3 N/m against K ~ 1e7
  // N/m), so λ₁ is the most compressed leg's own pinned-pinned buckling, in its rod (segment 2,
  // d 25 mm). Analytic: the stepped column's exact root P_E (Timoshenko & Gere) and Engesser's
  // shear correction with the length-weighted shear compliance (exact for a uniform leg, an
  // approximation for this stepped one). Measured λ₁ / margin: 1.000366 (home) and 1.000376
  // (tilted) at the case's 4 elements per segment, 1.000250 / 1.000259 at 8, 1.000230 / 1.000240
  // at 16: the discretisation part (the element is an upper bound, O(h²) with shear) vanishes,
  // and 2.3e-4 remains. That rest is the shear model: with shear off in both (beam
  // Euler–Bernoulli, analytic P_E alone) the ratio is 1 + 5.4e-5, 3.4e-6, 2.1e-7, 1.3e-8 at 4, 8,
  // 16, 32 elements (O(h⁴), to the exact root), so the stepped Euler root and the beam K_G agree
  // and the 2.3e-4 (4 % of the 0.6 % shear correction) is Engesser's length weighting of the
  // stepped leg's shear compliance against the Timoshenko element's own shear in buckling.
  const Case c = stewart_with_tilted_pose();
  for (int p = 0; p < 2; ++p) {
    SCOPED_TRACE(c.poses[p].name);
    const PoseRun pose = loaded_pose(c, p);
    const PoseLoaded& l = *pose.loaded;
    const double margin = lowest_margin(l.analytic);
    ASSERT_TRUE(std::isfinite(margin));
    std::string weakest;
    double euler = std::numeric_limits<double>::infinity();  // shear-free margin
    for (const LegMargin& g : l.analytic.legs) {
      if (g.margin == margin) weakest = g.limb;
      euler = std::min(euler, g.euler_load / -g.axial_force);
    }
    const BucklingModeResult& first = l.beam.buckling.at(0);
    EXPECT_EQ(first.limb, weakest);
    EXPECT_EQ(first.segment, 1);  // the rod
    const double r4 = first.load_factor / margin;
    const double r8 = lowest_factor(c, pose.placement, 8, c.loaded.wrench) / margin;
    const double r16 = lowest_factor(c, pose.placement, 16, c.loaded.wrench) / margin;
    RecordProperty("ratio_minus_1_4_" + c.poses[p].name, sci(r4 - 1));
    RecordProperty("ratio_minus_1_16_" + c.poses[p].name, sci(r16 - 1));
    EXPECT_GT(r4, r8);
    EXPECT_GT(r8, r16);
    EXPECT_GT(r16, 1.0);
    EXPECT_LT(r4 - 1, 5e-4);   // measured 3.7e-4
    EXPECT_LT(r16 - 1, 3e-4);  // measured 2.4e-4: the shear model's part
    const double e32 = lowest_factor(c, pose.placement, 32, c.loaded.wrench, false) / euler;
    RecordProperty("shear_free_ratio_minus_1_32_" + c.poses[p].name, sci(e32 - 1));
    EXPECT_GT(e32, 1.0);
    EXPECT_LT(e32 - 1, 1e-7);  // measured 1.3e-8
  }
}

TEST(LoadedState, DoublingThePreloadHalvesEveryBucklingFactor) {
  // K_G is linear in the load (from the linear static solution): (K + λ K_G(2w)) = (K + 2λ
  // K_G(w)), so λ(2w) = λ(w)/2 exactly; Lanczos to 1e-12 on each leaves 1e-10. Measured 0:
  // doubling is exact in floating point, so both solves see K_G scaled by 2 bit for bit.
  const Case c = load_case(kStewart);
  const PoseRun pose = loaded_pose(c, 0);
  BeamOptions bo;
  bo.elements_per_segment = beam_elements_per_segment(c.mesh, MeshLevel::standard);
  const BeamModel bm = build_beam_model(c, pose.placement, bo);
  const LoadedModel one = beam_loaded_state(c, bm, c.loaded, c.loaded.wrench);
  const LoadedModel two = beam_loaded_state(c, bm, c.loaded, 2 * c.loaded.wrench);
  ASSERT_EQ(one.buckling.size(), two.buckling.size());
  double worst = 0;
  for (std::size_t k = 0; k < one.buckling.size(); ++k) {
    const double dev = std::abs(2 * two.buckling[k].load_factor - one.buckling[k].load_factor) /
                       one.buckling[k].load_factor;
    worst = std::max(worst, dev);
    EXPECT_LT(dev, 1e-10) << "mode " << k + 1;
  }
  RecordProperty("linearity_deviation", sci(worst));
  // The stage's own factors are those of the same model.
  EXPECT_NEAR(one.buckling[0].load_factor, pose.loaded->beam.buckling[0].load_factor,
              1e-10 * one.buckling[0].load_factor);
}

TEST(LoadedState, ACaseWithoutTheLoadedBlockWritesNoLoadedKeyAndOtherwiseTheSameResults) {
  // The block only adds poses[].loaded: without it results.json has no `loaded` key, and with it
  // everything else is byte-identical.
  Case with = load_case(kStewart);
  Case without = with;
  without.loaded = LoadedSpec{};
  ASSERT_TRUE(with.loaded.given);
  const RunOptions o = analytic_and_beam();
  const CaseRun a = run_case(with, o), b = run_case(without, o);
  nlohmann::json ja = results_json(a);
  const nlohmann::json jb = results_json(b);
  ASSERT_TRUE(ja["poses"][0].contains("loaded"));
  EXPECT_FALSE(jb["poses"][0].contains("loaded"));
  // Without the solid model requested, the loaded block has no solid entry (as before it).
  EXPECT_FALSE(ja["poses"][0]["loaded"].contains("solid"));
  EXPECT_FALSE(ja["poses"][0]["loaded"].contains("solid_change_deviation"));
  EXPECT_EQ(jb.dump().find("\"loaded\""), std::string::npos);
  for (auto& p : ja["poses"]) p.erase("loaded");
  EXPECT_EQ(ja.dump(), jb.dump());
}

TEST(LoadedState, LimbsThatAreNotTwoForceLegsTakeTheGeneralRouteAndNeverAbortTheRun) {
  // Zhang 2018's 2RPU-2SPR: R and U joints make the limbs transmit couples and constraint
  // forces, so the closed form does not apply; the stage takes the serial-chain route, and any
  // refusal is a status with its reason, not an exception out of the run.
  Case c = load_case(std::string(STIFFX_SOURCE_DIR) + "/cases/zhang2018_2rpu2spr_home.yaml");
  c.loaded.given = true;
  c.loaded.wrench << 0, 0, -1000, 0, 0, 0;
  PoseRun pose;
  ASSERT_NO_THROW(pose = loaded_pose(c, 0));
  const PoseLoaded& l = *pose.loaded;
  // Its limbs' links carry bending (rigid joint components), which the serial-chain route
  // (joint components only) cannot follow: refused naming the limb and its case-file line.
  EXPECT_EQ(l.analytic.status.state(), ModelStatus::State::failed);
  EXPECT_NE(l.analytic.status.reason().find("limb 'chain1'"), std::string::npos)
      << l.analytic.status;
  EXPECT_TRUE(std::isnan(l.change_deviation));
  // The beam model has no such restriction: its tangent and buckling factors are computed.
  ASSERT_TRUE(l.beam.status.ok()) << l.beam.status;
  EXPECT_FALSE(l.beam.buckling.empty());
}

TEST(LoadedState, AFollowerPreloadTurnsTheAntisymmetricPartToPlusHalfTheMomentCrossInBothModels) {
  // A follower load adds its own term [0 [f]×; 0 [m]×] (analytic/loaded_stiffness.hpp), the same
  // in both models, so the change still agrees to round-off and the skew part of the rotation
  // block becomes −½[m]× + [m]× = +½[m]× (the force's [f]× makes the coupling blocks
  // non-symmetric too; only the rotation block is compared). Same bounds and reasons as the
  // dead-load tests.
  Case c = load_case(kStewart);
  c.loaded.following = LoadedSpec::Following::follower;
  const PoseRun pose = loaded_pose(c, 0);
  const PoseLoaded& l = *pose.loaded;
  ASSERT_TRUE(l.follower);
  ASSERT_TRUE(l.analytic.status.ok() && l.beam.status.ok());
  EXPECT_LT(l.change_deviation, 1e-6);
  const Mat6 expect = -dead_moment_skew(l.preload.tail<3>());
  for (const LoadedModel* m : {&l.analytic, &l.beam}) {
    const Mat3 rot = skew_part(m->K_t).bottomRightCorner<3, 3>();
    EXPECT_LT((rot - expect.bottomRightCorner<3, 3>()).norm() / expect.norm(), 1e-9);
  }
  RecordProperty("follower_change_deviation", sci(l.change_deviation));
}
