#pragma once
/// \file
/// The HTML writer: a self-contained report.html (inline CSS and SVG, no scripts, no network).
#include <string>

#include "crossval/output/document.hpp"
#include "crossval/results.hpp"

namespace stiffx::crossval {

/// Renders a document as one self-contained HTML page.
std::string render_html(const Document& d);

/// report.html of a run: render_html(case_report(run)).
std::string report_html(const CaseRun& run);

}  // namespace stiffx::crossval
