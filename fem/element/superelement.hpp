#pragma once
/// \file
/// Superelement: a body condensed onto n 6-DOF nodes (fem::SuperElement), its stiffness kept in
/// a local frame and rotated to the base frame per placement; and the two-node superelement of a
/// body from its cantilever stiffness (one end clamped, the other loaded), which determines it
/// exactly in linear statics: the free-free condensed stiffness has the six rigid-body motions
/// as null space, so its block at the loaded end fixes the whole matrix.
#include <Eigen/Dense>

#include "fem/model.hpp"

namespace stiffx::fem {

/// 6n × 6n stiffness of `s` in the base frame: Q K_local Qᵀ with Q = blockdiag(R_base_local)
/// over the 2n translation and rotation blocks [N/m, N/rad, N·m/rad].
MatX superelement_global_stiffness(const SuperElement& s);

/// Twist transfer of a rigid body from point a to point b = a + r: t_b = Φ t_a,
/// Φ = [[I, −[r]×], [0, I]] (twists (u; θ), any frame in which r is given).
Mat6 rigid_transfer(const Vec3& r);

/// 12 × 12 two-node stiffness from the cantilever stiffness of the body.
/// \param K_cantilever 6×6 stiffness at node b with node a clamped, about node b, in the frame
///                     the result is wanted in (symmetric positive definite)
/// \param r_ab         x_b − x_a [m], same frame
/// \return K12 = Gᵀ K_c G with G = [−Φ(r_ab), I]: the relative twist of b against the rigid
///         motion of a; dofs [u θ]_a [u θ]_b.
MatX two_node_stiffness_from_cantilever(const Mat6& K_cantilever, const Vec3& r_ab);

/// Rigid-body check of a superelement stiffness: the eigenvalues of the dimensionless
/// S K S (S scales rotations by the body length L, so every entry is a stiffness in N/m).
struct RigidBodyCheck {
  int n_zero_modes = 0;         ///< eigenvalues ≤ tolerance · λ_max in magnitude
  double smallest_ratio = 0;    ///< smallest eigenvalue / λ_max (negative: indefinite)
  double asymmetry = 0;         ///< max |K − Kᵀ| / max |K|
  double smallest_nonzero = 0;  ///< smallest eigenvalue above the zero modes / λ_max
};

/// Eigenvalue check of a 6n × 6n stiffness K over nodes of a body of length scale L [m]; see
/// RigidBodyCheck. \param tolerance relative threshold of a zero eigenvalue.
RigidBodyCheck check_rigid_body_modes(const MatX& K, double L, double tolerance);

}  // namespace stiffx::fem
