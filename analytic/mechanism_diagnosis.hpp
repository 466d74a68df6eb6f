#pragma once
/// \file
/// The mechanism check of the screw model: the platform is held only if the transmitted
/// wrenches of all limbs span R⁶. Otherwise some platform twist t is reciprocal to all of them,
/// every limb follows it with its passive joints (t = T q), and the joints with non-zero rate q
/// are the ones the free motion uses: the diagnosis names t and those joints.
#include <vector>

#include "analytic/elastic_limb.hpp"
#include "analytic/limb_wrench_basis.hpp"

namespace stiffx::analytic {

/// Throws SingularStiffness when the wrench bases of the limbs do not span R⁶ (rank test with
/// moments scaled by the largest ElasticLimb::length, relative threshold 1e-9). The message is
/// "mechanism: the platform can move along the twist (v; ω) = (…) about the reference point
/// without straining any link; joints that move: 'a' 'b' …".
/// \param limbs  the limbs; \param bases their wrench bases (same order, same reference point)
/// Throws InputError if no limb has a length > 0 or the counts differ.
void check_not_mechanism(const std::vector<ElasticLimb>& limbs,
                         const std::vector<LimbWrenchBasis>& bases);

}  // namespace stiffx::analytic
