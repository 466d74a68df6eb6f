// The field reader and the declared keys (crossval/schema/field.cpp, keys.cpp): unknown, duplicate
// and malformed keys and numbers, each refused with file, line and field.
#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "tests/crossval/schema/schema_test_support.hpp"

using namespace stiffx;
using namespace stiffx::crossval;
using namespace stiffx::test;

TEST(FieldReader, UnknownKeyIsAnErrorWithFileLineAndFieldPath) {
  std::string t;
  const InputError e =
      load_error("beam_elements_per_segment: 4", "beam_elements_per_segmnt: 4", &t);
  EXPECT_EQ(e.file(), "mutated.yaml");
  EXPECT_EQ(e.line(), line_of(t, "beam_elements_per_segmnt"));
  EXPECT_EQ(e.field(), "mesh.beam_elements_per_segmnt");
  EXPECT_NE(std::string(e.what()).find("expected one of"), std::string::npos) << e.what();
}

TEST(FieldReader, DuplicateTopLevelNameIsRefusedAtTheSecondOne) {
  std::string t;
  const InputError e = load_error("name: stewart_6sps\n", "name: stewart_6sps\nname: other\n", &t);
  EXPECT_EQ(e.field(), "name");
  EXPECT_EQ(e.line(), line_of(t, "name: other"));
}

TEST(FieldReader, DenormalNumberIsRefused) {
  std::string t;
  const InputError e = load_error("E: 210", "E: 1e-310", &t);
  EXPECT_TRUE(has(e, "denormal")) << e.what();
}

TEST(FieldReader, NonStringMapKeyIsAnInputErrorNotABadConversion) {
  std::string t;
  const InputError e = load_error("E: 210", "[1, 2]: 3, E: 210", &t);
  EXPECT_TRUE(has(e, "expected a string key, found a list")) << e.what();
}
