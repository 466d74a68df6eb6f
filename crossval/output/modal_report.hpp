#pragma once
/// \file
/// The report's modal section (docs/outputs.md, "report", natural modes): the platform modes of
/// the three models paired by MAC with their deviations from the rigid-platform estimate, every FE
/// mode (platform or limb, by kinetic-energy share), the MAC matrix and the effective-mass bars.
#include "crossval/output/document.hpp"
#include "crossval/results.hpp"

namespace stiffx::crossval {

/// Appends the modal section of a pose (nothing when pose.modal is empty).
void modal_section(Document& d, const PoseRun& pose, int level);

/// The effective-mass bars: per mode of `m`, the six effective masses as fractions of the
/// model's rigid-body mass in that direction (SVG).
std::string effective_mass_svg(const ModelModes& m, const Mat6& platform_mass);

}  // namespace stiffx::crossval
