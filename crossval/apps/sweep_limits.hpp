#pragma once
/// \file
/// `stiffx sweep`'s resource checks before the first point: the memory and output
/// size of each sweep (output/sweep_size) and the solid model's estimated memory at every point
/// (estimate_solid_resources, as `stiffx run` refuses a solid model), against `--max-memory`,
/// `--max-output` and the free space of the output directory.
#include <optional>
#include <string>
#include <vector>

#include "crossval/case.hpp"
#include "crossval/stages/sweep.hpp"

namespace stiffx::crossval {

/// The default `--max-output` [GB]. A browser does not open a report.html of a few hundred MB
/// (a 500 × 500 map's is about 250 MB) and a main-job sweep writes a few MB: a bigger map is
/// meant to be asked for (`--max-output`) or split into shards, which write sweep.json only.
inline constexpr double kDefaultMaxOutputGb = 1.0;

/// The sweeps of `c` that `opt` would run, checked together: each sweep's estimated peak memory
/// (with the largest solid model of its points, when the solid model is asked for) against
/// `max_memory` [bytes], and their output bytes together against `max_output` [bytes] and the
/// free space of `out_dir`. \return why they are refused (with the estimates), if they are.
std::optional<std::string> check_sweep_resources(const Case& c,
                                                 const std::vector<const SweepSpec*>& sweeps,
                                                 const SweepOptions& opt, double max_memory,
                                                 double max_output, const std::string& out_dir);

}  // namespace stiffx::crossval
