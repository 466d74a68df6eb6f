// results.json (crossval/output/results_json.cpp), and the two-pose run it writes: every pose with
// its own checks.
#include <gtest/gtest.h>

#include "core/constants.hpp"
#include "crossval/output/results_json.hpp"
#include "tests/crossval/output/writer_fixture.hpp"

using namespace stiffx;
using namespace stiffx::crossval;
using namespace stiffx::test;

TEST(ResultsJson, EveryPoseOfTheCaseIsEvaluatedWithItsOwnChecks) {
  const CaseRun& r = two_pose_run();
  ASSERT_EQ(r.poses.size(), 2u);
  EXPECT_EQ(r.poses[1].placement.pose_name, "tilted");
  // α = 20°, β = −10° reach the solved coordinates (the pose is given, not solved around).
  EXPECT_NEAR(r.poses[1].placement.coordinates[3], 20 * kPi / 180, 1e-12);
  EXPECT_NEAR(r.poses[1].placement.coordinates[4], -10 * kPi / 180, 1e-12);
  // A tilted pose has another K: at least 1% off in some entry.
  const Mat6 D = r.poses[1].model(ModelKind::beam).K - r.poses[0].model(ModelKind::beam).K;
  EXPECT_GT(D.cwiseAbs().maxCoeff(),
            1e-2 * r.poses[0].model(ModelKind::beam).K.cwiseAbs().maxCoeff());
  ASSERT_EQ(r.poses[1].checks.size(), 1u);
  EXPECT_EQ(r.poses[1].checks[0].spec->name, "tilted_beam_K33_equals_analytic");
  EXPECT_TRUE(r.poses[1].checks[0].passed) << r.poses[1].checks[0].deviation;
  EXPECT_EQ(r.all_checks().size(), two_pose_case().checks.size());
}

TEST(ResultsJson, ResultsJsonKeepsTheFirstPoseAtTopLevelAndCarriesEveryPose) {
  const CaseRun& r = two_pose_run();
  // Through text and back, as a consumer reads it.
  const nlohmann::json j = nlohmann::json::parse(results_json(r).dump(2));
  ASSERT_EQ(j.at("poses").size(), 2u);
  EXPECT_EQ(j.at("pose").at("name"), "home");
  EXPECT_EQ(j.at("poses").at(1).at("pose").at("name"), "tilted");
  EXPECT_EQ(j.at("models"), j.at("poses").at(0).at("models"));
  for (int p = 0; p < 2; ++p)
    for (int i = 0; i < 6; ++i)
      for (int k = 0; k < 6; ++k)  // nlohmann writes doubles round-trip exact
        EXPECT_EQ(j["poses"][p]["models"]["beam"]["K"][i][k].get<double>(),
                  r.poses[static_cast<std::size_t>(p)].model(ModelKind::beam).K(i, k));
  EXPECT_FALSE(j["models"]["solid"]["available"].get<bool>());
  EXPECT_EQ(j["models"]["solid"]["status"], ModelStatus().text());
  // Every check of every pose at the top level, each naming its pose.
  ASSERT_EQ(j.at("checks").size(), two_pose_case().checks.size());
  EXPECT_EQ(j["checks"].back()["pose"], "tilted");
}
