// The report figures (crossval/output/svg_plots.cpp).
#include <gtest/gtest.h>

#include "crossval/output/svg_plots.hpp"
#include "tests/crossval/output/writer_fixture.hpp"

using namespace stiffx;
using namespace stiffx::crossval;
using namespace stiffx::test;

TEST(SvgPlots, MechanismSvgDrawsEveryJointInBothViewsAndIsClosed) {
  const PoseRun& p = two_pose_run().first();
  const std::string svg = mechanism_svg(p);
  int n_joints = 0;
  for (const auto& l : p.placement.limbs) n_joints += static_cast<int>(l.joints.size());
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_EQ(svg.substr(svg.size() - 7), "</svg>\n");
  // One circle per joint per view, plus the reference point in each view.
  EXPECT_EQ(count(svg, "<circle"), 2 * n_joints + 2);
  EXPECT_EQ(count(svg, "<svg"), 1);
  const std::string bars = kii_svg(p);
  // 2 models × (K_ii, 1/C_ii) × 6 dofs bars, each with a tooltip.
  EXPECT_EQ(count(bars, "<title>"), 24);
  EXPECT_EQ(convergence_svg(ConvergenceStudy{}), "");
}
