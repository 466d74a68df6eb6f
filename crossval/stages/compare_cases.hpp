#pragma once
/// \file
/// Stage "compare", across cases: a `compare:` block of one case (ComparisonSpec) evaluated
/// against another case of the same invocation. Declared in the case file, never matched by
/// name in code.
#include <string>
#include <vector>

#include "crossval/results.hpp"

namespace stiffx::crossval {

/// Compares the first poses of `a` (the case that declares `spec`) and `b` (the case its `with`
/// names) by every model available in both.
ComparisonResult compare_cases(const ComparisonSpec& spec, const CaseRun& a, const CaseRun& b);

}  // namespace stiffx::crossval
