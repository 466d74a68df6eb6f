#pragma once
/// \file
/// The Markdown page of a cross-case comparison (`compare:` block): <out>/<name>.md.
#include <string>

#include "crossval/results.hpp"

namespace stiffx::crossval {

/// The comparison as a Markdown page: per model and dof, both deflections, their ratio, the
/// expected relation and whether it holds.
std::string comparison_markdown(const ComparisonResult& r);

}  // namespace stiffx::crossval
