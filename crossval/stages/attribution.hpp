#pragma once
/// \file
/// Stage "compare", part attribution: which compliance source explains how much of the gap
/// between the analytic and the FE models. One source is switched off at a time and the FE model
/// re-solved; the rows go to pose.attribution.
#include "crossval/results.hpp"

namespace stiffx::crossval {

/// Beam rows: link shear off, joint compliance off (n/a without finite joint stiffness), and the
/// platform-flexibility what-if (a beam-spider platform where the case gives one). Needs the
/// pose's beam model.
void compute_beam_attribution(const Case& c, const RunOptions& opt, PoseRun& pose);

/// Solid row: RBE2 against RBE3 end faces on one mesh, the run's level coarsened once by the
/// convergence ratio (its RBE2 solve is taken from the convergence study when that ran). Needs
/// the pose's solid model; a failure is recorded in the row's note.
void compute_coupling_attribution(const Case& c, const RunOptions& opt, PoseRun& pose);

}  // namespace stiffx::crossval
