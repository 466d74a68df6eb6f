#pragma once
/// \file
/// Mode-shape outputs (docs/outputs.md, "ParaView", modes): per FE model `modes_<model>_<i>.vtu`
/// (point array `displacement` = the mode shape scaled to a largest translation of 5% of the
/// model size, `rotation` likewise; the arrays, parts and platform cells of the load-case files;
/// FieldData `mode`, `frequency_hz`, `mode_scale`, `platform_twist` and vtu_identity) and
/// `modes_<model>.pvd` whose time values are the mode numbers 1, 2, … (degenerate modes share a
/// frequency, not a time step), each block named `mode <i> — <f> Hz`.
#include <string>

#include "crossval/results.hpp"

namespace stiffx::crossval {

/// The .pvd block name of mode `mode_number` (1-based): "mode 3 — 41.2 Hz" (4 significant
/// digits; the exact frequency is the file's FieldData `frequency_hz`).
std::string mode_block_name(int mode_number, double frequency_hz);

/// Writes the mode-shape files of `pose` (nothing without pose.modal) into `dir`. Returns the
/// number of files written. \throws Error on write failure.
int write_mode_shape_outputs(const PoseRun& pose, const std::string& dir);

}  // namespace stiffx::crossval
