#pragma once
/// \file
/// The JSON of a cross-case comparison (`compare:` block): <out>/<name>.json (docs/outputs.md,
/// "Comparisons").
#include <nlohmann/json.hpp>

#include "crossval/results.hpp"

namespace stiffx::crossval {

/// The `format` of a comparison's JSON.
inline constexpr const char* kComparisonFormat = "stiffx-comparison-1";

/// The comparison: format, name, title, claim, the two cases with their pose and load, one row
/// per model and dof (deflections a and b [m, rad], ratio, expected relation, judged, agrees,
/// known with its why, verdict), the tally and `passed` (no FAIL).
nlohmann::json comparison_json(const ComparisonResult& r);

}  // namespace stiffx::crossval
