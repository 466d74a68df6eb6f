#pragma once
/// \file
/// Axial stiffness of a hydraulic cylinder with its two oil columns, as a function of the piston
/// position (Gu 2020 Appendix A, eqs A1–A2, Table A1).
///
///   k_a(x) = (K_ar⁻¹ + K_ac⁻¹ + K_oil⁻¹(x))⁻¹                                  (A1)
///   K_oil(x) = β_e A1² / (A1 (L1 + x) + V1L) + β_e A2² / (A2 (L − L1 − x) + V2L)   (A2)
///
/// x is the piston travel from the cap-side end position [0, L − L1]; chamber 1 (area A1) is the
/// cap side, whose length is L1 + x, chamber 2 (area A2) the rod side; V1L, V2L are the pipe
/// volumes between valve and cylinder.
///
/// Readings of Table A1 (the OCR / typesetting garbles several units; chosen so that every value
/// is physically consistent):
///  - E printed "2.1×10⁵ N/m²": read as 2.1×10⁵ N/mm² = 2.1×10¹¹ Pa (steel).
///  - A_AB printed "0.6154 m" and A_BC "1.9625 m": read as 10⁻³ m², i.e. 615.4 mm² = 3.14·14² mm²
///    (the rod of radius R = 14 mm) and 1962.5 mm² = 3.14·25² mm² (the 50 mm piston).
///  - A1 = 1.96×10⁻³ m² is the piston area (= A_BC), A2 = 2.8×10⁻⁴ m² the rod-side area, as
///    printed (it is not the annulus A_BC − A_AB = 1.35×10⁻³ m²; kept as printed).
///  - K_ar is printed as a sum E A_AB/l_AB + E A_BC/l_BC; the rod and piston segments carry the
///    same force, so they are springs in series. `rod_segments_in_series` (default true) selects
///    the series reading; false reproduces the printed sum.
///  - K_ac = E A1/t1 + E A2/t2 needs wall and bottom thicknesses t1, t2 that Table A1 does not
///    give. The table's unexplained "b = 0.032 m" is read as the barrel outer radius (a 64 mm
///    barrel over a 50 mm bore), and K_ac as the axial stiffness of the barrel wall,
///    E π (b² − r_bore²) / l_barrel with l_barrel = L1 + L + l_BC. It is ≈ 50× stiffer than the
///    oil.
#include "core/types.hpp"

namespace stiffx::analytic {

/// Parameters of one hydraulic cylinder (Gu 2020 Table A1), SI.
struct HydraulicCylinderParams {
  double E = 2.1e11;          ///< Young's modulus of rod and barrel [Pa] (printed 2.1e5 N/mm²)
  double rod_radius = 0.014;  ///< piston rod radius R [m]
  double A_AB = 6.154e-4;     ///< rod cross-section, segment AB [m²] (printed 0.6154, ×1e-3 m²)
  double A_BC = 1.9625e-3;    ///< piston cross-section, segment BC [m²] (printed 1.9625)
  double l_AB = 0.450;        ///< rod length, segment AB [m]
  double l_BC = 0.05;         ///< piston length, segment BC [m]
  double L1 = 0.026;          ///< cap-side dead length of chamber 1 [m]
  double L = 0.38;            ///< cylinder stroke ("range") L [m]
  double V1L = 1.9e-4;        ///< pipe volume of chamber 1 [m³]
  double V2L = 1.0e-4;        ///< pipe volume of chamber 2 [m³]
  double beta_e = 1.8e9;      ///< effective bulk modulus of the oil [Pa]
  double A1 = 1.96e-3;        ///< cap-side piston area [m²]
  double A2 = 2.8e-4;         ///< rod-side piston area [m²] (as printed)
  double barrel_outer_radius = 0.032;  ///< Table A1 "b", read as the barrel outer radius [m]
  bool rod_segments_in_series = true;  ///< true: K_ar in series (physical); false: printed sum
};

/// The two oil-column springs of eq A2 at one piston position [N/m].
struct OilColumnStiffness {
  double K1 = 0;     ///< cap-side chamber β_e A1²/V1
  double K2 = 0;     ///< rod-side chamber β_e A2²/V2
  double K_oil = 0;  ///< K1 + K2 (the two columns act in parallel on the piston)
};

/// Axial stiffness K_ar of the piston rod and piston [N/m] (Appendix A; see the file note on the
/// series reading). \param p cylinder parameters.
double hydraulic_rod_stiffness(const HydraulicCylinderParams& p);

/// Barrel length l_barrel = L1 + L + l_BC [m] (the reading used for K_ac and for the stepped
/// cantilever of the 2RPR legs).
double hydraulic_barrel_length(const HydraulicCylinderParams& p);

/// Bore radius √(A_BC/π) [m].
double hydraulic_bore_radius(const HydraulicCylinderParams& p);

/// Axial stiffness K_ac of the barrel wall, E π (b² − r_bore²)/l_barrel [N/m] (reading of
/// Appendix A's K_ac, see the file note). \throws InputError if b ≤ r_bore.
double hydraulic_barrel_stiffness(const HydraulicCylinderParams& p);

/// Second moment of area of the rod, π R⁴/4 [m⁴].
double hydraulic_rod_second_moment(const HydraulicCylinderParams& p);

/// Second moment of area of the barrel tube, π (b⁴ − r_bore⁴)/4 [m⁴].
double hydraulic_barrel_second_moment(const HydraulicCylinderParams& p);

/// Oil-column stiffness at piston travel x (eq A2). \param x_pos piston travel [m] in
/// [0, L − L1]. \throws InputError outside that range or for non-positive parameters.
OilColumnStiffness hydraulic_oil_stiffness(const HydraulicCylinderParams& p, double x_pos);

/// Axial stiffness k_a of the whole cylinder at piston travel x (eq A1) [N/m]: rod, barrel and
/// oil in series. \param x_pos piston travel [m] in [0, L − L1].
double hydraulic_axial_stiffness(const HydraulicCylinderParams& p, double x_pos);

/// The same cylinder built for another stroke L' ("range of the hydraulic cylinder", the swept
/// parameter of Gu 2020 Fig. 11): L = L' and the rod lengthened by L' − L so its overhang beyond
/// the stroke, l_AB − L, is kept. \param stroke new stroke [m] > L1.
HydraulicCylinderParams hydraulic_with_stroke(const HydraulicCylinderParams& p, double stroke);

}  // namespace stiffx::analytic
