#pragma once
/// \file
/// Two-node 3D Timoshenko beam (12 dofs: [u θ] at a, [u θ] at b).
///
/// Local axes: x from a to b, y = the component of the orientation hint normal to x, z = x × y.
/// Bending uses the shear parameters Φ_y = 12 E I_z / (G A_sy L²) (bending in the x-y plane) and
/// Φ_z = 12 E I_y / (G A_sz L²) (x-z plane) (Przemieniecki 1968, §5.6; Bathe & Wilson). With
/// these, the element is exact for a prismatic member loaded at its ends: the tip deflection of a
/// cantilever is PL³/(3EI) + PL/(κGA).
#include <Eigen/Dense>

#include "fem/model.hpp"

namespace stiffx::fem {

using Mat12 = Eigen::Matrix<double, 12, 12>;
using Vec12 = Eigen::Matrix<double, 12, 1>;

/// Local frame of a beam: columns are the local x, y, z axes in base coordinates.
/// \param xa, xb end positions [m], base frame; \param orientation local-y hint (base frame).
/// Throws InputError if the length is zero or the hint is parallel to the beam.
Mat3 beam_local_axes(const Vec3& xa, const Vec3& xb, const Vec3& orientation);

/// 12×12 local stiffness [N/m, N, N·m/rad] of a prismatic Timoshenko beam of length L [m].
/// Dof order [u_x u_y u_z θ_x θ_y θ_z]_a [ … ]_b in local axes.
Mat12 timoshenko_local_stiffness(const Material& material, const Section& section, double L);

/// 6×6 tip compliance of a prismatic Timoshenko cantilever of length L [m], clamped at x = 0,
/// loaded at x = L, about the tip, in local axes [m/N, 1/N, rad/(N·m)]: axial L/EA, torsion L/GJ,
/// bending in x-y: v = F_y (L³/3EI_z + L/(G A_sy)) + M_z L²/2EI_z, θ_z = F_y L²/2EI_z + M_z L/EI_z;
/// in x-z: w = F_z (L³/3EI_y + L/(G A_sz)) − M_y L²/2EI_y, θ_y = −F_z L²/2EI_y + M_y L/EI_y.
/// Polynomial in L: with L < 0 it is the (algebraic) correction that shortens a cantilever,
/// C(L₀ + ΔL) = Φᵀ-transport of C(L₀) + C(ΔL) holding for any sign of ΔL.
Mat6 timoshenko_cantilever_compliance(const Material& material, const Section& section, double L);

/// 12×12 block-diagonal rotation diag(Rᵀ, Rᵀ, Rᵀ, Rᵀ) mapping global dofs to local dofs,
/// with R = beam_local_axes(...).
Mat12 beam_global_to_local(const Mat3& R_base_local);

/// 12×12 stiffness of `beam` in the base frame: Tᵀ K_local T.
Mat12 timoshenko_global_stiffness(const Model& model, const BeamElement& beam);

/// Consistent nodal load vector (base frame, 12) of the beam's own weight under gravity g
/// [m/s², base frame]: the load q = ρ A g per unit length distributed with the Timoshenko shape
/// functions; for a uniform load these give end forces qL/2 and end moments ±qL²/12 (exactly,
/// the Φ terms cancel for a uniform load).
Vec12 timoshenko_gravity_load(const Model& model, const BeamElement& beam, const Vec3& g);

/// Section forces at both ends of a beam, in its local axes.
///
/// Sign convention: the internal force the part of the beam beyond the section (towards b)
/// exerts on the part before it — N > 0 is tension, T the twisting moment about local x; My, Mz
/// bending moments about local y, z. At end a this is minus the end force the element applies
/// to node a; at end b it is the end force on node b.
struct BeamSectionForces {
  Vec6 at_a = Vec6::Zero();  ///< [N Vy Vz T My Mz] at end a [N, N·m]
  Vec6 at_b = Vec6::Zero();  ///< [N Vy Vz T My Mz] at end b [N, N·m]
};

/// Recovers the section forces of `beam` from its 12 global end displacements u_e (base frame,
/// [u θ]_a [u θ]_b) [m, rad].
BeamSectionForces compute_beam_section_forces(const Model& model, const BeamElement& beam,
                                              const Vec12& u_e);

}  // namespace stiffx::fem
