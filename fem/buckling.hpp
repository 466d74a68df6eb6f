#pragma once
/// \file
/// The loaded structure: geometric stiffness, tangent stiffness and linear buckling
/// of an FE model under a load, on the same reduced dofs as its statics (u = T q, Tᵀ K T).
///
/// Pipeline (compute_buckling): the linear static solve of the load (fem/platform_stiffness's
/// compute_static_response: same mechanism diagnosis, same elimination, one CHOLMOD factor of K);
/// every beam's section forces and every solid's quadrature-point stresses σ = D B u_e; the
/// geometric stiffness K_G: the beams' (fem/element/beam_geometric_stiffness.hpp), the solids'
/// stress stiffness ∫ Gᵀ S G dV (fem/element/tet10_stress_stiffness.hpp, tet4_stress_stiffness.hpp,
/// through SolidStressStiffnessProvider), plus the second-order terms of the rigid offsets
/// below, reduced by T like K; then the tangent K_t = K + K_G, the platform's 6×6 tangent and the
/// lowest buckling load factors (K + λ K_G) φ = 0.
///
/// Rigid offsets. A point at offset d from a 6-DOF node r that moves rigidly with it moves by
/// u = exp([θ]×) d − d + u_r = θ×d + ½ θ×(θ×d) + u_r + O(θ³). The force g it passes on (∂Π/∂u: for
/// a node, the elements' force K u minus the load on it) adds g·∂²u/∂θ² to the θ_r block:
///   K_G,θθ += ½ (g dᵀ + d gᵀ) − (g·d) I.
/// The arms are the RBE2 slaves. The force an arm carries is the unbalanced force K u − f at its
/// slave plus what reaches the slave through rigid translations: across joints whose three
/// translations are rigid (a spherical joint at a platform joint point) and from the reference
/// nodes of other rigid bodies (a chain of rigid links). A dead force F at an offset o from a
/// node (OffsetLoad: a payload, a nodal mass's weight) adds the same with g = −F, d = o.
/// Not included: the second-order terms of rigid *rotational* connector components (the
/// moments carried by a revolute or universal joint), of joints with only some translations rigid
/// (a prismatic joint at a platform), of RBE3 couplings, the load stiffness of dead moments
/// anywhere but at the platform reference node, any K_G of superelements (a condensed body
/// carries no stress state), and the load stiffness of follower loads (pressure): loads are dead.
/// Solids: the RBE2 arms of a solid face (its slaves are 3-DOF nodes) get the offset terms like
/// any slave; an RBE3 face passes its reference load to the face nodes linearly (no K_G term of
/// its own; the face elements' K_σ carries the resulting stress). The initial-displacement
/// (large-rotation of the prebuckling state) terms are not included: K_G is linear in u.
///
/// Convention of the platform tangent (shared with analytic/): K_t := ∂w/∂δx, w(x) the external
/// wrench (force at the reference point P, moment about P, base frame, [Fx Fy Fz Mx My Mz]) that
/// holds the platform at pose x, δx = (δp, δθ), p' = p + δp, R' = exp([δθ]×) R. The rest of the
/// load (nodal loads, gravity, offset loads) is part of the structure. With Π the structure's
/// energy in the exponential coordinates, ∂w/∂δx = ∇²Π − ½[m]× in the rotation block, m the moment
/// of w (the dead moment held at P): the antisymmetric part is −½[m]× (established by finite
/// differences of the exact holding wrench, tests/fem/platform_tangent_test.cpp). The
/// factorizations use the symmetric K + K_G; the −½[m]× is added to the 6×6 only.
#include <vector>

#include "fem/cholmod_solver.hpp"
#include "fem/element/timoshenko_beam.hpp"
#include "fem/model.hpp"
#include "fem/platform_stiffness.hpp"

namespace stiffx::fem {

/// A dead force at a point rigidly attached to a 6-DOF node.
struct OffsetLoad {
  int node = -1;               ///< the 6-DOF node the point is attached to
  Vec3 offset = Vec3::Zero();  ///< point − node position [m], base frame
  Vec3 force = Vec3::Zero();   ///< [N], base frame, constant in direction and size
};

/// The load of a buckling / tangent analysis; everything is scaled by the load factor λ.
struct BucklingLoad {
  /// Platform reference node (6-DOF, not eliminated); −1: no platform tangent.
  int reference_node = -1;
  /// Dead wrench at the reference node, about it, base frame [N, N·m]: the w of the convention.
  Wrench reference_wrench = Wrench::Zero();
  VecX nodal;  ///< full-dof dead loads (n_full, base frame) [N, N·m]; empty = none
  std::vector<OffsetLoad> offset_loads;  ///< dead forces at offset points
  /// Gravity [m/s², base frame]: self-weight of the beams and solids from their density
  /// (assemble_gravity_load, consistent: timoshenko_gravity_load) and of every NodalMass, at its
  /// centre of mass (an offset load). Zero = none.
  Vec3 gravity = Vec3::Zero();
};

/// Options of compute_buckling.
struct BucklingOptions {
  int n_modes = 4;  ///< buckling modes wanted (0: tangent only)
  /// 0: Lanczos on (−K_G) φ = (1/λ) K φ over the factor of K the static solve made (Spectra's
  /// SymGEigsSolver, RegularInverse mode). ≠ 0: Spectra's SymGEigsShiftSolver in
  /// GEigsMode::Buckling around this load factor σ, over a factor of K + σ K_G (which must be
  /// positive definite: 0 < σ < λ₁ for the positive modes). Spectra's buckling mode needs σ ≠ 0
  /// (its ν = λ/(λ − σ) is 1 for every mode at σ = 0).
  double shift = 0.0;
  double tolerance = 1e-12;   ///< Lanczos tolerance on the Ritz values
  int max_iterations = 1000;  ///< Lanczos restarts allowed (SolverError beyond)
  int ncv = 0;                ///< Lanczos basis size (0: min(n, max(2·n_modes + 1, n_modes + 20)))
  /// Each mode's ‖(K + λK_G)φ‖∞ / ((‖K‖∞ + |λ|‖K_G‖∞)‖φ‖∞) must stay below this (SolverError).
  double residual_tolerance = 1e-8;
  /// false: leave the rigid-arm and offset-load terms out of K_G (to measure their share).
  bool rigid_offset_terms = true;
  /// Factor K + K_G and condense it onto the reference node (when there is one). A load beyond
  /// the first buckling load makes K + K_G indefinite: the tangent is then refused (SolverError);
  /// false computes the modes alone.
  bool platform_tangent = true;
  PlatformStiffnessOptions statics;  ///< of the static solve (diagnosis, residual, threads)
};

/// Results and workspace of compute_buckling.
struct BucklingData {
  PlatformStiffnessData statics;  ///< dofs, reduction u = T q, reduced K and its factor
  VecX u;                         ///< linear static displacement (full dofs) [m, rad]
  VecX load;                      ///< the full load vector f (full dofs) [N, N·m]
  std::vector<BeamSectionForces> section_forces;  ///< per beam, from u
  SparseMatrix K;    ///< reduced elastic stiffness Tᵀ K T (both triangles)
  SparseMatrix K_G;  ///< reduced geometric stiffness Tᵀ K_G T, rigid-offset terms included
  SparseMatrix K_t;  ///< reduced tangent K + K_G (symmetric)
  /// Platform 6×6 about the reference node, base frame (zero without a reference node):
  Mat6 K_platform = Mat6::Zero();     ///< elastic, condensed from K
  Mat6 K_t_symmetric = Mat6::Zero();  ///< condensed from K + K_G
  Mat6 K_t_platform = Mat6::Zero();   ///< K_t_symmetric − ½[m]× in the rotation block
  /// m [N·m]: the reference wrench's moment plus the nodal-load moment at the reference node
  /// (an offset load's moment is a dead force's, conservative: it enters K_G instead).
  Vec3 reference_moment = Vec3::Zero();
  /// Lowest positive λ, ascending (at most n_modes; SolverError if none is positive).
  std::vector<double> load_factors;
  MatX modes;                    ///< full dofs (n_full × n), φᵀ K φ = 1
  std::vector<double> residual;  ///< per mode (BucklingOptions::residual_tolerance)
  /// Per mode, the fraction of its strain energy ½φᵀKφ in each beam (n_beams × n_modes); the
  /// rest is in connector springs, superelements and solids (not split by solid element).
  MatX beam_energy_fraction;
  std::vector<int> dominant_beam;  ///< per mode, the beam with the largest share (−1: none)
  CholmodSolver tangent_solver;    ///< workspace: factor of K + K_G (or K + σK_G)
};

/// Runs the analysis (see the file comment).
/// \throws InputError for a bad model or load (no load at all, a bad node);
///         SingularStiffness for a mechanism (named, fem/mechanism.hpp); SolverError if K is
///         not positive definite, if the platform tangent is asked and K + K_G is not (the load
///         is beyond the first buckling load), if Lanczos fails or a residual is too large.
void compute_buckling(const Model& model, const BucklingLoad& load, const BucklingOptions& options,
                      BucklingData& data);

/// Full geometric stiffness (n_full × n_full, both triangles) of `model` for the static
/// displacement u_full and load f_full: the beams' K_G from section_forces, the solids' K_σ from
/// the stress of u_full, plus the rigid-offset
/// and offset-load terms (file comment; left out when rigid_offset_terms is false);
/// `constraints` (build_model_constraints, as solved) tell which side of a joint passes its
/// force to the other.
SparseMatrix assemble_geometric_stiffness(const Model& model, const DofMap& dofs,
                                          const ConstraintSet& constraints, const VecX& u_full,
                                          const VecX& f_full,
                                          const std::vector<BeamSectionForces>& section_forces,
                                          const std::vector<OffsetLoad>& offset_loads,
                                          bool rigid_offset_terms = true);

}  // namespace stiffx::fem
