#pragma once
/// \file
/// The a-priori size of a sweep: the memory the process holds and the bytes the
/// sweep writers write (output/sweep_outputs), estimated from the sweep's point count, axes and
/// models before any point is evaluated, so that `stiffx sweep` refuses a sweep beyond
/// `--max-memory` or `--max-output` up front instead of meshing or writing until it fails. An
/// upper bound: every number at its longest text and every container at its largest growth
/// (the basis of each term is in sweep_size.cpp); tests/crossval/sweep_limits_test.cpp checks
/// that it bounds the real files and peak memory of a small sweep.
#include <array>
#include <string>

#include "crossval/model_kind.hpp"
#include "crossval/sweep_spec.hpp"

namespace stiffx::crossval {

/// Estimated size of one sweep run (this shard's points).
struct SweepSize {
  int n_points = 0;         ///< points this run evaluates (this shard's)
  double memory_bytes = 0;  ///< peak resident memory of the process, the solid model excluded
  double output_bytes = 0;  ///< bytes of the files written (sweep.json, .csv, .vts, .html, ...)
  double html_bytes = 0;    ///< of which report.html
  /// "N points, memory M GB, output O MB (report.html H MB)" for messages.
  std::string describe() const;
};

/// The size of sweep `s` with the requested `models`, for shard `shard` of `n_shards` (a shard
/// writes sweep.json only), on `n_threads` worker threads (0: one per core).
SweepSize estimate_sweep_size(const SweepSpec& s, const std::array<bool, kModelKindCount>& models,
                              int shard, int n_shards, int n_threads);

}  // namespace stiffx::crossval
