#pragma once
/// \file
/// The report's "Loaded state" section (docs/outputs.md, "report"; issue #19): the preload, the
/// limb forces per model, K_t − K per model entry by entry with the beam-vs-analytic deviation of
/// the change, the symmetric and antisymmetric parts of K_t, the beam model's buckling load
/// factors with the limb and segment that buckles, and the analytic Euler margins.
#include "crossval/output/document.hpp"
#include "crossval/results.hpp"

namespace stiffx::crossval {

/// Appends the loaded-state section of a pose (nothing when pose.loaded is empty).
void loaded_section(Document& d, const PoseRun& pose, int level);

}  // namespace stiffx::crossval
