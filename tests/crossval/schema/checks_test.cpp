// The `checks` block (crossval/schema/checks.cpp): quantities resolved at load, justifications and
// tolerance bounds.
#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "tests/crossval/schema/schema_test_support.hpp"

using namespace stiffx;
using namespace stiffx::crossval;
using namespace stiffx::test;

TEST(ChecksBlock, CheckWithoutJustificationIsRejected) {
  std::string t;
  const InputError e = load_error("why: \"S-P-S legs", "wy: \"S-P-S legs", &t);
  EXPECT_NE(std::string(e.what()).find("unknown key 'wy'"), std::string::npos) << e.what();
}

TEST(ChecksBlock, MalformedQuantityIsRejectedAtLoad) {
  std::string t;
  const InputError e = load_error("quantity: \"K[1,1]\"", "quantity: \"K[7,1]\"", &t);
  EXPECT_EQ(e.field(), "checks[0].quantity");
  EXPECT_EQ(e.line(), line_of(t, "K[7,1]"));
}

TEST(ChecksBlock, InfiniteOrHugeToleranceIsRefusedSoTheGateCannotBeDefeated) {
  std::string t;
  const InputError inf = load_error("tolerance: ", "tolerance: .inf #", &t);
  EXPECT_TRUE(has(inf, "finite")) << inf.what();
  const InputError big = load_error("tolerance: ", "tolerance: 2 #", &t);
  EXPECT_TRUE(has(big, "at most 1")) << big.what();
  EXPECT_EQ(big.line(), line_of(t, "tolerance: 2 #"));
}
