#pragma once
/// \file
/// Stage "compare", part mesh convergence: the solid model re-meshed at coarser levels, and
/// Richardson / GCI per dof of K_ii (crossval/convergence.hpp).
#include "crossval/results.hpp"

namespace stiffx::crossval {

/// Runs opt.convergence_levels (≥ 3) levels ending at the pose's own solid mesh (reused) and
/// fills pose.convergence. A failure leaves the solid result standing and says why in the note;
/// fewer than 3 levels records "not run".
void compute_convergence_study(const Case& c, const RunOptions& opt, PoseRun& pose);

}  // namespace stiffx::crossval
