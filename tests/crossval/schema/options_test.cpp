// The `mesh` and `analytic` option blocks (crossval/schema/options.cpp).
#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "tests/crossval/schema/schema_test_support.hpp"

using namespace stiffx;
using namespace stiffx::crossval;
using namespace stiffx::test;

TEST(OptionsBlock, BeamElementsPerSegmentOfOneBillionIsRefusedWithTheBound) {
  std::string t;
  const InputError e =
      load_error("beam_elements_per_segment: 4", "beam_elements_per_segment: 1e9", &t);
  EXPECT_EQ(e.field(), "mesh.beam_elements_per_segment");
  EXPECT_TRUE(has(e, "expected 1..1000")) << e.what();
}

TEST(OptionsBlock, UnknownAnalyticParamIsRefused) {
  std::string t;
  const InputError e = load_error("params: {shear: 1}", "params: {shear: 1, sheer: 1}", &t);
  EXPECT_EQ(e.field(), "analytic.params.sheer");
}
