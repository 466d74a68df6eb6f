#pragma once
/// \file
/// The exact screw-theory stiffness of a parallel manipulator with a rigid platform and elastic
/// straight limbs (the model every case's `analytic: {model: generic}` uses). Each limb's
/// transmitted wrench system W is the reciprocal complement of its passive joint twists
/// (limb_wrench_basis.hpp), its compliance on that system Wᵀ C W comes from the link segments'
/// axial, shear, torsion and bending energies and the joint springs and actuators
/// (limb_compliance.hpp), and
///
///   K = Σ_limbs W (Wᵀ C W)⁻¹ Wᵀ = Jᵀ k J
///
/// with the eigen-rows of each limb (limb_eigen_rows.hpp; the overall-Jacobian form of Zhang 2018
/// eq 25, Song 2020 eq 20, Gu 2020 eq 33). K does not depend on the basis chosen for each W.
/// A platform whose limbs' wrenches do not span R⁶ is a mechanism (mechanism_diagnosis.hpp).
///
/// Model and data in the Pinocchio manner: ScrewModel is plain input built once per pose,
/// compute_screw_model returns everything it derives.
#include <vector>

#include "analytic/elastic_limb.hpp"
#include "analytic/limb_wrench_basis.hpp"
#include "analytic/overall_jacobian.hpp"
#include "core/types.hpp"

namespace stiffx::analytic {

/// A mechanism at one pose for the screw model.
struct ScrewModel {
  std::vector<ElasticLimb> limbs;       ///< every limb, base frame
  Vec3 reference_point = Vec3::Zero();  ///< platform reference point, base frame [m]
  /// Relative singular-value threshold of the limbs' twist-system ranks (reciprocal_wrenches).
  double rel_tol = 1e-10;
};

/// What compute_screw_model derives.
struct ScrewModelData {
  /// Eigen-rows of every limb in limb order, about the reference point, base frame.
  OverallJacobian jacobian;
  /// 6×6 stiffness about the reference point, base frame: twist (v; ω) [m, rad] → wrench
  /// (f; m) [N, N·m].
  Mat6 K = Mat6::Zero();
  std::vector<LimbWrenchBasis> limbs;  ///< per limb: twists and transmitted wrench basis
};

/// Computes the screw model: wrench bases, compliances, eigen-rows and K = Jᵀ k J.
/// Throws SolverError when a limb's twist rank is ambiguous (near-singular pose) or its
/// compliance on its wrench system is not positive, and SingularStiffness when the platform is
/// a mechanism (naming the free twist and the joints that move).
ScrewModelData compute_screw_model(const ScrewModel& model);

}  // namespace stiffx::analytic
