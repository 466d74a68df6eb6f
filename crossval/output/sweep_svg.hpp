#pragma once
/// \file
/// Inline SVG figures of a sweep's report.html (no scripts, no network): heatmaps of a 2-axis grid
/// and line plots of a 1-axis sweep.
#include <string>
#include <utility>
#include <vector>

#include "crossval/sweep_spec.hpp"

namespace stiffx::crossval {

/// A heatmap of values on a 2-axis grid (value per point index, row-major with the second axis
/// fastest; NaN grey): sequential colours, or diverging about 0 when `diverging`.
std::string heatmap_svg(const SweepSpec& s, const std::vector<double>& v, const std::string& title,
                        bool diverging);

/// Line plot of one column over a 1-axis sweep, one polyline per named series.
std::string line_svg(const SweepSpec& s,
                     const std::vector<std::pair<std::string, std::vector<double>>>& series,
                     const std::string& title);

}  // namespace stiffx::crossval
