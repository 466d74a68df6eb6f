// The mechanism blocks: limbs, segments and joints (crossval/schema/mechanism.cpp).
#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "tests/crossval/schema/schema_test_support.hpp"

using namespace stiffx;
using namespace stiffx::crossval;
using namespace stiffx::test;

TEST(MechanismBlock, UnknownJointTypeInANestedListNamesItsIndexPath) {
  std::string t;
  const InputError e = load_error("{type: S, at: platform}", "{type: Q, at: platform}", &t);
  EXPECT_EQ(e.field(), "limbs[0].joints[2].type");
  EXPECT_EQ(e.line(), line_of(t, "{type: Q, at: platform}"));
}

TEST(MechanismBlock, ReferenceToAnUndefinedSectionIsAnError) {
  std::string t;
  const InputError e = load_error("{section: rod, material: steel, length: rest}",
                                  "{section: rodd, material: steel, length: rest}", &t);
  EXPECT_EQ(e.field(), "limbs[0].segments[1].section");
  EXPECT_NE(std::string(e.what()).find("no section named 'rodd'"), std::string::npos);
}

TEST(MechanismBlock, AxisOf1e308IsRefusedByTheMagnitudeBoundNotAsZeroLength) {
  std::string t;
  const InputError e =
      load_error("axis: [0, 1, 0]", "axis: [0, 1e308, 0]", &t,
                 std::string(STIFFX_SOURCE_DIR) + "/cases/zhang2018_2rpu_spr_home.yaml");
  EXPECT_EQ(e.field(), "limbs[0].joints[2].axis[1]");
  EXPECT_TRUE(has(e, "magnitude at most")) << e.what();
}
