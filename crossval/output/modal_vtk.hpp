#pragma once
/// \file
/// Mode-shape outputs (docs/outputs.md, "ParaView", modes): per FE model `modes_<model>_<i>.vtu`
/// (point array `displacement` = the mode shape scaled to a largest translation of 5% of the
/// model size, `rotation` likewise) and `modes_<model>.pvd` whose time values are the natural
/// frequencies [Hz], so ParaView's Animate Modes filter plays them.
#include <string>

#include "crossval/results.hpp"

namespace stiffx::crossval {

/// Writes the mode-shape files of `pose` (nothing without pose.modal) into `dir`. Returns the
/// number of files written. \throws Error on write failure.
int write_mode_shape_outputs(const PoseRun& pose, const std::string& dir);

}  // namespace stiffx::crossval
