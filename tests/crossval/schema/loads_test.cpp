// The `loads` block (crossval/schema/loads.cpp).
#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "tests/crossval/schema/schema_test_support.hpp"

using namespace stiffx;
using namespace stiffx::crossval;
using namespace stiffx::test;

TEST(LoadsBlock, NanInALoadWrenchNamesTheComponent) {
  std::string t;
  const InputError e = load_error("wrench: [100,", "wrench: [.nan,", &t);
  EXPECT_EQ(e.field(), "loads.wrench[0]");
  EXPECT_TRUE(has(e, "finite")) << e.what();
}
