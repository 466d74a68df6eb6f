#pragma once
/// \file
/// The writers of a sweep (docs/outputs.md, "Sweeps"): sweep.csv and sweep.json (every index of
/// every model at every point), report.html (SVG heatmaps of a grid, line plots of a 1-D sweep,
/// each model's map and the deviation maps beam FE against the exact model and against the
/// paper's method, the sweep checks), sweep.vts (a VTK structured grid of the map for ParaView),
/// and part.json, the partial result of one shard that `stiffx sweep --merge` reads back.
#include <string>
#include <vector>

#include "crossval/sweep_results.hpp"

namespace stiffx::crossval {

/// sweep.csv: one row per point; the axis values (case-file units), the solved coordinates (SI),
/// the pose status, then per requested model its status and every sweep_columns() value.
std::string sweep_csv(const SweepRun& r);

/// sweep.json: the sweep, its axes, every point with each model's K, C, status and indices, the
/// integrals and the checks. Doubles are written so that they read back bit for bit; NaN is
/// null. Holds no timings, so a merged sweep's file equals the unsharded one's.
std::string sweep_json(const SweepRun& r);

/// Reads a shard's (or a whole sweep's) sweep.json back into a SweepRun of case `c`.
/// \throws InputError when the file is not a sweep of this case.
SweepRun read_sweep_json(const std::string& text, const Case& c, const std::string& file);

/// The case file a sweep.json was written from (to load it before read_sweep_json), and in
/// `defined_sweeps` (if given) the sweeps declared on its command line (`--define`), if any.
std::string sweep_json_case_file(const std::string& text, const std::string& file,
                                 std::vector<std::string>* defined_sweeps = nullptr);

/// profile.csv (design × trajectory sweeps, SweepSpec::has_profile): one row per design value
/// and requested model with the path averages ASI, CSI, TLSI, TASI, KSI over its trajectory
/// (Gu 2020 Figs 11–13), then one row per model with their RVR [%] (eq 43).
std::string sweep_profile_csv(const SweepRun& r);

/// report.html: the maps as inline SVG, the integrals and the checks.
std::string sweep_html(const SweepRun& r);

/// sweep.vts: the map as a VTK XML structured grid (axis values as x, y in case-file units),
/// one point-data array per model and column, and the deviation arrays.
std::string sweep_vts(const SweepRun& r);

/// Writes the outputs into `<out_dir>/<case>_sweep_<name>` (or, for a shard,
/// `<case>_sweep_<name>_part<i>of<N>` with sweep.json only), staged and swapped in whole.
/// \return the directory written.
std::string write_sweep_outputs(const SweepRun& r, const std::string& out_dir);

}  // namespace stiffx::crossval
