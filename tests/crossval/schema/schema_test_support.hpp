#pragma once
/// \file
/// What the schema block tests share: the Stewart case file, the line of a text in it, and the
/// InputError of a case with one text replaced (tests/crossval/case_mutation.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "core/errors.hpp"
#include "tests/crossval/case_mutation.hpp"

namespace stiffx::test {

inline const std::string kStewartCase = std::string(STIFFX_SOURCE_DIR) + "/cases/stewart_6sps.yaml";

/// 1-based line of the first occurrence of `needle` in `text`.
inline int line_of(const std::string& text, const std::string& needle) {
  const auto pos = text.find(needle);
  EXPECT_NE(pos, std::string::npos) << needle;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + pos, '\n'));
}

/// The InputError of the case `file` (Stewart by default) with `from` replaced by `to` (the text
/// in *mutated).
inline InputError load_error(const std::string& from, const std::string& to, std::string* mutated,
                             const std::string& file = kStewartCase) {
  return crossval::test_support::mutated_case_error(file, from, to, mutated);
}

/// Whether the error's message contains `s`.
inline bool has(const InputError& e, const std::string& s) {
  return std::string(e.what()).find(s) != std::string::npos;
}

}  // namespace stiffx::test
