#pragma once
/// \file
/// Consistent geometric (initial-stress) stiffness of the two-node 3D beam of
/// fem/element/timoshenko_beam.hpp: same 12 dofs ([u θ]_a [u θ]_b), same local axes, same signs
/// (θz = +dv/dx, θy = −dw/dx).
///
/// K_G is the second variation of the work of the section forces on the rotations of the fibres
/// (McGuire, Gallagher & Ziemian, "Matrix Structural Analysis", 2nd ed., §9.3, eq 9.18):
///  - axial force N: K_G = ∫ N(x) (v'² + w'²) dx, with N varying linearly from end a to end b (a
///    beam under its own weight), integrated exactly by 3-point Gauss. Eq 9.18's N u'² term on
///    the axial dofs (N/L against EA/L) is left out on purpose: it is the O(ε) difference between
///    a Green-strain and an engineering-strain axial law, not a stability effect; without it a
///    two-force member's tangent is k n nᵀ + (N/ℓ)(I − n nᵀ), the leg term of the analytic side
///    (with it, (N/ℓ) I);
///  - torsion T and end bending moments M_y, M_z: the torsion–bending coupling terms of eq 9.18,
///    and the Wagner term N·I_p/(A L) on the twists, I_p = I_y + I_z.
///
/// Shape functions. The transverse displacements v, w of the N-term are interpolated with the
/// *Timoshenko* element's own shape functions (the interdependent interpolation, exact for end
/// loads: cubic v with the shear parameter Φ, e.g. N₁ = (2ξ³ − 3ξ² − Φξ + 1 + Φ)/(1 + Φ)), so
/// K + λ K_G is a Rayleigh–Ritz discretization of the shear-deformable column and converges to
/// Engesser's P_E / (1 + P_E/κGA) (tests/fem/beam_buckling_test.cpp). With Φ = 0 (shear-rigid
/// section) they are the Hermite cubics and K_G is the classical 6/5L, 1/10, 2L/15, −L/30 matrix.
/// The torsion and moment terms are eq 9.18's, derived with the Hermite cubics whatever Φ is: for
/// a shear-deformable section they are the Euler–Bernoulli terms used with the Timoshenko K.
#include "fem/element/timoshenko_beam.hpp"

namespace stiffx::fem {

/// 12×12 local geometric stiffness [N/m, N, N·m/rad] of a prismatic beam of length L [m] carrying
/// the section forces `f` (fem/element/timoshenko_beam.hpp: N > 0 tension, at both ends).
/// \param phi_y, phi_z the shear parameters 12EI_z/(κ_y GA L²) and 12EI_y/(κ_z GA L²) (0 =
///        shear-rigid); symmetric, linear in f.
Mat12 beam_local_geometric_stiffness(const Section& section, double L, double phi_y, double phi_z,
                                     const BeamSectionForces& f);

/// 12×12 geometric stiffness of `beam` in the base frame, Tᵀ K_G,local T (T as in
/// timoshenko_global_stiffness), from its section forces f (compute_beam_section_forces).
Mat12 beam_geometric_stiffness(const Model& model, const BeamElement& beam,
                               const BeamSectionForces& f);

}  // namespace stiffx::fem
