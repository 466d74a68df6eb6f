// Checks that need a model the command did not request (docs/outputs.md, "Check kinds"): SKIP,
// counted apart, never a failure, the same rule in `run`, `check` and `sweep`; and the one-line
// tally that `check` and `sweep` end with.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tests/crossval/cli_run.hpp"

using namespace stiffx::crossval::test_support;

namespace {

bool has(const std::string& text, const std::string& what) {
  return text.find(what) != std::string::npos;
}

}  // namespace

TEST(CliSkip, ASweepCheckOfAnUnrequestedModelIsSkippedAndTheSweepExitsZero) {
  const auto dir = scratch_dir("skip_sweep");
  std::string out;
  // The README's example: the Fig 4 map with two of its three models.
  const int rc = run_stiffx("sweep " + kCaseDir +
                                "zhang2018_2rpu2spr_home.yaml --sweep fig4_alpha_beta "
                                "--models analytic,beam --out o",
                            dir, &out);
  EXPECT_EQ(rc, 0) << out;
  EXPECT_TRUE(has(out,
                  "SKIP zhang2018_2rpu2spr_home sweep fig4_alpha_beta "
                  "deviation_beam_vs_paper_method_k_w"))
      << out;
  EXPECT_TRUE(has(out, "model 'paper_method' not requested")) << out;
  EXPECT_TRUE(has(out, "11 checks: 8 PASS, 2 KNOWN, 0 FAIL, 1 SKIP")) << out;
  const nlohmann::json j = nlohmann::json::parse(
      read_file(dir / "o/zhang2018_2rpu2spr_home_sweep_fig4_alpha_beta/sweep.json"));
  int skipped = 0;
  for (const auto& c : j.at("checks")) skipped += c.value("skipped", false) ? 1 : 0;
  EXPECT_EQ(skipped, 1);
}

TEST(CliSkip, ARunWithOneModelSkipsTheChecksOfTheOthersAndCountsOnlyTheRest) {
  const auto dir = scratch_dir("skip_run");
  std::string out;
  const int rc = run_stiffx(
      "run " + kCaseDir + "zhang2018_2rpu2spr_home.yaml --models analytic --out o", dir, &out);
  EXPECT_EQ(rc, 0) << out;
  const nlohmann::json j =
      nlohmann::json::parse(read_file(dir / "o/zhang2018_2rpu2spr_home/results.json"));
  int skipped = 0, counted = 0, passed = 0;
  // The case's checks and its variants' (the status table counts both).
  std::vector<nlohmann::json> checks(j.at("checks").begin(), j.at("checks").end());
  for (const auto& v : j.at("variants"))
    for (const auto& c : v.at("checks")) checks.push_back(c);
  for (const auto& c : checks) {
    const bool s = c.value("skipped", false);
    skipped += s ? 1 : 0;
    counted += s ? 0 : 1;
    passed += c.at("passed").get<bool>() ? 1 : 0;
    if (s) {
      EXPECT_TRUE(has(c.at("message").get<std::string>(), "not requested")) << c.dump();
    }
  }
  EXPECT_GT(skipped, 0);
  // The status table's column is passed / counted: the skipped checks are not in it.
  EXPECT_TRUE(has(out, std::to_string(passed) + "/" + std::to_string(counted))) << out;
  EXPECT_TRUE(has(read_file(dir / "o/zhang2018_2rpu2spr_home/report.md"), "| SKIP |"));
}

TEST(CliSkip, CheckEndsWithTheTallyOfItsChecks) {
  const auto dir = scratch_dir("skip_check");
  std::string out;
  const int rc = run_stiffx("check " + kCaseDir + "zhang2018_2rpu_spr_home.yaml", dir, &out);
  EXPECT_EQ(rc, 0) << out;
  // Every check of the case passes at the quick mesh (the case's CI gate); none is skipped.
  EXPECT_TRUE(has(out, " FAIL, 0 SKIP")) << out;
  EXPECT_TRUE(has(out, " 0 FAIL,")) << out;
}
