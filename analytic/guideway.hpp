#pragma once
/// \file
/// Stiffness of a four-way-equal-load roller guideway carriage (THK SGR20A in Gu 2020, Appendix
/// B, Table A2): the Hertz line-contact (Palmgren) formulas A3–A5, linearised as the paper does
/// (δ^{10/9} ≈ δ), and the printed K_gi.
///
/// Frame of the carriage (the paper's): x lateral (the paper's n, normal to the rail in the
/// mechanism plane), y along the rail (s1, free), z normal to the mechanism plane (s2 = s3).
///   F = 74.6 Le^{8/9} (cos α)^{19/9} Z0 δ^{10/9}                            (A3)  → k_tx = k_tz
///   M_y = 17.3 [(P_z + P_x) cos α]^{19/9} Le^{8/9} Z0 θ_y^{10/9}             (A4)  → k_tay
///   M_x = 34.5 l_t Le^{8/9} cos^{19/9}α (l_t − D_W)^{10/9} Σ_{u=1}^{n0} u² / n0² θ_x^{10/9}
///                                                                            (A5)  → k_tax
/// The constants 17.3 and 74.6 are Palmgren's line-contact law δ = 7.68·10⁻⁵ Q^0.9 / l^0.8
/// (mm, N) rewritten for δ in µm (17.3 = (10⁻³/7.68·10⁻⁵)^{10/9}; 74.6 ≈ 2·17.3·2^{10/9}).
/// The formulas are therefore in mm, µm, mrad, N and N·mm: k_tx comes out in N/µm and the
/// moment stiffnesses in N·mm/mrad = N·m/rad.
///
/// Units reading: the paper prints k_tx = 2.02×10³ "N/m" and K_gi = diag(2.02 N/m, 0, 2.02 N/m,
/// 850, 326, 850 N·m/rad)×10³. Eq A3 gives 2.03×10³ in N/µm, so k_tx = 2.02×10⁹ N/m (≈2 kN/µm,
/// the order of a size-20 roller carriage); 2 kN/m would be softer than a rubber pad. The moment
/// stiffnesses are consistent as printed (N·m/rad).
#include "core/types.hpp"

namespace stiffx::analytic {

/// Geometry of the roller carriage (Gu 2020 Table A2), SI.
struct GuidewayParams {
  double Le = 0.0024;     ///< effective contact length of a roller [m]
  double Lb = 0.003;      ///< roller length [m] (not used by A3–A5)
  double bd = 0.002;      ///< roller diameter [m] (not used by A3–A5)
  double Ls = 0.126;      ///< carriage length [m] (not used by A3–A5)
  double alpha_deg = 45;  ///< contact angle [deg]
  int Z0 = 26;            ///< rollers per row
  double D = 0.002;       ///< "ball" diameter [m] (not used by A3–A5)
  double D_W = 0.004;     ///< roller spacing [m]
  double l_t = 0.058;     ///< effective length of the carriage [m]
  double P_z = 0.00562;   ///< row position P_z [m]
  double P_x = 0.0172;    ///< row position P_x [m]
  int n0 = 13;            ///< rollers counted in the moment sum of A5
};

/// Linearised carriage stiffness in the carriage frame (x lateral, y along the rail, z normal).
struct GuidewayStiffness {
  double k_tx = 0;   ///< lateral force stiffness [N/m]
  double k_tz = 0;   ///< normal force stiffness [N/m] (= k_tx, four-way equal load)
  double k_tax = 0;  ///< moment stiffness about x [N·m/rad]
  double k_tay = 0;  ///< moment stiffness about y, the rail axis [N·m/rad]
  double k_taz = 0;  ///< moment stiffness about z [N·m/rad] (= k_tax, four-way equal load)
};

/// The printed values of Gu 2020 Appendix B in SI (k_tx read as 2.02×10³ N/µm):
/// k_tx = k_tz = 2.02e9 N/m, k_tax = k_taz = 8.5e5 N·m/rad, k_tay = 3.26e5 N·m/rad.
GuidewayStiffness guideway_stiffness_printed();

/// Stiffness from the contact formulas A3–A5, linearised at δ = 1 µm and θ = 1 mrad (the
/// paper's δ^{10/9} ≈ δ). k_taz is taken equal to k_tax (four-way equal load, as K_gi).
/// \param p carriage geometry (Table A2). \throws InputError for non-positive geometry or
/// l_t ≤ D_W.
GuidewayStiffness guideway_stiffness_from_contact(const GuidewayParams& p);

/// Secant stiffness of the Palmgren law F = c δ^{10/9} at a working deflection: c δ^{1/9}
/// (the paper's linearisation is the value at δ = 1 µm). \param c coefficient in N/µm^{10/9};
/// \param deflection_um working deflection [µm] > 0; \return [N/µm].
double guideway_secant_coefficient(double c, double deflection_um);

/// K_gi = diag(k_tx, 0, k_tz, k_tax, k_tay, k_taz), 6×6 in the carriage frame, (f; m) order
/// (Gu 2020 Appendix B). The zero is the free motion along the rail.
Mat6 guideway_stiffness_matrix(const GuidewayStiffness& g);

}  // namespace stiffx::analytic
