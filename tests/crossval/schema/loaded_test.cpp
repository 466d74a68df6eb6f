// The `loaded` block (crossval/schema/loaded.cpp): units, defaults and the place of a refusal.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "core/errors.hpp"
#include "crossval/case.hpp"
#include "tests/crossval/schema/schema_test_support.hpp"

using namespace stiffx;
using namespace stiffx::crossval;
using namespace stiffx::test;

TEST(LoadedBlock, ThePreloadIsConvertedToSIAndTheDefaultsApply) {
  // stewart_6sps states N and mm: the moment 200000 N*mm is 200 N*m.
  const Case c = load_case(kStewartCase);
  ASSERT_TRUE(c.loaded.given);
  Wrench w;
  w << 0, 0, -10000, 200, 0, 0;
  EXPECT_LT((c.loaded.wrench - w).norm(), 1e-12 * w.norm());
  EXPECT_EQ(c.loaded.following, LoadedSpec::Following::dead);
  EXPECT_EQ(c.loaded.buckling_modes, 3);
  EXPECT_TRUE(c.loaded.gravity.isZero());
}

TEST(LoadedBlock, AFollowerAndGravityAreRead) {
  std::ifstream in(kStewartCase, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  const std::string from = "  following: dead";
  ASSERT_NE(text.find(from), std::string::npos);
  text.replace(text.find(from), from.size(), "  following: follower\n  gravity: [0, 0, -9.81]");
  const Case c = load_case_from_string(text, "stewart.yaml");
  EXPECT_EQ(c.loaded.following, LoadedSpec::Following::follower);
  EXPECT_EQ(c.loaded.gravity, Vec3(0, 0, -9.81));
}

TEST(LoadedBlock, AnInfiniteWrenchComponentIsRefusedAtItsLine) {
  std::string t;
  const InputError e = load_error("wrench: [0, 0, -10000,", "wrench: [0, 0, .inf,", &t);
  EXPECT_EQ(e.field(), "loaded.wrench[2]");
  EXPECT_EQ(e.line(), line_of(t, "wrench: [0, 0, .inf,"));
  EXPECT_TRUE(has(e, "finite")) << e.what();
}
