// The `materials` and `sections` blocks (crossval/schema/materials.cpp).
#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "tests/crossval/schema/schema_test_support.hpp"

using namespace stiffx;
using namespace stiffx::crossval;
using namespace stiffx::test;

TEST(MaterialsBlock, NonNumericModulusNamesTheMaterialField) {
  std::string t;
  const InputError e = load_error("E: 210", "E: steel", &t);
  EXPECT_EQ(e.field(), "materials.steel.E");
  EXPECT_EQ(e.line(), line_of(t, "E: steel"));
  EXPECT_NE(std::string(e.what()).find("expected a number"), std::string::npos) << e.what();
}

TEST(MaterialsBlock, DuplicateKeyInMaterialIsRefusedWithItsLine) {
  std::string t;
  const InputError e = load_error("E: 210", "E: 210, E: 100", &t);
  EXPECT_EQ(e.field(), "materials.steel.E");
  EXPECT_EQ(e.line(), line_of(t, "E: 210, E: 100"));
  EXPECT_TRUE(has(e, "found 'E' again")) << e.what();
}

TEST(MaterialsBlock, InfiniteModulusIsRefusedAtLoadNotAsAPoissonRatio) {
  std::string t;
  const InputError e = load_error("E: 210", "E: .inf", &t);
  EXPECT_EQ(e.field(), "materials.steel.E");
  EXPECT_TRUE(has(e, "expected a finite number, found '.inf'")) << e.what();
}
