#pragma once
/// \file
/// What the modal stage produces (docs/architecture.md, "crossval layers": data): per model the
/// lowest modes with their platform twists, effective masses, residuals and kinetic-energy shares,
/// and the MAC pairing of the models' modes by their platform twists.
#include <array>
#include <string>
#include <vector>

#include "core/types.hpp"
#include "crossval/model_kind.hpp"

namespace stiffx::crossval {

/// One natural mode of one model.
struct ModeResult {
  double frequency_hz = 0;  ///< [Hz]
  double omega2 = 0;        ///< ω² [rad²/s²]
  /// The platform's twist (v; ω) at the reference point, base frame, for the mass-normalized
  /// mode (φᵀ M φ = 1) [m/√kg, rad/√kg].
  Vec6 platform_twist = Vec6::Zero();
  /// Effective modal masses about the reference point, base frame, directions [x y z θx θy θz]
  /// [kg, kg·m²]: (φᵀ M R_j)², R the rigid-body modes of the whole model about the point.
  Vec6 effective_mass = Vec6::Zero();
  double residual = 0;  ///< normwise backward error of K φ = ω² M φ (0 for the analytic model)
  /// Relative residual ‖Kφ − λMφ‖₂ / (λ‖Mφ‖₂) (fem/modal.hpp; 0 for the analytic model).
  double relative_residual = 0;
  /// Share of the mode's kinetic energy in the rigid platform (its nodal mass) [-]; 1 for the
  /// analytic model.
  double platform_energy = 1;
  /// platform_energy ≥ kPlatformEnergyFloor (else a limb mode: no MAC, no pairing).
  bool platform_mode = true;
  int cluster = -1;        ///< its cluster (ModelModes::clusters)
  int analytic_pair = -1;  ///< paired analytic mode (0-based), −1 if none (limb modes: none)
  /// The subspace MAC of its cluster with the paired analytic cluster (the MAC itself for two
  /// single modes); 0 when not paired.
  double analytic_mac = 0;
};

/// Modes whose frequencies agree to kClusterTolerance (relative, neighbour to neighbour) form a
/// cluster, paired as one subspace. 1e-4: a degenerate pair of a symmetric mechanism is split by
/// its mesh's asymmetry (the Stewart solid pair: 5.5e-6, beam models ~1e-12), while distinct
/// platform modes of the cases are ≥ 1e-2 apart.
constexpr double kClusterTolerance = 1e-4;
/// A mode whose platform carries less than this share of its kinetic energy is a limb mode: its
/// platform twist is a by-product of the limb's motion (down to round-off) and its direction says
/// nothing about the pairing, so it gets no MAC.
constexpr double kPlatformEnergyFloor = 0.5;

/// A cluster of (near-)degenerate modes of one model.
struct ModeCluster {
  int first = 0;              ///< first mode (0-based)
  int count = 1;              ///< number of modes
  int n_platform = 0;         ///< of them platform modes (those paired)
  int analytic_cluster = -1;  ///< paired analytic cluster, −1 if none
  /// Subspace MAC with it: the smallest cos² of the principal angles between the two clusters'
  /// platform-twist subspaces (M_platform inner product; the MAC for 1 × 1).
  double subspace_mac = 0;
  std::vector<double> cosines;  ///< the cosines of the principal angles, descending
};

/// The Sturm count of an FE modal solve (fem::SturmCount).
struct SturmSummary {
  bool computed = false;
  double sigma = 0;               ///< [rad²/s²]
  long negative = 0;              ///< negative pivots of K − σM
  int found = 0;                  ///< modes found below σ
  long cut_cluster_partners = 0;  ///< partners of the last mode within the margin, not asked
  bool passed = false;
  double seconds = 0;  ///< wall time of the LDLᵀ factorization(s)
};

/// The analytic rigid-platform estimate with the legs' Rayleigh mass at the platform joints.
struct RayleighEstimate {
  bool available = false;
  std::string status;              ///< why not
  double added_mass_kg = 0;        ///< Σ of the lumped leg masses
  Mat6 added_mass = Mat6::Zero();  ///< ΔM about the reference point, base frame
  /// Per analytic mode j (0-based), the corrected mode that pairs with it (best MAC).
  Vec6 frequency_hz = Vec6::Zero();
  Vec6 omega2 = Vec6::Zero();
};

/// The modes of one model.
struct ModelModes {
  bool available = false;
  std::string status;  ///< why not available
  std::vector<ModeResult> modes;
  double total_mass = 0;  ///< translational rigid-body mass of the model [kg]
  double seconds = 0;     ///< wall time
  int n_reduced_dofs = 0;
  bool condensed = false;             ///< solved by exact condensation (few massive dofs)
  std::vector<ModeCluster> clusters;  ///< the modes' clusters, ascending
  SturmSummary sturm;                 ///< FE models: the missed-mode check
  /// FE models: the mode shapes, full dofs of the built model (n_full × n_modes), mass-normalized
  /// (for the mode-shape .pvd); empty for the analytic model.
  MatX shapes;
};

/// The modal analysis of one pose.
struct PoseModal {
  int n_modes = 0;                                   ///< modes asked of each FE model
  std::array<ModelModes, kModelKindCount> models{};  ///< by ModelKind (papers' models: never)
  Mat6 platform_mass = Mat6::Zero();  ///< the platform's rigid mass about the ref. point, base
  std::string mass_source;            ///< where the mass values come from (case `source`)
  /// Point masses on limb joints (FE models only), "name at joint: m kg" each.
  std::vector<std::string> limb_point_masses;
  double limb_point_mass = 0;  ///< their total [kg]
  /// MAC of the platform twists (mass-weighted by platform_mass): mac[m](i, j) between FE model
  /// m's mode i and analytic mode j.
  std::array<MatX, kModelKindCount> mac_with_analytic{};
  RayleighEstimate rayleigh;  ///< the analytic estimate with the legs' Rayleigh mass

  const ModelModes& model(ModelKind m) const { return models[index_of(m)]; }
  ModelModes& model(ModelKind m) { return models[index_of(m)]; }
};

}  // namespace stiffx::crossval
