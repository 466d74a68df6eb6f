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

namespace stiffx::crossval {

/// What to run.
struct RunOptions {
  std::vector<std::string> models{"analytic", "beam", "solid"};  ///< subset to build
  std::string mesh_level = "default";                            ///< quick | default | fine
  bool attribution = true;  ///< re-solve the beam model with each compliance source off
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

/// One row of the attribution study.
struct AttributionRow {
  std::string source;  ///< compliance source switched off
  bool applicable = false;
  std::string note;       ///< why not applicable / what it means
  Mat6 K = Mat6::Zero();  ///< beam K with the source off
};

/// Everything computed for one case at one pose.
struct CaseRun {
  const Case* c = nullptr;
  Placement placement;
  std::map<std::string, ModelResult> models;  ///< always holds analytic, beam, solid entries
  std::optional<AnalyticResult> analytic;
  std::optional<BeamModel> beam_model;  ///< kept for VTK output
  std::optional<BeamResult> beam;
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
