#pragma once
/// \file
/// The Markdown writer: report.md of a run.
#include <string>

#include "crossval/output/document.hpp"
#include "crossval/results.hpp"

namespace stiffx::crossval {

/// Renders a document as Markdown (SVG figures are omitted).
std::string render_markdown(const Document& d);

/// report.md of a run: render_markdown(case_report(run)).
std::string report_markdown(const CaseRun& run);

}  // namespace stiffx::crossval
