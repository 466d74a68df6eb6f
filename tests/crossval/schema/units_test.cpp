// The `units` block (crossval/schema/units.cpp): case-file units converted to SI.
#include <gtest/gtest.h>

#include "core/constants.hpp"
#include "crossval/case.hpp"
#include "tests/crossval/schema/schema_test_support.hpp"

using namespace stiffx;
using namespace stiffx::crossval;
using namespace stiffx::test;

TEST(UnitsBlock, StewartCaseLoadsAndConvertsMillimetresAndGigapascalsToSI) {
  const Case c = load_case(kStewartCase);
  EXPECT_EQ(c.limbs.size(), 6u);
  EXPECT_DOUBLE_EQ(c.materials.at("steel").E, 210e9);
  EXPECT_NEAR(c.materials.at("steel").G, 210e9 / 2.6, 1);
  EXPECT_NEAR(c.poses[0].given.at("z"), 0.6, 1e-15);
  // 20000 N/mm = 2e7 N/m.
  EXPECT_DOUBLE_EQ(c.limbs[0].joints[1].actuator_stiffness, 2e7);
  // 10000 N*mm = 10 N*m.
  EXPECT_DOUBLE_EQ(c.load.wrench[5], 10.0);
  EXPECT_NEAR(c.sections.at("rod").A, kPi * 0.025 * 0.025 / 4, 1e-15);
}
