#pragma once
/// \file
/// The Gu 2020 §6 studies: the desired trajectory of eq 39, the deformation of both types along
/// it under the unit wrench (with and without the gravity wrench of eqs 35–36), and the indices
/// ASI, CSI (eqs 40–42), TLSI, TASI (eq 44) and KSI (eq 45) swept over the cylinder stroke
/// ("range of the hydraulic cylinder", Figs. 11–13), with their RVR (eq 43).
#include <array>
#include <vector>

#include "analytic/gu2020.hpp"

namespace stiffx::analytic::gu2020 {

/// Eq 39: x(t) = −0.15 + 0.15 t, y(t) = 1.338 sin(0.3957 t − 1.9897), θ = 0, t ∈ [0, 2].
/// \param t [s-like parameter] in [0, 2]; \throws InputError outside.
Pose trajectory_eq39(double t);

/// n_samples ≥ 2 uniformly spaced parameters in [0, 2].
std::vector<double> trajectory_parameters(int n_samples);

/// The unit external wrench F_E = [1 N, 1 N, 1 N, 1 N·m, 1 N·m, 1 N·m] at P (§6).
Wrench unit_wrench();

/// One sample of the trajectory study.
struct TrajectorySample {
  double t = 0;                       ///< eq 39 parameter
  Pose pose;                          ///< platform pose
  Mat6 K = Mat6::Zero();              ///< stiffness about P, base frame (γ = 0: = O-xyz axes)
  Wrench gravity = Wrench::Zero();    ///< F_G about P (eq 36)
  Twist deformation = Twist::Zero();  ///< K⁻¹ F_E [m, rad] (F_E = the given wrench)
  Twist deformation_with_gravity = Twist::Zero();  ///< K⁻¹ (F_E + F_G) (eq 35)
};

/// Deformations along the trajectory of eq 39 (§6, Figs. 9–10).
/// \param n_samples ≥ 2; \param F_E external wrench about P, base frame [N, N·m].
std::vector<TrajectorySample> compute_trajectory_study(const Gu2020Model& model, int n_samples,
                                                       const Wrench& F_E = unit_wrench());

/// Statistics of one deformation component |Δ_k| along the trajectory.
struct DeformationStats {
  double mean_abs = 0;          ///< arithmetic mean of |Δ_k| over the (uniform-in-t) samples
  double max_abs = 0;           ///< largest |Δ_k|
  double x_at_max = 0;          ///< platform x where it occurs [m]
  double min_abs = 0;           ///< smallest |Δ_k|
  double x_at_min = 0;          ///< platform x where it occurs [m]
  double mirror_asymmetry = 0;  ///< max_t ||Δ_k(t)| − |Δ_k(2 − t)|| / max |Δ_k| (0 = symmetric)
};

/// Per-direction statistics [x y z θx θy θz] of the deformation along a trajectory study.
/// \param with_gravity true: K⁻¹(F_E + F_G) (eq 35), false: K⁻¹ F_E.
std::array<DeformationStats, 6> summarize_deformation(const std::vector<TrajectorySample>& samples,
                                                      bool with_gravity);

/// The stroke sweep used for the RVR study: L = 0.30, 0.32, …, 0.60 m. Fig. 11's axis is not
/// legible in the text; this band spans the printed L = 0.38 m and the 0.485 m of the turning
/// point claim (an assumption, reported with the RVRs).
std::vector<double> default_stroke_sweep();

/// Path-averaged indices along the trajectory for one model (one stroke).
struct TrajectoryIndices {
  double stroke = 0;  ///< cylinder stroke L of the model [m]
  double asi = 0;     ///< eq 41
  double csi = 0;     ///< eq 42
  double tlsi = 0;    ///< path average of eq 44 TLSI [N/m]
  double tasi = 0;    ///< path average of eq 44 TASI [N·m/rad]
  double ksi = 0;     ///< path average of eq 45
};

/// ASI, CSI and the path averages of TLSI, TASI and KSI along eq 39.
/// \param n_samples ≥ 2; \param d_c characteristic length [m] > 0 (RVR does not depend on it).
TrajectoryIndices compute_trajectory_indices(const Gu2020Model& model, int n_samples,
                                             double d_c = 1.0);

/// The indices for each cylinder stroke L (the model rebuilt with hydraulic_with_stroke, so the
/// type II pivots move with the longer cylinder, see gu2020.hpp — unless
/// params.layout_cylinder is set, which keeps that cylinder's layout at every stroke, the case
/// files' reading).
/// \param strokes [m], each > L1 and large enough for the trajectory's piston travel.
std::vector<TrajectoryIndices> sweep_cylinder_stroke(MechanismType type, const Gu2020Params& params,
                                                     const std::vector<double>& strokes,
                                                     int n_samples, double d_c = 1.0);

/// RVR (eq 43) of each index over a sweep [%].
struct IndexRvr {
  double asi = 0, csi = 0, tlsi = 0, tasi = 0, ksi = 0;
};

/// RVR of every index of a sweep. \param sweep at least one entry.
IndexRvr compute_index_rvr(const std::vector<TrajectoryIndices>& sweep);

}  // namespace stiffx::analytic::gu2020
