#pragma once
/// \file
/// Adapter from a placed case to a paper's own hand-derived stiffness model in analytic/ (the
/// model the paper compares with its FEA). The paper method takes its inputs from the same case
/// description as every other model: moduli, section, platform and base radii, and the pose.
#include <string>

#include "crossval/pose.hpp"

namespace stiffx::crossval {

/// A paper method's result at one pose: K about the reference point, base frame, SI.
struct PaperMethodResult {
  Mat6 K = Mat6::Zero();
  std::string description;  ///< which equations, which inputs
};

/// Builds and evaluates the case's paper method (Case::analytic.paper_method) at the placement.
/// \throws InputError when the case does not fit the paper's mechanism (e.g. Zhang 2018 needs 3
/// or 4 limbs on circles about the reference point, one section and one material).
PaperMethodResult build_paper_method(const Case& c, const Placement& pl);

}  // namespace stiffx::crossval
