// JUnit XML (crossval/output/junit.cpp).
#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "crossval/output/junit.hpp"
#include "tests/crossval/output/writer_fixture.hpp"

using namespace stiffx;
using namespace stiffx::crossval;
using namespace stiffx::test;

TEST(Junit, JunitCountsEveryCheckFailureAndCaseError) {
  const CaseRun& r = two_pose_run();
  const int n = static_cast<int>(r.all_checks().size());
  std::vector<CaseOutcome> outs{{"two_pose", "two_pose.yaml", &r, "", 1.0},
                                {"broken", "broken.yaml", nullptr, "bad <input> & more", 0.1}};
  const std::string x = junit_xml(outs);
  int failed = 0;
  for (const CheckResult* c : r.all_checks()) failed += c->failed() ? 1 : 0;
  EXPECT_NE(x.find("tests=\"" + std::to_string(n + 1) + "\" failures=\"" + std::to_string(failed) +
                   "\" errors=\"1\""),
            std::string::npos)
      << x;
  EXPECT_EQ(count(x, "<testcase "), n + 1);
  EXPECT_NE(x.find("name=\"tilted_beam_K33_equals_analytic @ tilted\""), std::string::npos);
  EXPECT_NE(x.find("bad &lt;input&gt; &amp; more"), std::string::npos);
}

TEST(Junit, ACheckOfAnUnrequestedModelIsASkippedTestcaseNotAFailure) {
  RunOptions o;
  o.models = {true, false, false, false, false, false};  // analytic only: the beam check skips
  const CaseRun r = run_case(two_pose_case(), o);
  const std::string x = junit_xml({{"two_pose", "two_pose.yaml", &r, "", 1.0}});
  int skipped = 0, failed = 0;
  for (const CheckResult* c : r.all_checks()) skipped += c->skipped, failed += c->failed();
  EXPECT_GE(skipped, 1);
  EXPECT_EQ(count(x, "<skipped message=\"model 'beam' not requested\"/>"), skipped) << x;
  EXPECT_NE(x.find("failures=\"" + std::to_string(failed) + "\" errors=\"0\" skipped=\"" +
                   std::to_string(skipped) + "\""),
            std::string::npos)
      << x;
}
