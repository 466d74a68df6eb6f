#pragma once
/// \file
/// What a sweep computes, as plain data (docs/architecture.md, "crossval layers": data): per sweep
/// point the solved pose, the applied wrench and each model's K and C with its status; the
/// sweep-level checks. Every index of the outputs (K_ii, 1/C_ii, eigenvalue extremes, KSI, TLSI,
/// TASI, the integrands of ASI and CSI, the deflection) is derived from these by sweep_columns, so
/// a merged sweep (read back from its shards' JSON) writes the same files as an unsharded one.
#include <array>
#include <limits>
#include <string>
#include <vector>

#include "crossval/case.hpp"
#include "crossval/model_kind.hpp"
#include "crossval/model_status.hpp"

namespace stiffx::crossval {

/// One model at one sweep point.
struct SweepModelValue {
  ModelStatus status;  ///< the model's state at this point (ModelResult::status)
  /// K and C are valid (status ok).
  bool available() const { return status.ok(); }
  Mat6 K = Mat6::Zero();  ///< base frame, about the reference point, SI
  Mat6 C = Mat6::Zero();  ///< K⁻¹
};

/// One point of a sweep.
struct SweepPoint {
  int index = -1;       ///< into SweepSpec::points
  bool placed = false;  ///< the pose was solved
  std::string status;   ///< "ok", or why the mechanism cannot take the pose
  /// Condition number of the exact model's dimensionless stiffness D K D, D = diag(1, 1, 1, 1/r,
  /// 1/r, 1/r) with r the platform's radius (NaN when not computed: no singularity_condition, or
  /// no exact model at the point); above the sweep's singularity_condition the point is near a
  /// singularity (reported, and its models still evaluated).
  double condition = std::numeric_limits<double>::quiet_NaN();
  bool near_singular = false;
  Vec6 coordinates = Vec6::Zero();  ///< solved x y z [m] α β γ [rad]
  Wrench load = Wrench::Zero();     ///< case wrench plus platform gravity, about the ref. point
  std::array<SweepModelValue, kModelKindCount> models{};  ///< by ModelKind

  const SweepModelValue& model(ModelKind m) const { return models[index_of(m)]; }
  SweepModelValue& model(ModelKind m) { return models[index_of(m)]; }
};

/// A sweep-level check's outcome.
struct SweepCheckResult {
  const SweepCheckSpec* spec = nullptr;
  bool evaluated = false;  ///< false when too few points have the model (counts as failed)
  /// A model the check needs was not requested: SKIP, counted apart, never a failure.
  bool skipped = false;
  double value = 0;  ///< the check's statistic
  bool passed = false;
  std::string detail;  ///< where the statistic was attained, in words

  /// Failed: evaluated and outside its criterion, or its requested models had too few points.
  bool failed() const { return !passed && !skipped; }

  /// Records the evaluated statistic: passed when it lies in the check's expected-deviation
  /// band [low, high], or (a claim that holds) is at most its tolerance.
  void settle(double statistic, std::string where);
};

/// A sweep of one case (or one shard of it).
struct SweepRun {
  const Case* c = nullptr;
  const SweepSpec* spec = nullptr;
  std::array<bool, kModelKindCount> models{};  ///< requested, by ModelKind
  int shard = 0, n_shards = 1;  ///< this run holds the points with index % n_shards == shard
  MeshLevel mesh_level = MeshLevel::standard;  ///< of the FE models (recorded in sweep.json)
  std::string source;  ///< the sweep.json it was read from (empty: computed in this process)
  std::vector<SweepPoint> points;        ///< in index order
  std::vector<SweepCheckResult> checks;  ///< empty for a shard (checks need the whole map)
  double seconds = 0;                    ///< wall time of the evaluation
  int n_threads = 1;

  /// True when every point of the sweep is present (unsharded or merged).
  bool complete() const { return points.size() == spec->points.size(); }
};

/// The requested models of a run (SweepRun::models), in ModelKind order.
std::vector<ModelKind> requested_models(const SweepRun& r);

/// One named output column of a point and model.
struct SweepColumn {
  std::string name;  ///< e.g. "K11", "invC11", "eig_min", "ksi", "d1"
  std::string unit;
};

/// The index columns every model has at every point (names and SI units).
const std::vector<SweepColumn>& sweep_columns();

/// The values of sweep_columns() for a model at a point (NaN where unavailable or where an index
/// is undefined).
std::vector<double> sweep_values(const SweepPoint& p, ModelKind m);

/// Value of a case-file quantity for a model at a point (NaN where unavailable).
double sweep_quantity(const Quantity& q, const SweepPoint& p, ModelKind m);

/// Value of an index column for a model at a point (NaN where unavailable).
double sweep_index(SweepIndex i, const SweepPoint& p, ModelKind m);

/// Value of a sweep check's quantity, resolved at load (an index column or a case-file quantity;
/// a profile quantity has no value at a point: NaN), for a model at a point.
double sweep_value(const SweepQuantity& q, const SweepPoint& p, ModelKind m);

/// Gu 2020 eqs 41–42 and the averages of the other indices over a sweep, for one model: over a
/// trajectory the path average in arc length of the platform point (analytic::path_average),
/// over a grid or a design sweep the mean over the points. NaN when no point has the model.
struct SweepIntegrals {
  int n_points = 0;  ///< points where the model is available
  double asi = 0, csi = 0, tlsi = 0, tasi = 0, ksi = 0;
  std::string how;  ///< "path average (arc length)" or "mean over points"
};

/// The integrals of one model over a complete sweep.
SweepIntegrals sweep_integrals(const SweepRun& r, ModelKind m);

/// The profile of a design × trajectory sweep (SweepSpec::has_profile) for one model: at each
/// design value the path averages over its trajectory (Gu 2020 eqs 41–42, as sweep_integrals
/// over a trajectory), and the RVR of each over the design values (eq 43) — Gu 2020 Figs 11–13.
struct SweepProfile {
  /// By design value; NaN unless the model is available at every point of its trajectory (the
  /// integral over W needs all of W).
  std::vector<SweepIntegrals> at;
  /// RVR [%] of each path average over the design values; NaN when a value is NaN.
  double rvr_asi = 0, rvr_csi = 0, rvr_tlsi = 0, rvr_tasi = 0, rvr_ksi = 0;
};

/// The profile of one model over a complete design × trajectory sweep.
/// \throws InputError when the sweep has no profile.
SweepProfile sweep_profile(const SweepRun& r, ModelKind m);

/// The value of a profile quantity in `g`; its RVR in `p` with rvr_of.
double profile_value(const SweepIntegrals& g, ProfileQuantity q);
double rvr_of(const SweepProfile& p, ProfileQuantity q);

}  // namespace stiffx::crossval
