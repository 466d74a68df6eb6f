#pragma once
/// \file
/// Song, Lu, Wang & Lu 2020, "Stiffness and elastic deformation of 4-DoF parallel manipulator
/// with three asymmetrical legs for supporting helicopter rotor": the 2SPS+RRPR.
///
/// Geometry (§2, eqs 1–6): base {B} = O-XYZ at the centre of the equilateral triangle B₁B₂B₃
/// (side L, E = L/√3 from O to Bᵢ), platform {m} = o-xyz at the centre of b₁b₂b₃ (side l,
/// e = l/√3); B₁,₃ = E/2 (±√3, −1, 0), B₂ = (0, E, 0), ᵐb₁,₃ = e/2 (±√3, −1, 0), ᵐb₂ = (0, e, 0).
/// Legs r₁, r₃: S–P(actuated)–S. Leg r₂: R₁ (∥ Z at B₂, actuated by motor 1) – R₂ (∥ c₁ =
/// (cα, sα, 0) at B₂) – P (actuated, along r₂) – R₃ (∥ platform y at b₂).
/// Orientation ᴮR = Rz(α) Rx(β) Ry(λ) (rotations about R₁, R₂, R₃); pose variables (α, β, λ, Z_o)
/// and X_o, Y_o from eq 3.
///
/// Stiffness (eqs 7–20): J rows about o in {B}: three leg forces [δᵢ; eᵢ × δᵢ], the motor row
/// [0; s] with s = (sα tβ, −cα tβ, 1), and the constraint forces F_c1 ∥ R₂ through a (the meeting
/// point of R₁ and R₃) and F_c2 ∥ R₃ through B₂ (eq 6); K = Jᵀ K_r J with K_r = diag(k_a1, k_a2,
/// k_a3, k₁, k₂, k_c2) (eq 17, the paper's sign convention K = −Jᵀ K_r J with negative k's is
/// replaced by positive k's).
#include <array>
#include <string>

#include "analytic/limb.hpp"
#include "analytic/overall_jacobian.hpp"
#include "core/types.hpp"

namespace stiffx::analytic {

/// Parameters of §5 (SI). Defaults are the paper's values; the starred ones are not printed.
struct Song2020Params {
  double L = 1.2;               ///< side of the base triangle [m]
  double l = 0.6;               ///< side of the platform triangle [m]
  double E = 2.11e11;           ///< Young's modulus of the legs [Pa]
  double nu = 0.3;              ///< * Poisson's ratio, for G = E / (2(1 + ν)) (G is not printed)
  double A1 = 0.0013;           ///< piston section [m²] (A_i1 = A_i2 = 0.0013)
  double A2 = 0.0013;           ///< cylinder section [m²]
  double I1 = 26502 / 2.11e11;  ///< piston second moment [m⁴], from the printed EI = 26502 N·m²
  double I2 = 26502 / 2.11e11;  ///< cylinder second moment [m⁴]
  double J1 = 2 * 26502 / 2.11e11;  ///< * piston torsion constant [m⁴], 2I for a solid circle
  double J2 = 2 * 26502 / 2.11e11;  ///< * cylinder torsion constant [m⁴]
  /// * Piston length as a fraction of each leg's length (r_i1 = fraction · r_i). Not printed;
  /// with the printed equal sections it enters only k_av (eq 10), which is in series with the
  /// much softer k_θ1, so K changes by < 1e-4 relative over 0.2–0.8 (a test checks it).
  double piston_fraction = 0.5;

  double G() const { return E / (2 * (1 + nu)); }  ///< shear modulus [Pa]
  double E_base() const;                           ///< E = L/√3 [m]
  double e_platform() const;                       ///< e = l/√3 [m]
};

/// The independent pose variables of the 4-DoF platform.
struct Song2020Pose {
  double alpha = 0;   ///< rotation about R₁ ∥ Z [rad]
  double beta = 0;    ///< rotation about R₂ [rad]
  double lambda = 0;  ///< rotation about R₃ [rad]
  double Z_o = 1.6;   ///< height of o [m]
};

/// The mechanism at one pose: platform placement, joint geometry (as limbs, for crossval), legs.
struct Song2020Geometry {
  Song2020Pose pose;
  Mat3 R = Mat3::Identity();    ///< ᴮR (eq 3)
  Vec3 o = Vec3::Zero();        ///< platform centre in {B} [m] (eq 3)
  std::array<Vec3, 3> B{};      ///< Bᵢ in {B} [m]
  std::array<Vec3, 3> b{};      ///< bᵢ in {B} [m]
  std::array<double, 3> r{};    ///< leg lengths r₁, r₂, r₃ [m]
  std::array<Vec3, 3> delta{};  ///< unit leg vectors δᵢ = (bᵢ − Bᵢ)/rᵢ
  Vec3 c1 = Vec3::UnitX();      ///< R₂ axis = F_c1 direction (eq 6)
  Vec3 c2 = Vec3::UnitY();      ///< R₃ axis = F_c2 direction (eq 6)
  Vec3 a = Vec3::Zero();        ///< meeting point of R₁ and R₃ [m] (eq 6)
  Vec3 s = Vec3::UnitZ();       ///< motor row vector (sα tβ, −cα tβ, 1) (eq 7), not unit
  std::array<Limb, 3> limbs;    ///< r₁ (SPS), r₂ (RRPR), r₃ (SPS), base to platform
};

/// Inverse kinematics: geometry and leg lengths at a pose (eqs 1–6). Throws InputError for
/// |β| ≥ 90° or non-finite input.
Song2020Geometry compute_song2020_geometry(const Song2020Params& params, const Song2020Pose& pose);

/// Result of the forward kinematics.
struct Song2020ForwardResult {
  Song2020Geometry geometry;
  double residual = 0;  ///< max |rᵢ(pose) − rᵢ| after convergence [m]
  int iterations = 0;
};

/// Forward kinematics: the pose from the leg lengths r₁, r₂, r₃ and the motor angle α (Newton on
/// (β, λ) with Z_o = r₂ cβ − e sβ from the r₂ leg, started at β = λ = 0). Throws SolverError if it
/// does not converge to `tol` [m] in 50 iterations.
Song2020ForwardResult solve_song2020_forward(const Song2020Params& params, double r1, double r2,
                                             double r3, double alpha, double tol = 1e-12);

/// Chain stiffnesses of eqs 8–17 at a geometry (positive, SI; k₁ and k₂ carry the paper's mixed
/// units: eq 12 adds a deflection [m] to a rotation [rad], eq 15 likewise).
struct Song2020ChainStiffness {
  std::array<double, 3> k_a{};  ///< eq 8, longitudinal stiffness of rᵢ [N/m]
  double k_av = 0;              ///< eq 10 [N·m/m]
  double k_theta1 = 0;          ///< eq 11 [N·m/rad]
  double k1 = 0;                ///< eq 12, series of k_av and k_θ1
  double k_c1 = 0;              ///< eq 13 [N/m]
  double k_theta2 = 0;          ///< eq 14 [N/rad]
  double k2 = 0;                ///< eq 15, series of k_c1 and k_θ2
  double k_c2 = 0;              ///< eq 16 [N/m]
};

/// Chain stiffnesses at a geometry. Note k_av = ∞ at β = 0 (eq 10 divides by sβ); it is then
/// taken as infinite so that k₁ = k_θ1.
Song2020ChainStiffness song2020_chain_stiffness(const Song2020Params& params,
                                                const Song2020Geometry& g);

/// The paper's J (eq 7) about o in {B} with K_r (eq 17) as unit rows: the motor row [0; s] becomes
/// the unit couple ŝ with stiffness k₁ |s|² (same K). Row order: r₁, r₂, r₃, motor, F_c1, F_c2.
OverallJacobian compute_song2020_jacobian(const Song2020Params& params, const Song2020Geometry& g);

/// The same rows from the generic limb machinery (limb.hpp), stiffness assigned by wrench:
/// leg forces k_aᵢ, the motor couple k₁|s|², the force ∥ c₁ k₂, the force ∥ c₂ k_c2.
OverallJacobian compute_song2020_jacobian_from_limbs(const Song2020Params& params,
                                                     const Song2020Geometry& g);

/// K (eq 20) about o in {B}, SI (N/m, N, N·m/rad blocks).
Mat6 compute_song2020_stiffness(const Song2020Params& params, const Song2020Geometry& g);

/// The §5 load case: F = −[20 30 60]ᵀ N and the garbled torque T, both at o in {B}.
/// Reading chosen (see the report): T = (−0.3, −0.31, 0) N·m, the two printed components as
/// T_x, T_y with T_z lost.
Wrench song2020_section5_wrench();

}  // namespace stiffx::analytic
