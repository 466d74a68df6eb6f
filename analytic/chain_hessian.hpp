#pragma once
/// \file
/// The loaded mode of one limb as a serial chain (the virtual-joint method's loaded mode,
/// Pashkevich, Klimchik & Chablat, "Enhanced stiffness modeling of manipulators with passive
/// joints", Mech. Mach. Theory 46 (2011) 662–679): the general-limb route of
/// loaded_stiffness.hpp.
///
/// The limb's joint components, from the base to the platform, are the chain's coordinates q:
/// free components are passive (no stiffness), actuated components with a stiffness and finite
/// springs are elastic (stiffness k_c); rigid components are locked and are not coordinates.
/// Inside one joint the components are taken in the order tx ty tz rx ry rz, base side first
/// (it matters under load: a universal joint's second axis turns with its first). Links are
/// rigid here: their compliance is in the screw model's K, and the beam-column effect inside a
/// link is not part of this model.
///
/// With the unit twists ξ_c (v; ω) about the platform reference point P (base frame) and the
/// wrench w the limb carries (about P), the joint forces are τ_c = ξ_cᵀ w. A coordinate q_k
/// carries every later coordinate's axis with it, ∂ξ_c/∂q_k = ad(ξ_k) ξ_c for k < c
/// (ad(v; ω) = [[ω]× [v]×; 0 [ω]×]), so at a fixed w the joint forces change by H δq with the
/// Hessian term H_ck = (ad(ξ_k) ξ_c)ᵀ w (k < c, else 0). The chain's equilibrium linearised at
/// the pose,
///
///   J δq = δx,   Jᵀ δw_O + H δq = diag(k) δq   (passive rows: k = 0),
///
/// gives the wrench change δw_O about the point O fixed where P is now; about the moving P it is
/// δw = δw_O + (0; f × δp). Its load-induced part (the limb's δw/δx with w minus the same
/// without) is the limb's geometric stiffness: the derivative of its wrench system at fixed
/// joint forces (intensities).
#include <string>
#include <vector>

#include "analytic/elastic_limb.hpp"
#include "core/types.hpp"

namespace stiffx::analytic {

/// A limb's chain coordinates at the pose.
struct LimbChain {
  MatX twists;                    ///< 6 × n unit twists (v; ω) about the reference point
  std::vector<double> stiffness;  ///< per coordinate: 0 passive, > 0 elastic [N/m or N·m/rad]
  std::vector<int> joint;         ///< joint index of each coordinate
  std::vector<int> component;     ///< joint-frame component 0–5 of each coordinate
};

/// The chain coordinates of `limb` about `reference` (base frame, m).
LimbChain limb_chain(const ElasticLimb& limb, const Vec3& reference);

/// H (n × n): H_ck = (ad(ξ_k) ξ_c)ᵀ w for k < c, 0 otherwise, with ξ the columns of `twists`
/// (about the point `w` is taken about) and `w` (f; m) [N, N·m].
MatX chain_hessian(const MatX& twists, const Wrench& w);

/// Finite-difference self-check of chain_hessian: each coordinate k in turn is moved by ±h
/// (a rotation of h rad about its axis or a translation of h m along it), every later joint
/// component (its point and frame) is moved with it, their twists are recomputed from the moved
/// joints and H_ck = (τ_c(+h) − τ_c(−h)) / 2h. Central differences: error O(h²).
MatX chain_hessian_fd(const ElasticLimb& limb, const Vec3& reference, const Wrench& w,
                      double h = 1e-6);

/// The limb's tangent δw/δx (6×6, about the moving reference point, base frame) under the wrench
/// `w` it carries: the bordered system above, solved by a complete orthogonal decomposition
/// (an idle spin of the chain is a null coordinate motion that changes no wrench).
/// Throws InputError naming the limb when its coordinates do not span the six platform motions
/// (a rigid component carries load: model it as a spring), SolverError when the system is
/// inconsistent beyond round-off.
Mat6 chain_tangent_stiffness(const LimbChain& chain, const Wrench& w, const std::string& limb);

/// The limb's geometric stiffness under the wrench it carries (about `reference`):
/// chain_tangent_stiffness(w) − chain_tangent_stiffness(0) [N/m, N, N·m], solved for directly
/// (A(w) ΔZ = −(A(w) − A(0)) Z(0)) so that K does not cancel against itself. Linear in w for
/// two-force legs; for a general limb the elastic coordinates' share of the motion changes with
/// the load too, a term O(|H|/k) smaller than this one.
Mat6 limb_geometric_stiffness(const ElasticLimb& limb, const Vec3& reference, const Wrench& w);

}  // namespace stiffx::analytic
