#pragma once
/// \file
/// The compliance of an elastic limb on its transmitted wrench system: for a basis W (6 × m) of
/// wrenches applied to the platform about the reference point, the m × m quadratic form Wᵀ C W
/// of the limb's complementary energy — axial, shear, torsion and bending energy of every link
/// segment plus the springs of its joints and actuators. The limb's stiffness on the platform is
/// then W (Wᵀ C W)⁻¹ Wᵀ (screw_model.hpp).
///
/// With a diagonal Wᵀ C W this is the papers' K = Jᵀ k J (actuation EA/l, constraint force
/// 3EI/l³, constraint couple GJ/l or EI/l, Zhang 2018 eqs 18–21); here the off-diagonal energy
/// couplings are kept, which makes the model exact for a rigid platform and elastic straight
/// links.
#include "analytic/elastic_limb.hpp"
#include "core/types.hpp"

namespace stiffx::analytic {

/// Wᵀ C W (m × m, symmetric, in the units of the wrench basis: 1/N · m^k per entry) of `limb`.
/// \param W         6 × m wrenches (f; m) [N, N·m] applied to the platform, about `reference`,
///                  base frame; a segment or joint between the base and the platform carries
///                  each of them whole (a serial limb)
/// \param reference the platform reference point, base frame [m]
/// Segment energies are integrated by Simpson's rule, exact since the section forces are linear
/// along a segment under end loads. Joint components with actuator_stiffness > 0 or a spring > 0
/// (not free) contribute their compliance; free and rigid components contribute nothing.
MatX limb_compliance(const ElasticLimb& limb, const MatX& W, const Vec3& reference);

}  // namespace stiffx::analytic
