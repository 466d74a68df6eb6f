// The cross-case comparison page (crossval/output/comparison_report.cpp, stages/compare_cases).
#include <gtest/gtest.h>

#include "crossval/output/comparison_report.hpp"
#include "crossval/stages/compare_cases.hpp"
#include "tests/crossval/output/writer_fixture.hpp"

using namespace stiffx;
using namespace stiffx::crossval;
using namespace stiffx::test;

TEST(ComparisonReport, ComparisonPageJudgesEachDofAgainstTheDeclaredRelation) {
  // A case against itself: every ratio is exactly 1, so "close" holds and "less" does not.
  const CaseRun& r = two_pose_run();
  ComparisonSpec s;
  s.name = "self";
  s.title = "self-comparison";
  s.claim = "identical";
  s.expect = {ComparisonSpec::Relation::close, ComparisonSpec::Relation::less,
              ComparisonSpec::Relation::none,  ComparisonSpec::Relation::close,
              ComparisonSpec::Relation::close, ComparisonSpec::Relation::close};
  const ComparisonResult res = compare_cases(s, r, r);
  ASSERT_EQ(res.rows.size(), 12u);  // analytic and beam, 6 dofs
  for (const auto& row : res.rows) {
    if (row.a == 0) continue;  // a dof the load does not deflect has no ratio
    EXPECT_DOUBLE_EQ(row.ratio, 1.0);
    EXPECT_EQ(row.agrees, row.expect != ComparisonSpec::Relation::less);
    EXPECT_EQ(row.judged, row.expect != ComparisonSpec::Relation::none);
  }
  const std::string md = comparison_markdown(res);
  EXPECT_NE(md.find("# self-comparison"), std::string::npos);
  EXPECT_NE(md.find("Claim: identical"), std::string::npos);
}
