#pragma once
/// \file
/// The writers of a sweep, one file per format (docs/outputs.md, "Sweeps"): sweep.csv and
/// profile.csv (output/sweep_csv), sweep.json (output/sweep_json; also a shard's partial result
/// that `stiffx sweep --merge` reads back through crossval/sweep_part), report.html
/// (output/sweep_html, its figures in output/sweep_svg), sweep.vts (output/sweep_vts). This file
/// writes them together into the sweep's output folder.
#include <string>

#include "crossval/sweep_results.hpp"

namespace stiffx::crossval {

/// Writes the outputs into `<out_dir>/<case>_sweep_<name>` (or, for a shard,
/// `<case>_sweep_<name>_part<i>of<N>` with sweep.json only), staged and swapped in whole.
/// \return the directory written.
std::string write_sweep_outputs(const SweepRun& r, const std::string& out_dir);

}  // namespace stiffx::crossval
