#pragma once
// Test helper shared by the loader tests: a case file with one text edit, and the InputError its
// load must throw.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "core/errors.hpp"
#include "crossval/case.hpp"

namespace stiffx::crossval::test_support {

/// Loads case `file` with the first `from` replaced by `to` (the text in *mutated, if given) and
/// returns the InputError it throws; a test failure when it loads.
inline InputError mutated_case_error(const std::string& file, const std::string& from,
                                     const std::string& to, std::string* mutated = nullptr) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string t = ss.str();
  const auto pos = t.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  if (pos != std::string::npos) t.replace(pos, from.size(), to);
  if (mutated) *mutated = t;
  try {
    load_case_from_string(t, "mutated.yaml");
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError for " << to;
  return InputError("none");
}

}  // namespace stiffx::crossval::test_support
