#pragma once
/// \file
/// A sweep's report.html (docs/outputs.md, "Sweeps"): the summary, the checks of the paper's
/// claims, the workspace integrals, the path profile, each model's map and the deviation maps
/// (inline SVG, crossval/output/sweep_svg), and the points that need a look.
#include <string>

#include "crossval/sweep_results.hpp"

namespace stiffx::crossval {

/// report.html: the maps as inline SVG, the integrals and the checks.
std::string sweep_html(const SweepRun& r);

}  // namespace stiffx::crossval
