#pragma once
/// \file
/// The Markdown page of a cross-case comparison (`compare:` block): <out>/<name>.md, and the
/// verdict of its rows.
#include <string>

#include "crossval/output/check_text.hpp"
#include "crossval/results.hpp"

namespace stiffx::crossval {

/// The comparison as a Markdown page: per model and dof, both deflections, their ratio, the
/// expected relation and whether it holds.
std::string comparison_markdown(const ComparisonResult& r);

/// A row's verdict: "PASS", "KNOWN" (a declared contradiction that still holds), "FAIL", "FAIL:
/// the known contradiction vanished", or "—" (no relation declared for the dof).
std::string comparison_verdict(const ComparisonRow& row);

/// The judged rows counted as checks: PASS, KNOWN, FAIL (docs/outputs.md, "Comparisons").
CheckTally comparison_tally(const ComparisonResult& r);

}  // namespace stiffx::crossval
