#pragma once
/// \file
/// A sweep's sweep.vts (docs/outputs.md, "Sweeps"): the map as a VTK XML structured grid for
/// ParaView.
#include <string>

#include "crossval/sweep_results.hpp"

namespace stiffx::crossval {

/// sweep.vts: the map as a VTK XML structured grid (axis values as x, y in case-file units),
/// one point-data array per model and column, and the deviation arrays.
std::string sweep_vts(const SweepRun& r);

}  // namespace stiffx::crossval
