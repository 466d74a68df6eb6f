// The `compare` block (crossval/schema/compare.cpp): known contradictions of a claim.
#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "tests/crossval/schema/schema_test_support.hpp"

using namespace stiffx;
using namespace stiffx::crossval;
using namespace stiffx::test;

namespace {
const std::string kGu = std::string(STIFFX_SOURCE_DIR) + "/cases/gu2020_type1_4_2prr.yaml";
}

TEST(CompareBlock, AKnownContradictionOfADirectionWithoutAClaimIsRefusedAtItsLine) {
  std::string t;
  const InputError e =
      load_error("expect: {x: less, y: close,", "expect: {x: none, y: close,", &t, kGu);
  EXPECT_EQ(e.field(), "compare[0].known[0].dof");
  EXPECT_EQ(e.line(), line_of(t, "- dof: x"));
  EXPECT_TRUE(has(e, "expect.x is none: there is no claim to contradict")) << e.what();
}

TEST(CompareBlock, AKnownContradictionNamingAnUnknownModelIsRefused) {
  std::string t;
  const InputError e = load_error("models: [paper_method]", "models: [paper_methods]", &t, kGu);
  EXPECT_EQ(e.field(), "compare[0].known[1].models[0]");
  EXPECT_TRUE(has(e, "unknown model 'paper_methods'")) << e.what();
}

TEST(CompareBlock, AKnownContradictionWithoutWhyIsRefused) {
  std::string t;
  const InputError e =
      load_error("      - dof: z\n        models: [paper_method]\n        why:",
                 "      - dof: z\n        models: [paper_method]\n        whyy:", &t, kGu);
  EXPECT_TRUE(has(e, "whyy")) << e.what();
}
