#pragma once
/// \file
/// Stiffness indices of a 6×6 platform stiffness K (twist (v; ω) → wrench (f; m), one frame, one
/// reference point), general for every mechanism: the paper convention K_ii and the single-load
/// 1/C_ii, eigenvalues of K and of its translational / rotational blocks, KSI (Gosselin 1990, Gu
/// 2020 eq 45), TLSI / TASI (Gu 2020 eq 44), ASI / CSI with the characteristic length (Gu 2020 eqs
/// 40–42), RVR (eq 43) and the deflection under a wrench.
///
/// Blocks: C = K⁻¹ = [c_tt c_tr; c_trᵀ c_rr], c_tt the 3×3 translational compliance [m/N],
/// c_rr the rotational one [rad/(N·m)]. Every function that needs C throws
/// stiffx::SingularStiffness when K is not invertible (a free motion), naming the direction of the
/// smallest eigenvalue.
#include <vector>

#include "core/types.hpp"

namespace stiffx::analytic {

/// C = K⁻¹ [m/N, rad/(N·m) ...]. \param K 6×6 symmetric positive definite stiffness.
/// \throws SingularStiffness when K is not positive definite (reports the free direction).
Mat6 compliance_of(const Mat6& K);

/// The paper convention: the diagonal K_ii of K [N/m ×3, N·m/rad ×3].
Vec6 diagonal_stiffness(const Mat6& K);

/// The single-load stiffness 1/C_ii: the load in direction i over the deflection in direction i
/// when only load i is applied (what a one-load FE test measures). Always ≤ K_ii.
Vec6 single_load_stiffness(const Mat6& K);

/// Eigenvalues of the symmetric K, ascending (mixed units: the spectrum depends on the length
/// unit, which is why KSI is scale-dependent).
Vec6 stiffness_eigenvalues(const Mat6& K);

/// Eigenvalues, ascending, of the 3×3 translational block K_tt [N/m] (upper-left).
Vec3 translational_block_eigenvalues(const Mat6& K);

/// Eigenvalues, ascending, of the 3×3 rotational block K_rr [N·m/rad] (lower-right).
Vec3 rotational_block_eigenvalues(const Mat6& K);

/// KSI = √(λ_min/λ_max) of the eigenvalues of K (Gu 2020 eq 45, Gosselin 1990), in (0, 1].
double ksi(const Mat6& K);

/// TLSI = 1/∛det(c_tt) [N/m] (Gu 2020 eq 44; the OCR prints c_rr in both formulas, the first
/// is the translational block).
double tlsi(const Mat6& K);

/// TASI = 1/∛det(c_rr) [N·m/rad] (Gu 2020 eq 44).
double tasi(const Mat6& K);

/// The index pattern of Gu 2020 eq 40: the active (movable) directions x, y, θz and the
/// constraint (non-movable) directions z, θx, θy of a planar mechanism moving in the x–y plane.
struct PlanarCompliance {
  Mat3 C_act;  ///< [[c11 c12 c16·d_c] [c21 c22 c26·d_c] [c61 c62 c66·d_c]] (Γ C Γᵀ, eq 40)
  Mat3 C_con;  ///< [[c33/d_c c34 c35] [c43/d_c c44 c45] [c53/d_c c54 c55]] (Φ C Φᵀ, eq 40)
};

/// The selected and dimensionally unified compliance blocks of Gu 2020 eq 40: Γ = rows/columns
/// (x, y, θz), Φ = (z, θx, θy); the θz column of C_act is multiplied and the z column of C_con
/// divided by the characteristic length d_c (as printed).
/// \param K 6×6 stiffness about the platform point, base frame; \param d_c characteristic length
/// [m] > 0. A column scale multiplies det by d_c, so ∛det — and every RVR — scale by a constant.
PlanarCompliance planar_compliance(const Mat6& K, double d_c);

/// ∛det(C_act) at one pose: the integrand of ASI (Gu 2020 eq 41). \param d_c [m] > 0.
double active_compliance_measure(const Mat6& K, double d_c);

/// ∛det(C_con) at one pose: the integrand of CSI (Gu 2020 eq 42). \param d_c [m] > 0.
double constraint_compliance_measure(const Mat6& K, double d_c);

/// Average of `values` over a path W, ∫_W v dW / ∫_W dW (Gu 2020 eqs 41–42 with W the trajectory),
/// by the trapezoidal rule in arc length. \param values one per path point;
/// \param points the path points [m], same count, at least 2, not all coincident.
double path_average(const std::vector<double>& values, const std::vector<Vec3>& points);

/// ASI = path average of ∛det(C_act) (Gu 2020 eq 41); higher means lower active stiffness.
/// \param K_along_path stiffness at each path point; \param points path points [m]; \param d_c [m].
double asi(const std::vector<Mat6>& K_along_path, const std::vector<Vec3>& points, double d_c);

/// CSI = path average of ∛det(C_con) (Gu 2020 eq 42); higher means lower constraint stiffness.
double csi(const std::vector<Mat6>& K_along_path, const std::vector<Vec3>& points, double d_c);

/// Relative variation ratio RVR = (max − min)/min × 100 [%] (Gu 2020 eq 43).
/// \param values at least one, min > 0.
double rvr_percent(const std::vector<double>& values);

/// Every per-pose index of a stiffness matrix, from one eigen-decomposition of K.
struct StiffnessIndices {
  Vec6 K_diagonal = Vec6::Zero();                 ///< K_ii
  Vec6 single_load = Vec6::Zero();                ///< 1/C_ii
  Vec6 eigenvalues = Vec6::Zero();                ///< of K, ascending
  Vec3 translational_eigenvalues = Vec3::Zero();  ///< of K_tt, ascending [N/m]
  Vec3 rotational_eigenvalues = Vec3::Zero();     ///< of K_rr, ascending [N·m/rad]
  double ksi = 0;                                 ///< eq 45
  double tlsi = 0;                                ///< eq 44 [N/m]
  double tasi = 0;                                ///< eq 44 [N·m/rad]
  double active_measure = 0;                      ///< ∛det(C_act), integrand of ASI (eq 41)
  double constraint_measure = 0;                  ///< ∛det(C_con), integrand of CSI (eq 42)
  Mat6 C = Mat6::Zero();                          ///< K⁻¹
};

/// All the per-pose indices above in one call (one eigen-decomposition of K); each field equals
/// the result of its single-index function. \param K 6×6 SPD; \param d_c [m] > 0.
/// 	hrows SingularStiffness when K is not positive definite.
StiffnessIndices compute_indices(const Mat6& K, double d_c = 1.0);

/// Deflection (twist at the same point, same frame) under a wrench: Δx = K⁻¹ w [m, rad]
/// (Gu 2020 eq 37). \param K 6×6 SPD; \param w wrench (f; m) [N, N·m].
Twist deflection_under(const Mat6& K, const Wrench& w);

}  // namespace stiffx::analytic
