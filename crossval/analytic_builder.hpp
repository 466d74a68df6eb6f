#pragma once
/// \file
/// The analytic (screw-theory) model of a placed case: an adapter from crossval's placement and
/// the case's sections and materials to analytic's exact screw model (analytic/screw_model.hpp),
/// which owns the mechanics: each limb's transmitted wrench system is the reciprocal complement
/// of its passive joint twists, its compliance on that system comes from the link segments
/// (axial, shear, bending, torsion energies), joint springs and actuators, and
/// K = Σ_limbs W (Wᵀ C W)⁻¹ Wᵀ = Jᵀ k J with the eigen-rows of each limb (the overall-Jacobian
/// form of Zhang 2018 eq 25, Song 2020 eq 20, Gu 2020 eq 33).
///
/// With a diagonal Wᵀ C W this is exactly the papers' K = Jᵀ k J (actuation EA/l, constraint
/// force 3EI/l³, constraint couple GJ/l or EI/l, Zhang 2018 eqs 18–21). The generic model keeps
/// the off-diagonal energy couplings the papers drop, so it is exact for rigid platforms and
/// elastic straight links: it must equal the beam FE model with the same assumptions.
#include <vector>

#include "analytic/elastic_limb.hpp"
#include "analytic/overall_jacobian.hpp"
#include "crossval/built_models.hpp"
#include "crossval/pose.hpp"

namespace stiffx::crossval {

/// Switches of the analytic model.
struct AnalyticOptions {
  bool shear = false;         ///< include Timoshenko shear energy of the links (papers: no)
  bool joint_springs = true;  ///< include finite joint stiffnesses (guideways, bearings)
};

/// The screw model's description of one placed limb: joints (frame, free components, actuator,
/// springs if `opt.joint_springs`) and segments (compliances per unit length from the case's
/// section and material, shear only if `opt.shear`), all at the pose in the base frame.
analytic::ElasticLimb elastic_limb(const Case& c, const PlacedLimb& l,
                                   const AnalyticOptions& opt = {});

/// Builds the analytic model of a placed case (analytic::compute_screw_model on its limbs).
/// \param c   the case (sections, materials)
/// \param pl  the mechanism placed at a pose
/// \throws SolverError near a singular pose (ambiguous twist rank), SingularStiffness for a
///         mechanism (naming the free twist and the joints that move)
AnalyticResult build_analytic(const Case& c, const Placement& pl, const AnalyticOptions& opt = {});

}  // namespace stiffx::crossval
