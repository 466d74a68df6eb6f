#pragma once
/// \file
/// Static condensation of a body onto two of its 6-DOF nodes (docs/architecture.md, "FE
/// modelling", superelements): a meshed link with its end-face couplings (RBE2 or RBE3) becomes
/// a 12×12 two-node superelement, exact for linear statics.
///
/// Method: node a is clamped (through a rigid connector to a clamped ground node, so that an
/// RBE3 end node, itself a slave of its face, is clamped through its face), six unit wrenches
/// at node b are solved with one CHOLMOD factorization of the body's interior (every other dof)
/// and one six-column solve: the 6×6 compliance C_b of node b. K_c = C_b⁻¹ is the Schur complement
/// of the body onto node b with a held, and, since the free-free condensed stiffness has the six
/// rigid-body motions as its null space, K12 = Gᵀ K_c G (fem/element/superelement.hpp) is the
/// whole 12×12 Schur complement onto (a, b) — with 6 right-hand sides instead of 12.
#include <string>

#include "fem/element/superelement.hpp"
#include "fem/model.hpp"
#include "fem/platform_stiffness.hpp"

namespace stiffx::fem {

/// Settings of condense_two_node_body.
struct CondensationOptions {
  /// A scaled eigenvalue of K12 at most this fraction of the largest counts as a rigid-body
  /// zero mode. By construction the six rigid motions are an exact null space (round-off
  /// ~1e-16 λ_max); the smallest physical eigenvalue of a slender link is its bending,
  /// ~3 I/(A L²) ≈ 1e-4 – 1e-6 of the axial one for L/d = 10 – 100: 1e-10 separates the two
  /// with margins of 1e4 or more on both sides.
  double zero_mode_tolerance = 1e-10;
  /// Relative asymmetry of C_b above which it is refused (as fem/platform_stiffness).
  double symmetry_tolerance = 1e-8;
  PlatformStiffnessOptions solve;  ///< options of the solve (residual bound, refinement)
};

/// A body condensed onto its nodes a and b.
struct CondensedBody {
  MatX K;                            ///< 12×12, dofs [u θ]_a [u θ]_b, the body model's frame
  Mat6 K_cantilever = Mat6::Zero();  ///< 6×6 at b with a clamped, about b, model frame
  Mat6 C_cantilever = Mat6::Zero();  ///< its inverse
  RigidBodyCheck rigid_body;         ///< of K: exactly 6 zero modes, the rest positive
  int n_full_dofs = 0, n_reduced_dofs = 0;
  double backward_error = 0;  ///< of the six unit-wrench solves
  double seconds = 0;         ///< wall time
};

/// Condenses `body` onto its 6-DOF nodes `node_a` and `node_b` (see the file comment). The body
/// must be one connected, unsupported body without connectors of its own to other bodies
/// (diagnosed). It is taken by value: a ground node and the clamp are added to it.
/// \throws InputError for bad nodes, SingularStiffness if the body is not held by clamping a,
///         SolverError if the solve's checks, the symmetry or positive-definiteness of C_b, or
///         the rigid-body count (exactly six zero modes) fail.
CondensedBody condense_two_node_body(Model body, int node_a, int node_b,
                                     const CondensationOptions& options = {});

}  // namespace stiffx::fem
