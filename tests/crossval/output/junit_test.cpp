// JUnit XML (crossval/output/junit.cpp).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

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
  EXPECT_EQ(count(x, "message=\"model 'beam' not requested\"/>"), skipped) << x;
  EXPECT_NE(x.find("failures=\"" + std::to_string(failed) + "\" errors=\"0\" skipped=\"" +
                   std::to_string(skipped) + "\""),
            std::string::npos)
      << x;
}

namespace {
/// xmllint's exit status validating `xml` against tests/data/junit/junit.xsd (0: valid).
int validate_junit(const std::string& xml, const std::string& name) {
  const std::filesystem::path f =
      std::filesystem::temp_directory_path() /
      ("stiffx_junit_" + name + "_" + std::to_string(::getpid()) + ".xml");
  std::ofstream(f) << xml;
  const std::string cmd = std::string(STIFFX_XMLLINT) +
                          " --noout --schema '" STIFFX_SOURCE_DIR "/tests/data/junit/junit.xsd' '" +
                          f.string() + "' 2>/dev/null";
  const int st = std::system(cmd.c_str());
  std::filesystem::remove(f);
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}
}  // namespace

// Every outcome JUnit can carry (a pass, a known deviation, a failure, a skip, a case error)
// validates against the Jenkins JUnit schema; each testcase has a time without an exponent, its
// source line, and the check's numbers as properties. Documents breaking the schema (no name, an
// exponent in a time) are refused, so the validation can fail.
TEST(Junit, EveryOutcomeValidatesAgainstTheJenkinsJunitSchemaAndBrokenOnesDoNot) {
  RunOptions o;
  o.models = {true, false, false, false, false, false};  // analytic only: the beam checks skip
  const CaseRun skipped = run_case(two_pose_case(), o);
  const std::string x = junit_xml({{"two_pose", "two_pose.yaml", &two_pose_run(), "", 1.25e-5},
                                   {"skipped", "two_pose.yaml", &skipped, "", 0.5},
                                   {"broken", "broken.yaml", nullptr, "bad <input> & more", 0.1}});
  EXPECT_EQ(validate_junit(x, "all"), 0) << x;
  EXPECT_NE(x.find("time=\"0.000013\""), std::string::npos) << x;
  EXPECT_NE(x.find("<property name=\"kind\" value=\"agreement\"/>"), std::string::npos) << x;
  EXPECT_NE(x.find("<property name=\"tolerance\""), std::string::npos) << x;
  EXPECT_NE(x.find("file=\"two_pose.yaml\" line=\""), std::string::npos) << x;
  EXPECT_NE(x.find("<skipped type=\"model not requested\""), std::string::npos) << x;
  EXPECT_NE(x.find("<error type=\"input or run error\""), std::string::npos) << x;
  std::string no_name = x;
  no_name.replace(no_name.find(" name=\"run\""), 11, "");
  EXPECT_NE(validate_junit(no_name, "noname"), 0) << "a testcase without a name was accepted";
  std::string exponent = x;
  exponent.replace(exponent.find("time=\"0.000013\""), 15, "time=\"1.25e-05\"");
  EXPECT_NE(validate_junit(exponent, "exponent"), 0) << "a time with an exponent was accepted";
}
