#pragma once
/// \file
/// Stiffness of the elementary components that make up a limb's chain stiffness: axial, bending,
/// torsion, stepped (piston + cylinder) members, and springs in series / parallel. Each is a small
/// free function in SI units (N/m for forces along a displacement, N·m/rad for moments about a
/// rotation). All inputs must be positive; a non-positive input throws stiffx::InputError.
#include <vector>

namespace stiffx::analytic {

/// One prismatic segment of a straight member (e.g. the piston or the cylinder of a leg).
struct RodSegment {
  double E = 0;       ///< Young's modulus [Pa]
  double A = 0;       ///< cross-section area [m²]
  double I = 0;       ///< second moment of area about the bending axis [m⁴]
  double length = 0;  ///< segment length [m]
};

/// Axial (tension/compression) stiffness EA/L [N/m] (Zhang 2018 eq 18).
/// \param E Young's modulus [Pa]; \param A area [m²]; \param L length [m].
double axial_stiffness(double E, double A, double L);

/// Axial stiffness of segments in series, 1 / Σ Lⱼ/(Eⱼ Aⱼ) [N/m] (Song 2020 eq 8, without its
/// sign convention). \param segments at least one segment; only E, A and length are used.
double axial_stiffness_in_series(const std::vector<RodSegment>& segments);

/// Tip-force stiffness of a uniform cantilever, 3EI/L³ [N/m] (Zhang 2018 eq 19).
/// \param E [Pa]; \param I second moment of area [m⁴]; \param L length [m].
double cantilever_tip_stiffness(double E, double I, double L);

/// Tip-force stiffness of a stepped cantilever [N/m]: the tip deflection under a transverse tip
/// force P is P Σⱼ (sⱼ³ − sⱼ₋₁³)/(3 Eⱼ Iⱼ), s measured from the loaded tip, so
/// k = 1 / Σⱼ (sⱼ³ − sⱼ₋₁³)/(3 Eⱼ Iⱼ) (Euler–Bernoulli, no shear).
/// \param segments_from_tip segments ordered from the loaded tip to the clamped end; uses E, I,
///        length.
double stepped_cantilever_tip_stiffness(const std::vector<RodSegment>& segments_from_tip);

/// Song 2020 eq 13: transverse stiffness k_c1 of the leg r₂ under F_c1 applied at the platform
/// end, k = 3E / [r₁₂³/I₁₂ + (r₂ − r₁₂)(r₂² + r₁₂² + r₂r₁₂)/I₂₂] [N/m] (the paper's minus sign
/// is its sign convention and is dropped). The piston (length r₁₂, I₁₂) is at the loaded end.
/// \param E [Pa]; \param r2 whole leg length [m]; \param r12 piston length [m], 0 < r12 < r2;
/// \param I12 piston second moment of area [m⁴]; \param I22 cylinder one [m⁴].
double song2020_kc1(double E, double r2, double r12, double I12, double I22);

/// Song 2020 eq 16: transverse stiffness k_c2 of the leg r₂ under F_c2 applied at B₂,
/// k = 3E / [(r₂ − r₁₂)³/I₂₂ + (r₁₂³ + 3(r₂ − r₁₂) r₂ r₁₂)/I₁₂] [N/m]: the same stepped
/// cantilever with the cylinder (length r₂ − r₁₂) at the loaded end. Parameters as song2020_kc1.
double song2020_kc2(double E, double r2, double r12, double I12, double I22);

/// Torsional stiffness GJ/L [N·m/rad] (Zhang 2018 eq 20, k_m = G I_p / l).
/// \param G shear modulus [Pa]; \param J torsion constant (polar moment for a circle) [m⁴];
/// \param L length [m].
double torsion_stiffness(double G, double J, double L);

/// Rotational stiffness of a member under a pure end moment, EI/L [N·m/rad] (Zhang 2018 eq 21).
/// \param E [Pa]; \param I [m⁴]; \param L [m].
double bending_rotation_stiffness(double E, double I, double L);

/// Springs in series: 1 / Σ 1/kᵢ (same unit as the inputs). \param k at least one, each > 0.
double springs_in_series(const std::vector<double>& k);

/// Springs in parallel: Σ kᵢ (same unit as the inputs). \param k at least one, each >= 0.
double springs_in_parallel(const std::vector<double>& k);

}  // namespace stiffx::analytic
