#pragma once
/// \file
/// The modal part of results.json (docs/outputs.md, "results.json", modes): per model
/// `models.<m>.modes` and `models.<m>.modal` (status, total mass, MAC with the analytic modes).
#include <nlohmann/json.hpp>

#include "crossval/results.hpp"

namespace stiffx::crossval {

/// Adds `modes` and `modal` to every model object of `models` (a pose's "models" object).
void add_modal_json(const PoseModal& modal, nlohmann::json& models);

}  // namespace stiffx::crossval
