#pragma once
/// \file
/// The per-point maps that the sweep writers draw and write (docs/outputs.md, "Sweeps"): a column
/// of one model over the points, the relative deviation of two models, the model pairs compared
/// and the columns plotted.
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "crossval/sweep_results.hpp"

namespace stiffx::crossval {

/// The deviation maps drawn and written, as (model, reference) pairs of requested models: the
/// beam FE against the exact model and against the paper's method, and the condensed solid
/// against the full solid (its accuracy) and against the beam FE (what the solid adds).
std::vector<std::pair<ModelKind, ModelKind>> deviation_pairs(const SweepRun& r);

/// Index of the sweep_columns() entry `name` (sweep_columns().size() if there is none).
std::size_t column_index(const std::string& name);

/// The per-point values of column `col` of model m, by point index (NaN where missing).
std::vector<double> column_map(const SweepRun& r, ModelKind m, std::size_t col);

/// (a − ref) / |ref| per point (NaN where either is missing or ref is 0).
std::vector<double> deviation_map(const std::vector<double>& a, const std::vector<double>& ref);

/// The columns drawn: the paper's diagonal stiffnesses and the eigenvalue extremes; the
/// deflections too when the sweep has a load; the indices along a path.
std::vector<std::string> plotted_columns(const SweepRun& r);

}  // namespace stiffx::crossval
