#pragma once
/// \file
/// Inline SVG figures of the HTML report (no scripts, no network): the mechanism at the pose,
/// K_ii against 1/C_ii, and the solid mesh convergence.
#include <string>

#include "crossval/results.hpp"

namespace stiffx::crossval {

/// The mechanism at the pose, two orthographic projections (front x–z, side y–z); joints as
/// circles with their names as tooltips, the reference point in black.
std::string mechanism_svg(const PoseRun& pose);

/// Log-scale grouped bar chart of K_ii and 1/C_ii per available model ("" when none).
std::string kii_svg(const PoseRun& pose);

/// K_ii / K_ii(finest level) against h_eff, one polyline per dof ("" below 2 levels).
std::string convergence_svg(const ConvergenceStudy& study);

}  // namespace stiffx::crossval
