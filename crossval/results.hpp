#pragma once
/// \file
/// What a run computes, as plain data: per pose, every model's 6×6 K and C, the checks, the
/// attribution and the convergence study. This header sits below the builders (see
/// docs/architecture.md, "crossval layers": data): the writers and the CLI read results without
/// including any builder. The built FE models that the VTK and CalculiX writers need are held by
/// pointer to types declared in crossval/built_models.hpp.
#include <array>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "crossval/case.hpp"
#include "crossval/convergence.hpp"
#include "crossval/loaded_results.hpp"
#include "crossval/modal_results.hpp"
#include "crossval/model_kind.hpp"
#include "crossval/model_status.hpp"
#include "crossval/pose.hpp"

namespace stiffx::crossval {

struct AnalyticResult;
struct BeamModel;
struct SolidModel;
struct FeResult;

/// What to run.
struct RunOptions {
  /// Per ModelKind: every model but solid_condensed (a sweep's model: at a single pose it costs
  /// what the full solid costs, and equals it for fixed-length links).
  std::array<bool, kModelKindCount> models{true, true, true, true, true, false};
  MeshLevel mesh_level = MeshLevel::standard;  ///< discretisation of both FE models
  bool attribution = true;  ///< re-solve the beam model with each compliance source off
  /// Solve the solid model with distributing (RBE3) and rigid (RBE2) end faces on one mesh for
  /// the coupling row of the attribution. The mesh is the run's level coarsened by
  /// convergence_ratio (to keep the main job in budget; reused from the convergence study).
  bool coupling_attribution = true;
  /// Solid mesh convergence study: this many levels (0 = none, else ≥ 3) with size factors
  /// f · r^k, k = n−1 … 0, f the run's level factor and r = convergence_ratio, so the run's own
  /// mesh is the finest level (reused, not re-solved).
  int convergence_levels = 0;
  /// Constant refinement ratio of the target sizes [-]. 1.3 (Celik et al. 2008's lower bound)
  /// keeps the coarsest level of a default-level study at 0.51 d: gmsh's Delaunay fails on
  /// the thin-walled tubes of some cases at 0.675 d (ratio 1.5).
  double convergence_ratio = 1.3;
  /// Ceiling of the solid model's estimated memory (mesh, assembly and Cholesky factor) [bytes];
  /// a model above it is refused before meshing, with the estimate (solid_builder.hpp,
  /// estimate_solid_resources). 0 = no ceiling (library default; the CLI sets 80 % of RAM).
  double max_solid_memory_bytes = 0;
  /// Natural modes per FE model (crossval/stages/modal.hpp): −1 = the case's `modal.modes`
  /// (none without a `modal:` block), 0 = no modal analysis, N > 0 = N modes.
  int modes = -1;
  /// The loaded state (crossval/stages/loaded.hpp) at every pose of a case with `loaded:`; the
  /// what-if variants run without it.
  bool loaded = true;
  /// Keep the solid model in the PoseRun (for VTK output and the CalculiX deck).
  bool keep_solid_model = true;
  /// Progress callback (stage description); may be empty. The library never prints.
  std::function<void(const std::string&)> progress;

  /// True when model `m` is requested.
  bool wants(ModelKind m) const { return models[index_of(m)]; }
  /// Calls the progress callback, if any.
  void report(const std::string& stage) const {
    if (progress) progress(stage);
  }
};

/// Run-time self-checks of one model's 6×6 result (docs/outputs.md, "Self-checks"). Each value
/// is compared with its bound in SelfChecks::kBound*; a model that fails one is unavailable.
struct SelfChecks {
  /// max |K_twist − K| / max |K|: unit-twist path (Schur complement) against K = C⁻¹ of the
  /// unit-wrench path; NaN where not computed (the analytic model; the solid model, where it
  /// would cost a second factorization).
  double twist_path = std::numeric_limits<double>::quiet_NaN();
  double asymmetry = 0;  ///< max |X − Xᵀ| / max |X| of the raw result (C for FE, K analytic)
  double inverse = 0;    ///< max |K C − I|
  /// Normwise backward error ‖K q − f‖∞ / (‖K‖∞‖q‖∞ + ‖f‖∞) of the FE solve; NaN (analytic).
  double backward_error = std::numeric_limits<double>::quiet_NaN();
  std::string failure;  ///< empty when every bound holds, else what failed

  /// Both paths solve the same SPD system, so they differ by round-off amplified by cond(K);
  /// measured ≤ 1.9e-13 on every case in cases/ (beam model, default mesh, 2026-12-15). 1e-6
  /// flags a wrong elimination or a near-singular model, never round-off.
  static constexpr double kBoundTwistPath = 1e-6;
  /// FE: fem/platform_stiffness refuses C above 1e-8 already; the analytic K = Σ k w wᵀ is
  /// symmetric to rounding. Measured ≤ 2.2e-15 on every case. The same 1e-8 for both.
  static constexpr double kBoundAsymmetry = 1e-8;
  /// K = C⁻¹ (FE) or C = K⁻¹ (analytic) by LDLᵀ of a 6×6: error ~ cond(K)·ε; measured
  /// ≤ 1.4e-12 on every case (Song's cond(K) is the largest).
  static constexpr double kBoundInverse = 1e-6;
  /// Backward-stable Cholesky gives ~1e-16·√n (measured ≤ 3.4e-16 on every case, solid
  /// included); fem refuses above 1e-8 after refinement.
  static constexpr double kBoundBackwardError = 1e-8;
};

/// Fills `failure` of `s` from its values and bounds; returns true when every bound holds.
bool evaluate_self_checks(SelfChecks& s);

/// One model's 6×6 result about the reference point, base frame, SI.
struct ModelResult {
  ModelKind kind = ModelKind::analytic;
  /// Not requested, not applicable (not a failure of the run), ok, or failed, with the reason.
  ModelStatus status;
  /// K and C are valid (status ok).
  bool available() const { return status.ok(); }
  Mat6 K = Mat6::Zero();           ///< [N/m, N/rad, N·m/rad] blocks, maps (v; ω) to (f; m)
  Mat6 C = Mat6::Zero();           ///< C = K⁻¹
  int n_dofs = 0;                  ///< FE full dofs (0 for analytic)
  double seconds = 0;              ///< wall time to build and solve
  std::string mesh;                ///< discretisation ("8 Timoshenko elements per segment, ...")
  std::vector<std::string> notes;  ///< e.g. suppressed idle modes
  SelfChecks self_checks;          ///< run-time checks of K and C
};

/// A check's outcome.
struct CheckResult {
  const CheckSpec* spec = nullptr;
  bool evaluated = false;  ///< false when a model it needs is unavailable (counts as failed)
  /// A model the check needs was not requested (`--models`): reported as SKIP, counted apart,
  /// never a failure (docs/outputs.md, "Check kinds").
  bool skipped = false;
  double value = 0, reference = 0;
  double deviation = 0;         ///< |v − r| / |r|
  double signed_deviation = 0;  ///< (v − r) / |r| (the quantity an expected deviation bands)
  bool passed = false;
  std::string message;  ///< reason when not evaluated
  /// Failed: evaluated and outside its criterion, or not evaluated though its models were
  /// requested (an unavailable model fails the check).
  bool failed() const { return !passed && !skipped; }
};

/// What the paper's printed stiffness matrix says (Case::paper_matrix), at the pose it is
/// printed for: its spectrum, and the deflections under the pose's load with the spread that
/// the rounding of its print allows (docs/outputs.md, "Printed matrix").
struct PaperMatrixAnalysis {
  bool present = false;                ///< false: the case prints no matrix, or not for this pose
  Vec6 eigenvalues = Vec6::Zero();     ///< of the printed K, ascending (SI, mixed units)
  Vec6 leading_minors = Vec6::Zero();  ///< det of the leading k×k blocks, k = 1 … 6
  bool positive_definite = false;      ///< every leading minor > 0
  Twist deflection = Twist::Zero();    ///< K⁻¹ · load [m, rad]
  /// The print-rounding band: every entry K_ij (= K_ji) drawn uniformly within ±½ of its print
  /// resolution, `samples` times; per component of the deflection (then |dt|, |dr|), the
  /// 5 %, 50 % and 95 % points of the draws (nearest rank).
  int samples = 0;
  std::array<std::array<double, 8>, 3> band{};  ///< [p05, p50, p95][dx … dθz, |dt|, |dr|]
  double share_indefinite = 0;                  ///< of the draws, those not positive definite
};

/// The compliance sources of the attribution study, one row each.
enum class AttributionSource {
  link_shear,            ///< the links' Timoshenko shear (beam model)
  joint_compliance,      ///< the joints' finite springs (beam model)
  platform_flexibility,  ///< a beam-spider platform instead of the rigid one (beam model)
  face_couplings,        ///< the links' joint-face couplings, RBE2 against RBE3 (solid model)
};

/// The source as results.json and the reports name it ("link shear", ...).
const char* to_string(AttributionSource s);

/// Whether the analytic model carries the source (then it cannot explain the FE−analytic gap):
/// the joint springs always, the link shear when the case includes it (`analytic_shear`); never
/// a flexible platform or face couplings.
bool in_analytic_model(AttributionSource s, bool analytic_shear);

/// One row of the attribution study.
struct AttributionRow {
  AttributionSource source = AttributionSource::link_shear;  ///< compliance source switched off
  bool applicable = false;
  std::string note;       ///< why not applicable / what it means
  Mat6 K = Mat6::Zero();  ///< K with the source off (beam model; solid for the couplings)
  /// The model the row re-solves, and its K with every source on.
  ModelKind model = ModelKind::beam;
  Mat6 K_on = Mat6::Zero();
};

/// Everything computed for one case at one pose.
struct PoseRun {
  int index = 0;  ///< into Case::poses
  Placement placement;
  Wrench load = Wrench::Zero();  ///< applied wrench incl. platform gravity, about the ref. point
  std::array<ModelResult, kModelKindCount> models{};  ///< indexed by ModelKind; every kind
  std::shared_ptr<const AnalyticResult> analytic;     ///< the analytic model's rows
  std::shared_ptr<const BeamModel> beam_model;        ///< kept for VTK output
  std::shared_ptr<const FeResult> beam;
  std::shared_ptr<const SolidModel> solid_model;  ///< kept for VTK output and model.inp
  std::shared_ptr<const FeResult> solid;
  ConvergenceStudy convergence;             ///< solid mesh study (first pose only)
  std::vector<AttributionRow> attribution;  ///< beam rows every pose; solid row first pose
  PaperMatrixAnalysis paper_matrix;         ///< the printed matrix, at its pose
  std::vector<CheckResult> checks;          ///< the case's checks that belong to this pose
  std::shared_ptr<const PoseModal> modal;   ///< natural modes (first pose only), if asked
  /// The tangent stiffness and buckling under the case's preload (only with `loaded:`).
  std::shared_ptr<const PoseLoaded> loaded;

  /// The result of model `m`.
  const ModelResult& model(ModelKind m) const { return models[index_of(m)]; }
  /// The result of model `m`.
  ModelResult& model(ModelKind m) { return models[index_of(m)]; }
};

struct CaseRun;

/// A what-if variant's run (its first pose, its own checks).
struct VariantRun {
  const VariantSpec* spec = nullptr;
  std::shared_ptr<const CaseRun> run;
};

/// A check with where it was evaluated: "" (first pose), " @ <pose>" (a further pose) or
/// " [<variant>]" (a what-if variant). Names in JUnit and on the terminal are name + where.
struct LabelledCheck {
  const CheckResult* result = nullptr;
  std::string where;
  /// Wall time [s] of the model whose value the check reads, at the check's pose (0 when that
  /// model did not run): the time a JUnit testcase reports.
  double model_seconds = 0;
};

/// Everything computed for one case: one PoseRun per pose of Case::poses, in order, and one
/// VariantRun per what-if variant.
struct CaseRun {
  const Case* c = nullptr;
  std::vector<PoseRun> poses;
  std::vector<VariantRun> variants;
  double seconds = 0;

  /// The first pose (the one today's single-pose fields of results.json describe).
  const PoseRun& first() const { return poses.front(); }
  /// Every check of every pose, then of every variant, in order.
  std::vector<const CheckResult*> all_checks() const;
  /// The same checks with where each was evaluated.
  std::vector<LabelledCheck> labelled_checks() const;
};

/// One dof of one model in a comparison.
struct ComparisonRow {
  ModelKind model = ModelKind::analytic;
  int dof = 0;          ///< 0..5 = x y z θx θy θz
  double a = 0, b = 0;  ///< deflection of this case and of the other [m or rad]
  double ratio = 0;     ///< |a| / |b|
  ComparisonSpec::Relation expect = ComparisonSpec::Relation::none;
  bool judged = false;  ///< false for Relation::none
  bool agrees = false;  ///< the ratio satisfies the expected relation
};

/// A comparison of two case runs.
struct ComparisonResult {
  const ComparisonSpec* spec = nullptr;
  std::string case_a, case_b;  ///< case names
  std::string pose_a, pose_b;  ///< first-pose names
  Wrench load_a = Wrench::Zero(), load_b = Wrench::Zero();
  std::vector<ComparisonRow> rows;  ///< per model both runs have, 6 dofs each
};

/// Value of a quantity for a model at a pose (SI); see crossval/quantity.hpp.
double evaluate(const Quantity& q, const PoseRun& pose, ModelKind m);

}  // namespace stiffx::crossval
