#pragma once
/// \file
/// The CSV files of a sweep (docs/outputs.md, "Sweeps"): sweep.csv and profile.csv.
#include <string>

#include "crossval/sweep_results.hpp"

namespace stiffx::crossval {

/// sweep.csv: one row per point; the axis values (case-file units), the solved coordinates (SI),
/// the pose status, then per requested model its status and every sweep_columns() value.
std::string sweep_csv(const SweepRun& r);

/// profile.csv (design × trajectory sweeps, SweepSpec::has_profile): one row per design value
/// and requested model with the path averages ASI, CSI, TLSI, TASI, KSI over its trajectory
/// (Gu 2020 Figs 11–13), then one row per model with their RVR [%] (eq 43).
std::string sweep_profile_csv(const SweepRun& r);

}  // namespace stiffx::crossval
