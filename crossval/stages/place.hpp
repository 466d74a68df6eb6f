#pragma once
/// \file
/// Stage "place" of a case run (docs/architecture.md, "Data flow"): solve one pose of the case
/// and set up its PoseRun with the applied wrench.
#include "crossval/results.hpp"

namespace stiffx::crossval {

/// Solves pose `pose_index` of `c` and returns a PoseRun holding the placement, the applied wrench
/// about the reference point (the case wrench plus platform gravity), and one not-yet-computed
/// ModelResult per model kind.
/// \throws InputError for a pose that cannot be solved (crossval/pose.hpp).
PoseRun place_pose(const Case& c, int pose_index, const RunOptions& opt);

/// As above for a pose that is not one of Case::poses (a sweep point): `index` is stored in
/// PoseRun::index as given. \throws InputError for a pose that cannot be solved.
PoseRun place_pose(const Case& c, const PoseSpec& spec, int index, const RunOptions& opt);

/// The applied wrench (f; m) [N, N·m] about the placed reference point, base frame: the case
/// wrench plus the platform's weight at its centre of mass.
Wrench applied_wrench(const Case& c, const Placement& pl);

}  // namespace stiffx::crossval
