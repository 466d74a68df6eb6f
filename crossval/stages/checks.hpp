#pragma once
/// \file
/// Stage "compare", part checks: every check of the case that belongs to this pose, evaluated
/// against its reference (another model, a paper value or a number).
#include "crossval/results.hpp"

namespace stiffx::crossval {

/// Evaluates the checks whose `pose` is pose.index into pose.checks. A check whose model (or
/// reference model) is unavailable is recorded as not evaluated, which counts as failed.
void evaluate_checks(const Case& c, PoseRun& pose);

}  // namespace stiffx::crossval
