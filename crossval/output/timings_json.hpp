#pragma once
/// \file
/// timings.json: the wall times of a case run (docs/outputs.md, "timings.json"). They live apart
/// from results.json so that results.json is byte-identical across runs and thread counts.
#include <nlohmann/json.hpp>

#include "crossval/results.hpp"

namespace stiffx::crossval {

/// {case, seconds, poses: [{pose, models: {kind: seconds}, convergence_levels: [seconds]}],
///  variants: [{name, seconds, models}]}; seconds are wall times [s].
nlohmann::json timings_json(const CaseRun& run);

}  // namespace stiffx::crossval
