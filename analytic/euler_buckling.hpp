#pragma once
/// \file
/// Euler buckling margin of a limb's leg as a pinned-pinned strut (an S…S, U…S or S-P-S leg
/// between its end joints), for the loaded mechanism:
///  - uniform leg: P_E = π² EI / L²;
///  - stepped leg (a cylinder of EI₁ over L₁, a rod of EI₂ over L₂): the lowest root of
///    k₂ tan(k₁L₁) + k₁ tan(k₂L₂) = 0, k_i² = P/(E I_i) (Timoshenko & Gere, Theory of Elastic
///    Stability, 2nd ed., ch. 2, bars with a change in cross section; derived from y = A sin k₁x on
///    one part, B sin k₂x' on the other, continuity of y and y′ at the step);
///  - Engesser's shear correction P_E / (1 + P_E/(κGA)) (Timoshenko & Gere, ch. 2, the effect of
///    shearing force on the critical load);
///  - margin = P_cr / compressive leg force (infinite for a leg in tension).
/// The section data are the ones the analytic limbs carry: an ElasticSegment's compliances per
/// unit length [1/EA, 1/κGA, 1/κGA, 1/GJ, 1/EIy, 1/EIz] (elastic_limb.hpp; shear factors from
/// core/section.hpp through beam_section_compliance).
#include <limits>
#include <string>

#include "analytic/elastic_limb.hpp"

namespace stiffx::analytic {

/// π² EI / L² [N] for a uniform pinned-pinned strut. \param EI [N·m²] > 0, \param L [m] > 0.
double euler_uniform_load(double EI, double L);

/// The characteristic function of the stepped pinned-pinned strut, free of poles:
/// sin(k₁L₁) cos(k₂L₂)/k₁ + cos(k₁L₁) sin(k₂L₂)/k₂ [m] (= cos cos/(k₁k₂) times the equation
/// above); → L₁ + L₂ as P → 0, zero at a critical load. \param P [N] > 0.
double stepped_column_function(double P, double EI1, double L1, double EI2, double L2);

/// The lowest critical load [N] of a stepped pinned-pinned strut (L₂ = 0 allowed: uniform).
/// The first mode has no interior node, so k₁L₁ < π and k₂L₂ < π: the root lies in
/// [π² min EI/(L₁+L₂)², min(π² EI₁/L₁², π² EI₂/L₂²)], where the function goes from ≥ 0 to ≤ 0
/// and has no other root (Sturm); found by bisection to 1e-14 relative.
/// Throws InputError unless EI₁, EI₂, L₁ > 0 and L₂ >= 0.
double stepped_column_critical_load(double EI1, double L1, double EI2, double L2);

/// Engesser's shear-corrected load P_E / (1 + P_E/(κGA)) [N]. \param kappa_G_A [N], > 0;
/// infinity means shear-rigid (returns P_E).
double engesser_shear_correction(double P_E, double kappa_G_A);

/// The buckling check of one leg.
struct LegBuckling {
  std::string limb;
  double euler_load = 0;     ///< P_E without shear [N]
  double critical_load = 0;  ///< with Engesser's correction when asked [N]
  double compression = 0;    ///< compressive force (−tension) [N]
  /// critical_load / compression; +inf when the leg is in tension or unloaded.
  double margin = std::numeric_limits<double>::infinity();
  bool in_tension = false;  ///< true when the leg is not compressed
};

/// The leg of `limb` as a pinned-pinned strut of its one or two segments (weaker bending axis
/// of each, EI = 1/max(c_My, c_Mz)), under tension `axial_force` [N] (compression < 0).
/// \param shear Engesser's correction with the length-weighted shear compliance
///        Σ L_i/(κGA)_i / L (exact for a uniform leg; an approximation for a stepped one).
/// Throws InputError naming the limb when it has no segment, more than two, or a segment
/// without bending compliance.
LegBuckling leg_buckling(const ElasticLimb& limb, double axial_force, bool shear = true);

}  // namespace stiffx::analytic
