#pragma once
/// \file
/// One case, end to end and without I/O: place the mechanism, build and solve every requested
/// model, evaluate the paper table, the checks and the attribution of the analytic-vs-FE gap.
/// Writing the results is crossval/report.hpp's job.
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "crossval/analytic_builder.hpp"
#include "crossval/beam_builder.hpp"
#include "crossval/case.hpp"
#include "crossval/pose.hpp"
#include "crossval/solid_builder.hpp"

namespace stiffx::crossval {

/// What to run.
struct RunOptions {
  std::vector<std::string> models{"analytic", "beam", "solid"};  ///< subset to build
  std::string mesh_level = "default";                            ///< quick | default | fine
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
  /// Keep the solid model in the CaseRun (for VTK output and the CalculiX deck).
  bool keep_solid_model = true;
  /// Progress callback (stage description); may be empty. The library never prints.
  std::function<void(const std::string&)> progress;
};

/// One model's 6×6 result about the reference point, base frame, SI.
struct ModelResult {
  std::string name;                ///< analytic | beam | solid
  bool available = false;          ///< false: not requested or not buildable in this version
  std::string status;              ///< why not available, or "ok"
  Mat6 K = Mat6::Zero();           ///< [N/m, N/rad, N·m/rad] blocks, maps (v; ω) to (f; m)
  Mat6 C = Mat6::Zero();           ///< C = K⁻¹
  int n_dofs = 0;                  ///< FE full dofs (0 for analytic)
  double seconds = 0;              ///< wall time to build and solve
  std::string mesh;                ///< mesh description ("8 Timoshenko elements per segment, ...")
  std::vector<std::string> notes;  ///< e.g. suppressed idle modes
  Vec6 pose = Vec6::Zero();        ///< solved platform coordinates (for pose[i] quantities)
};

/// A parsed quantity: K[i,j], C[i,j], 1/C[i,i], d[i] (deflection under the case wrench), |dt|
/// (norm of the translational deflection), |dr| (rotational), pose[i] (solved platform
/// coordinate x y z α β γ, model-independent). Indices 1-based in the syntax.
struct Quantity {
  enum class Kind { K, C, inv_C, d, d_trans_norm, d_rot_norm, pose };
  Kind kind = Kind::K;
  int i = 0, j = 0;  ///< 0-based
};

/// Parses the quantity syntax. \throws InputError (no file) on a malformed quantity.
Quantity parse_quantity(const std::string& q);

/// Value of a quantity for a model result (SI). `load` is the case wrench for deflections.
double evaluate(const Quantity& q, const ModelResult& m, const Wrench& load);

/// SI unit of a quantity ("N/m", "N*m/rad", "m", ...).
std::string unit_of(const Quantity& q);

/// A check's outcome.
struct CheckResult {
  const CheckSpec* spec = nullptr;
  bool evaluated = false;  ///< false when a model it needs is unavailable (counts as failed)
  double value = 0, reference = 0, deviation = 0;
  bool passed = false;
  std::string message;  ///< reason when not evaluated
};

/// One level of the solid mesh convergence study.
struct ConvergenceLevel {
  double size_factor = 0;  ///< h / d [-]
  int n_elements = 0;      ///< tet10 elements
  int n_dofs = 0;          ///< full dofs
  double h_eff = 0;        ///< representative size (V / n_elements)^(1/3) [m] (Celik et al. 2008)
  double seconds = 0;      ///< build + solve wall time [s]
  Vec6 K_ii = Vec6::Zero();
  Vec6 inv_C_ii = Vec6::Zero();
  Mat6 K = Mat6::Zero();  ///< the level's full K (RBE2 end faces)
};

/// Richardson extrapolation and GCI of one quantity on the three finest levels (Roache; the
/// procedure of Celik et al. 2008, J. Fluids Eng. 130, 078001, for non-constant ratios).
struct ConvergenceEstimate {
  bool valid = false;       ///< false: oscillatory or converged to round-off (see note)
  std::string note;         ///< e.g. "oscillatory convergence"
  double r21 = 0, r32 = 0;  ///< refinement ratios h2/h1, h3/h2 (1 = finest)
  double order = 0;         ///< observed order p
  double extrapolated = 0;  ///< φ_ext
  double gci_fine = 0;      ///< GCI of the finest level, Fs = 1.25, order p_gci (relative)
  /// Order used in the GCI: min(p, formal order) (Roache's conservative choice when the observed
  /// order exceeds the formal one, i.e. the coarse level is not yet asymptotic).
  double p_gci = 0;
  double e_a21 = 0;  ///< |φ1 − φ2| / |φ1|
};

/// Richardson / GCI for values phi[0..2] on levels with sizes h[0..2], coarse to fine.
/// \param formal_order the discretisation's formal order of convergence of phi (tet10
///        stiffness: 4, twice the displacement order in energy) caps the order in the GCI.
ConvergenceEstimate richardson_gci(const double h[3], const double phi[3], double formal_order = 4);

/// One row of the attribution study.
struct AttributionRow {
  std::string source;  ///< compliance source switched off
  bool applicable = false;
  std::string note;       ///< why not applicable / what it means
  Mat6 K = Mat6::Zero();  ///< K with the source off (beam model; solid for the couplings)
  /// The model the row re-solves ("beam" or "solid"), and its K with every source on.
  std::string model = "beam";
  Mat6 K_on = Mat6::Zero();
};

/// Everything computed for one case at one pose.
struct CaseRun {
  const Case* c = nullptr;
  Placement placement;
  std::map<std::string, ModelResult> models;  ///< always holds analytic, beam, solid entries
  std::optional<AnalyticResult> analytic;
  std::optional<BeamModel> beam_model;  ///< kept for VTK output
  std::optional<BeamResult> beam;
  std::optional<SolidModel> solid_model;  ///< kept for VTK output and model.inp
  std::optional<SolidResult> solid;
  std::vector<ConvergenceLevel> convergence;          ///< coarse to fine
  std::vector<ConvergenceEstimate> convergence_K_ii;  ///< per dof (6) when ≥ 3 levels
  std::string convergence_note;                       ///< what was run, or why not
  std::vector<CheckResult> checks;
  std::vector<AttributionRow> attribution;
  Wrench load = Wrench::Zero();  ///< applied wrench incl. platform gravity, about the ref. point
  double seconds = 0;
};

/// Runs one case at its first pose.
/// \throws InputError for pose problems, SingularStiffness for a mechanism (beam model).
CaseRun run_case(const Case& c, const RunOptions& opt = {});

/// Relative deviation |v − r| / |r| (absolute when |r| < 1e-300).
double relative_deviation(double v, double r);

}  // namespace stiffx::crossval
