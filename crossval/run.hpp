#pragma once
/// \file
/// One case, end to end and without I/O, as a short pipeline of named stages
/// (docs/architecture.md, "Data flow"): for every pose, place → build and solve each model →
/// compare (attribution, convergence, checks). Writing is crossval/output/'s job.
#include "crossval/results.hpp"

namespace stiffx::crossval {

/// Runs one case at every pose of Case::poses. The solid-model studies (mesh convergence, the
/// RBE2/RBE3 coupling row) run at the first pose only; the beam attribution at every pose. Each
/// what-if variant of the case is run the same way (models only) into CaseRun::variants.
/// \throws InputError for pose problems, SingularStiffness for a mechanism.
CaseRun run_case(const Case& c, const RunOptions& opt = {});

}  // namespace stiffx::crossval
