#pragma once
/// \file
/// The loaded state in results.json (docs/outputs.md, "results.json", `loaded`): per pose of a
/// case with `loaded:`, the preload, and per model (analytic, beam) K_t, K_t − K, its symmetric
/// and antisymmetric parts, the limb forces, the buckling load factors and the Euler margins.
#include <nlohmann/json.hpp>

#include "crossval/loaded_results.hpp"

namespace stiffx::crossval {

/// The `loaded` object of a pose.
nlohmann::json loaded_json(const PoseLoaded& l);

}  // namespace stiffx::crossval
