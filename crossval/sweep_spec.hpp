#pragma once
/// \file
/// A case's `sweep:` block (docs/case-format.md, "Sweeps"): a grid over pose coordinates, a
/// trajectory, or a design parameter, resolved by the loader into a flat list of points (each a
/// PoseSpec and, for a design sweep, the changed case), plus the sweep-level checks of a paper's
/// claims about a map. Plain data, SI.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/types.hpp"
#include "crossval/model_kind.hpp"
#include "crossval/quantity.hpp"

namespace stiffx::crossval {

struct Case;
struct PoseSpec;
struct SourceRef;

/// One axis of a sweep: the coordinate it varies and its values.
struct SweepAxis {
  /// Pose coordinate (x y z alpha beta gamma), "t" (a parametric trajectory's parameter),
  /// "point" (a listed trajectory) or the design parameter's label.
  std::string name;
  std::vector<double> values;  ///< SI (m, rad) for pose coordinates; as written otherwise
  std::vector<double> shown;   ///< the same in the case file's units (axis labels, CSV)
  std::string unit;            ///< unit of `shown` ("deg", "mm", "m", "-", ...)
};

/// A sweep-level check of a claim about a map (docs/case-format.md, "Sweep checks"). Each kind
/// reduces the map to one statistic; the check passes when it is ≤ tolerance, or, for a known
/// contradiction, inside [deviation_low, deviation_high].
/// The index columns of the sweep outputs that a sweep check may name, in the order of their
/// columns in sweep_columns() (crossval/sweep_results.hpp): the eigenvalue extremes of K, of its
/// translational and rotational blocks, the indices and the ASI and CSI integrands (Gu 2020).
enum class SweepIndex {
  eig_min,
  eig_max,
  eig_t_min,
  eig_t_max,
  eig_r_min,
  eig_r_max,
  ksi,
  tlsi,
  tasi,
  asi_integrand,
  csi_integrand,
};
inline constexpr int kSweepIndexCount = 11;

/// Name of an index column as written in case files and output headers ("eig_min", ...).
const char* to_string(SweepIndex i);
/// The index column named `name` (nullopt if there is none).
std::optional<SweepIndex> parse_sweep_index(const std::string& name);

/// The profile quantities of a design × trajectory sweep: the path average of ASI, CSI, TLSI,
/// TASI or KSI over the trajectory at each design value (Gu 2020 eqs 41–42), written
/// path_asi, ...
enum class ProfileQuantity { asi, csi, tlsi, tasi, ksi };
inline constexpr int kProfileQuantityCount = 5;

/// Name as written in case files ("path_asi", ...).
const char* to_string(ProfileQuantity q);
/// The profile quantity named `name` (nullopt if there is none).
std::optional<ProfileQuantity> parse_profile_quantity(const std::string& name);

/// A quantity of a sweep check, resolved at load: an index column, a profile quantity or a
/// case-file quantity (`q`), with its name as written.
struct SweepQuantity {
  std::string name;                        ///< as written ("K[1,1]", "eig_min", "path_ksi")
  Quantity q;                              ///< a case-file quantity, when neither below is set
  std::optional<SweepIndex> index;         ///< an index column
  std::optional<ProfileQuantity> profile;  ///< a profile quantity
  bool empty() const { return name.empty(); }
};

struct SweepCheckSpec {
  enum class Kind {
    /// max_p |q(p) − q(mirror p)| / max |q| with mirror p = p with `axis` negated (grid points
    /// whose mirror is not on the grid are skipped).
    symmetric,
    /// distance (in the axes' SI units, Euclidean over the grid axes) from the point where q is
    /// largest (extreme: max) or smallest (min) to the claimed location `at`.
    extreme_at,
    /// largest step against the trend along `axis`, relative to max |q| (0 = monotone).
    monotonic,
    /// max_p |q_model(p) − q_ref(p)| / |q_ref(p)| over the points where both are available.
    max_deviation,
    /// max_p |q(p) − q2(p)| / max |q|: two quantities of one model equal over the map (a
    /// symmetry between directions, e.g. k_x against k_y).
    equal_quantities,
    /// max_p q(p) / q2(p): q below q2 everywhere when < 1 (k_x below k_z over the map).
    less_than,
    /// max_p q(p) / q_other(p): this case's q below the same quantity of the same model in a
    /// sweep of another case over the same points (Zhang Fig 8: one mechanism against another).
    less_than_other,
    /// RVR = (max − min) / min × 100 (Gu 2020 eq 43) of a profile quantity (path_*) over the
    /// design values [%]; with `paper` (the paper's RVR [%]), |RVR − paper| / paper; with
    /// quantity2, RVR(q) / RVR(q2) (q varies less than q2 when < 1).
    rvr,
    /// distance along the design axis from the claimed location `at` to the nearest interior
    /// extremum of a profile quantity (a change of sign of its slope); when it has none, the
    /// swept span of the axis (no turning point anywhere in the range).
    turning_point,
  };
  std::string name;
  Kind kind = Kind::symmetric;
  std::string claim;  ///< the paper's claim in words
  std::string why;    ///< justification of the tolerance or band
  ModelKind model = ModelKind::analytic;
  /// The quantity checked: a case-file quantity ("K[1,1]", "d[2]", ...), an index column of the
  /// sweep outputs (eig_min, ksi, ...) or a profile quantity (path_*: the check then runs over
  /// the design axis of a design × trajectory sweep).
  SweepQuantity quantity;
  bool over_profile = false;           ///< quantity.profile is set
  SweepQuantity quantity2;             ///< equal_quantities, less_than, rvr: the other quantity
  std::optional<ModelKind> ref_model;  ///< max_deviation
  std::string other_file;   ///< less_than_other: the other case file (resolved against this one)
  std::string other_sweep;  ///< less_than_other: the sweep of the other case
  std::string axis;         ///< symmetric, monotonic
  int direction = 1;        ///< monotonic: +1 increasing, −1 decreasing
  bool maximum = true;      ///< extreme_at: max (true) or min
  std::vector<double> at;   ///< extreme_at: one value per axis, SI
  std::optional<double> paper;  ///< rvr: the paper's value [%]
  double tolerance = 0;
  bool expected_deviation = false;
  double deviation_low = 0, deviation_high = 0;
  std::string src_file;
  int src_line = 0;
  std::string src_field;
};

/// One point of a sweep.
struct SweepPointSpec {
  std::vector<int> grid;  ///< its index along each axis
  std::shared_ptr<const PoseSpec> pose;
  int design = -1;  ///< index into SweepSpec::design_cases, −1: the case itself
};

/// A sweep of a case.
struct SweepSpec {
  enum class Kind { grid, trajectory, design };
  std::string name;  ///< output folder <case>_sweep_<name>
  std::string title;
  Kind kind = Kind::grid;
  std::vector<SweepAxis> axes;  ///< grid: 1 or 2 axes; trajectory and design: 1
  std::vector<SweepPointSpec> points;
  /// True for a design sweep with a trajectory (axes: the design value, then t): each design
  /// value has a profile of path averages (sweep_profile).
  bool has_profile() const { return kind == Kind::design && axes.size() == 2; }
  /// Design sweeps: the case with the parameter set to each value (parsed like a variant).
  std::vector<std::shared_ptr<const Case>> design_cases;
  std::string design_parameter;  ///< what is changed, in words
  /// A point whose exact model's dimensionless stiffness (rotations scaled by the platform's
  /// radius) has a condition number above this is reported near a singularity (0: not checked).
  double singularity_condition = 0;
  std::vector<SweepCheckSpec> checks;
};

/// Name of a sweep kind ("grid", "trajectory", "design").
std::string to_string(SweepSpec::Kind k);

/// Name of a sweep-check kind.
std::string to_string(SweepCheckSpec::Kind k);

}  // namespace stiffx::crossval
