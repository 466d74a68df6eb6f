#pragma once
/// \file
/// results.json, the machine-readable contract of a run (docs/outputs.md).
#include <nlohmann/json.hpp>

#include "crossval/results.hpp"

namespace stiffx::crossval {

/// The `format` of results.json: bumped whenever a field changes meaning or moves, so a reader
/// can refuse a file it does not know (docs/outputs.md, "results.json").
inline constexpr const char* kResultsFormat = "stiffx-results-1";

/// The results.json document of a run. Top level: `format` (kResultsFormat), `stiffx_version`
/// and `stiffx_commit` (the build that wrote it), the case, then the first pose's fields
/// (pose, reference_point, load, models.<name>.K/.C (6×6, SI, [x y z θx θy θz], base frame,
/// about reference_point), attribution, solid_convergence), every check of every pose (each with
/// its pose), the paper values, `poses[]` with one object per pose carrying the same
/// per-pose fields, and `variants[]` (name, description and the per-pose fields of each what-if
/// variant at the first pose).
nlohmann::json results_json(const CaseRun& run);

/// The per-pose object of results.json `poses[]` (pose, reference_point, load, models, checks,
/// attribution).
nlohmann::json pose_json(const PoseRun& pose);

}  // namespace stiffx::crossval
