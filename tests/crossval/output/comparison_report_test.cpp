// The cross-case comparison page (crossval/output/comparison_report.cpp, stages/compare_cases).
#include <gtest/gtest.h>

#include "core/dof_names.hpp"
#include "crossval/output/comparison_json.hpp"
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

// A declared known contradiction is KNOWN while the claim fails there and FAIL once it holds (the
// contradiction vanished), as an expected deviation is; the tally and the JSON say the same.
TEST(ComparisonReport, AKnownContradictionIsKnownWhileItHoldsAndFailsOnceItVanishes) {
  // Against itself under a unit wrench: every ratio 1, so "less" fails and "close" holds.
  CaseRun r = two_pose_run();
  r.poses[0].load = Wrench::Ones();
  ComparisonSpec s;
  s.name = "self";
  s.title = "self-comparison";
  s.claim = "identical";
  // Two dofs the load deflects (a dof it does not deflect has no ratio).
  std::vector<int> dofs;
  for (const auto& row : compare_cases(s, r, r).rows)
    if (row.model == ModelKind::analytic && row.a != 0 && dofs.size() < 2) dofs.push_back(row.dof);
  ASSERT_EQ(dofs.size(), 2u);
  const int p = dofs[0], q = dofs[1];
  s.expect[p] = ComparisonSpec::Relation::less;
  s.expect[q] = ComparisonSpec::Relation::close;
  s.known.push_back({p, {}, "p is known not to be less", {}});
  const ComparisonResult res = compare_cases(s, r, r);
  for (const auto& row : res.rows) {
    const std::string expected = row.dof == p ? "KNOWN" : row.dof == q ? "PASS" : "—";
    EXPECT_EQ(comparison_verdict(row), expected) << row.dof;
  }
  EXPECT_EQ(comparison_tally(res).line(), "4 checks: 2 PASS, 2 KNOWN, 0 FAIL, 0 SKIP");
  const nlohmann::json j = comparison_json(res);
  EXPECT_EQ(j["format"], kComparisonFormat);
  EXPECT_TRUE(j["passed"].get<bool>());
  EXPECT_EQ(j["rows"][p]["verdict"], "KNOWN");
  EXPECT_EQ(j["rows"][p]["why"], "p is known not to be less");
  // The claim now holds in p (ratio 1 is close), so the known contradiction vanished.
  s.expect[p] = ComparisonSpec::Relation::close;
  const ComparisonResult vanished = compare_cases(s, r, r);
  EXPECT_EQ(comparison_verdict(vanished.rows[p]), "FAIL: the known contradiction vanished");
  EXPECT_EQ(comparison_tally(vanished).fail, 2);  // analytic and beam
  EXPECT_FALSE(comparison_json(vanished)["passed"].get<bool>());
  // Limited to one model: the other model's row is an ordinary FAIL of the claim.
  s.expect[p] = ComparisonSpec::Relation::less;
  s.known[0].models = {ModelKind::beam};
  const ComparisonResult one = compare_cases(s, r, r);
  for (const auto& row : one.rows) {
    if (row.dof != p) continue;
    EXPECT_EQ(comparison_verdict(row), row.model == ModelKind::beam ? "KNOWN" : "FAIL");
  }
  const std::string md = comparison_markdown(one);
  EXPECT_NE(md.find("Known contradictions"), std::string::npos) << md;
  EXPECT_NE(md.find(std::string("- ") + kDofNames[p] + " (beam;"), std::string::npos) << md;
}
