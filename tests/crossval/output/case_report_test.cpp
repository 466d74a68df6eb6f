// The case report (crossval/output/report_markdown.cpp, report_html.cpp): one Document, two
// renderers.
#include <gtest/gtest.h>

#include <regex>

#include "crossval/output/report_html.hpp"
#include "crossval/output/report_markdown.hpp"
#include "tests/crossval/output/writer_fixture.hpp"

using namespace stiffx;
using namespace stiffx::crossval;
using namespace stiffx::test;

TEST(CaseReport, MarkdownAndHtmlReportsCarryTheSameSectionsForEveryPose) {
  const CaseRun& r = two_pose_run();
  const std::string md = report_markdown(r), html = report_html(r);
  const std::regex h2md("\n## "), h3md("\n### ");
  auto n_md = [&](const std::regex& re) {
    return std::distance(std::sregex_iterator(md.begin(), md.end(), re), std::sregex_iterator());
  };
  EXPECT_EQ(n_md(h2md), count(html, "<h2>"));
  EXPECT_EQ(n_md(h3md), count(html, "<h3>"));
  EXPECT_NE(md.find("## Pose 'tilted'"), std::string::npos);
  EXPECT_NE(html.find("<h2>Pose 'tilted'</h2>"), std::string::npos);
  EXPECT_NE(md.find("tilted_beam_K33_equals_analytic"), std::string::npos);
  EXPECT_EQ(md.find("<svg"), std::string::npos);       // figures are HTML-only
  EXPECT_GE(count(html, "<svg"), 3);                   // mechanism at each pose, K_ii bars
  EXPECT_EQ(html.find("<script"), std::string::npos);  // self-contained, no scripts
}
