#pragma once
/// \file
/// The content of a case report, written once as a Document and rendered by the Markdown and
/// HTML writers. It opens with the case and the first pose in full (paper table, K_ii vs 1/C_ii,
/// deflections, K and C of every model and their deviations, eigen-stiffnesses, solid mesh
/// convergence, attribution, checks); every further pose gets a section of its own with the
/// per-pose parts (docs/outputs.md, "The report").
#include "crossval/output/document.hpp"
#include "crossval/results.hpp"

namespace stiffx::crossval {

/// The report of a run.
Document case_report(const CaseRun& run);

}  // namespace stiffx::crossval
