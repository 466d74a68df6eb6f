#include "crossval/stages/models.hpp"

#include <Eigen/LU>
#include <chrono>
#include <cstdio>
#include <sstream>

#include "core/errors.hpp"
#include "crossval/analytic_builder.hpp"
#include "crossval/beam_builder.hpp"
#include "crossval/condensed_builder.hpp"
#include "crossval/paper_matrix.hpp"
#include "crossval/paper_method_builder.hpp"
#include "crossval/solid_builder.hpp"

namespace stiffx::crossval {

double wall_seconds() {
  using clock = std::chrono::steady_clock;
  return std::chrono::duration<double>(clock::now().time_since_epoch()).count();
}

namespace {

double relative_asymmetry(const Mat6& X) {
  return (X - X.transpose()).cwiseAbs().maxCoeff() / X.cwiseAbs().maxCoeff();
}

double inverse_error(const Mat6& K, const Mat6& C) {
  return (K * C - Mat6::Identity()).cwiseAbs().maxCoeff();
}

// The self-check values of an FE result (its bounds are applied by apply_self_checks).
SelfChecks fe_self_checks(const FeResult& r) {
  SelfChecks s;
  if (r.twist_path) s.twist_path = r.twist_path_deviation;
  s.asymmetry = r.asymmetry_C;
  s.inverse = inverse_error(r.K, r.C);
  s.backward_error = r.backward_error;
  return s;
}

// The fields every FE model reports, from its solve started at wall time t0; then its
// self-checks. `mesh` describes the discretisation.
void fill_fe_result(ModelResult& m, const FeResult& r, double t0, const std::string& mesh) {
  m.status = ModelStatus::success();
  m.K = r.K;
  m.C = r.C;
  m.n_dofs = r.n_dofs;
  m.seconds = wall_seconds() - t0;
  m.mesh = mesh;
  for (const auto& s : r.idle_modes) m.notes.push_back("idle mode suppressed: " + s);
  m.self_checks = fe_self_checks(r);
}

std::string fmt_resolution(double v) {
  std::ostringstream os;
  os.precision(3);
  os << v;
  return os.str();
}

}  // namespace

Mat6 inverse_spd(const Mat6& K) {
  Eigen::LDLT<Mat6> ldlt(K);
  Mat6 C = ldlt.solve(Mat6::Identity());
  return 0.5 * (C + C.transpose());
}

void compute_analytic_model(const Case& c, const RunOptions& opt, PoseRun& pose) {
  opt.report("analytic model");
  const double t = wall_seconds();
  AnalyticOptions ao;
  ao.shear = c.analytic.shear;
  auto a = std::make_shared<AnalyticResult>(build_analytic(c, pose.placement, ao));
  ModelResult& m = pose.model(ModelKind::analytic);
  m.status = ModelStatus::success();
  m.K = a->K;
  m.C = inverse_spd(m.K);
  m.seconds = wall_seconds() - t;
  m.mesh = "screw-theory limb wrench systems (" + std::to_string(a->jacobian.rows.size()) +
           " Jacobian rows)";
  m.notes.push_back(ao.shear ? "links: Timoshenko (shear included)"
                             : "links: Euler-Bernoulli (shear neglected, as in the papers)");
  m.self_checks.asymmetry = relative_asymmetry(a->K);
  m.self_checks.inverse = inverse_error(m.K, m.C);
  apply_self_checks(m);
  pose.analytic = std::move(a);
}

void compute_paper_method_model(const Case& c, const RunOptions& opt, PoseRun& pose) {
  ModelResult& m = pose.model(ModelKind::paper_method);
  if (c.analytic.paper_method == PaperMethod::none) {
    m.status = ModelStatus::not_applicable("the case names no paper method");
    return;
  }
  opt.report("paper method");
  const double t = wall_seconds();
  const PaperMethodResult r = build_paper_method(c, pose.placement);
  m.status = ModelStatus::success();
  m.K = r.K;
  m.C = inverse_spd(m.K);
  m.seconds = wall_seconds() - t;
  m.mesh = r.description;
  m.self_checks.asymmetry = relative_asymmetry(m.K);
  m.self_checks.inverse = inverse_error(m.K, m.C);
  apply_self_checks(m);
}

void compute_paper_matrix_model(const Case& c, const RunOptions& opt, PoseRun& pose) {
  ModelResult& m = pose.model(ModelKind::paper_matrix);
  if (!c.paper_matrix) {
    m.status = ModelStatus::not_applicable("the case prints no stiffness matrix");
    return;
  }
  const PaperMatrixSpec& spec = *c.paper_matrix;
  if (spec.pose != pose.index) {
    m.status = ModelStatus::not_applicable(
        "printed for pose '" + c.poses.at(static_cast<std::size_t>(spec.pose)).name + "' only");
    return;
  }
  opt.report("the paper's printed matrix");
  const double t = wall_seconds();
  pose.paper_matrix = analyse_paper_matrix(spec, pose.load);
  m.status = ModelStatus::success();
  m.K = spec.K;
  // Not inverse_spd: the printed matrix need not be positive definite (Song's eq 21 is not).
  m.C = Eigen::FullPivLU<Mat6>(spec.K).inverse();
  m.seconds = wall_seconds() - t;
  m.mesh = "as printed in " + spec.where + " (resolution " + fmt_resolution(spec.resolution) +
           " SI, " + std::to_string(spec.samples) + " draws of the print-rounding band)";
  if (!pose.paper_matrix.positive_definite)
    m.notes.push_back("the printed matrix is not positive definite (smallest eigenvalue " +
                      fmt_resolution(pose.paper_matrix.eigenvalues[0]) + ")");
  m.self_checks.asymmetry = relative_asymmetry(m.K);
  m.self_checks.inverse = inverse_error(m.K, m.C);
  apply_self_checks(m);
}

void compute_beam_model(const Case& c, const RunOptions& opt, PoseRun& pose) {
  fem::PlatformStiffnessData data;
  compute_beam_model(c, opt, pose, data);
}

void compute_beam_model(const Case& c, const RunOptions& opt, PoseRun& pose,
                        fem::PlatformStiffnessData& data, bool twist_path) {
  opt.report("beam FE model");
  const double t = wall_seconds();
  BeamOptions bo;
  bo.elements_per_segment = beam_elements_per_segment(c.mesh, opt.mesh_level);
  auto bm = std::make_shared<BeamModel>(build_beam_model(c, pose.placement, bo));
  fem::PlatformStiffnessOptions so;
  so.twist_path = twist_path;
  auto r = std::make_shared<FeResult>(solve_beam(*bm, data, so));
  ModelResult& m = pose.model(ModelKind::beam);
  fill_fe_result(m, *r, t,
                 std::to_string(bo.elements_per_segment) + " Timoshenko elements per segment, " +
                     std::to_string(bm->model.beams.size()) + " beams, " +
                     std::to_string(bm->model.connectors.size()) + " connectors");
  apply_self_checks(m);
  pose.beam_model = std::move(bm);
  pose.beam = std::move(r);
}

fem::PlatformStiffnessData sweep_workspace() {
  fem::PlatformStiffnessData data;
  fem::CholmodSolver::Options so;
  so.leave_blas_single_threaded = true;
  data.solver.set_options(so);
  data.solver_inner.set_options(so);
  return data;
}

void compute_solid_model(const Case& c, const RunOptions& opt, PoseRun& pose) {
  ModelResult& m = pose.model(ModelKind::solid);
  try {
    opt.report(std::string("solid FE model (") + to_string(opt.mesh_level) + " mesh)");
    const double t = wall_seconds();
    SolidOptions so;
    so.level = opt.mesh_level;
    if (opt.max_solid_memory_bytes > 0) {
      // Refused before gmsh allocates anything (docs/architecture.md, "Input validation": a size of
      // 0.01 d meshed without end).
      const SolidEstimate est =
          estimate_solid_resources(c, pose.placement, solid_size_factor_of(c, so));
      if (est.memory_bytes > opt.max_solid_memory_bytes) {
        std::ostringstream os;
        os << "estimated " << est.describe() << " at h = " << solid_size_factor_of(c, so)
           << " d exceeds the limit of " << opt.max_solid_memory_bytes / 1e9
           << " GB (--max-memory; mesh.solid_size in the case sets h)";
        throw InputError(os.str());
      }
    }
    auto sm = std::make_shared<SolidModel>(build_solid_model(c, pose.placement, so));
    fem::PlatformStiffnessData data;
    auto r = std::make_shared<FeResult>(solve_solid(*sm, data));
    std::ostringstream mesh;
    mesh << sm->n_elements << " tet10 elements, " << sm->n_nodes << " nodes, h = " << sm->h_max
         << " m (" << sm->size_factor << " d), RBE2 end faces, " << sm->model.connectors.size()
         << " connectors";
    fill_fe_result(m, *r, t, mesh.str());
    if (sm->n_straightened_elements > 0)
      m.notes.push_back(std::to_string(sm->n_straightened_elements) +
                        " curved tet10 made straight-edged (invalid Jacobian)");
    apply_self_checks(m);
    pose.solid_model = std::move(sm);
    pose.solid = std::move(r);
  } catch (const Error& e) {
    m.status = ModelStatus::failed("solid model not built: " + with_places(c, e.what()));
  }
}

void compute_solid_condensed_model(const Case& c, const RunOptions& opt, PoseRun& pose) {
  SuperElementCache cache;
  fem::PlatformStiffnessData data;
  compute_solid_condensed_model(c, opt, pose, cache, data, true, 0.0);
}

void compute_solid_condensed_model(const Case& c, const RunOptions& opt, PoseRun& pose,
                                   SuperElementCache& cache, fem::PlatformStiffnessData& data,
                                   bool twist_path, double length_step) {
  ModelResult& m = pose.model(ModelKind::solid_condensed);
  try {
    opt.report(std::string("condensed solid model (") + to_string(opt.mesh_level) + " mesh)");
    const double t = wall_seconds();
    CondensedOptions co;
    co.level = opt.mesh_level;
    co.length_step = length_step;
    const CondensedSolidModel cm = build_condensed_model(c, pose.placement, cache, co);
    fem::PlatformStiffnessOptions so;
    so.twist_path = twist_path;
    const FeResult r = solve_condensed(cm, data, so);
    // snprintf, not a stream: this runs per sweep point on every worker, and constructing a
    // stream takes the locale's lock.
    char mesh[256];
    std::snprintf(mesh, sizeof mesh,
                  "%zu superelements (%d exact, %d length-adjusted by up to %.3g m) condensed from "
                  "tet10 at h = %.3g d, RBE2 end faces, %zu connectors",
                  cm.model.superelements.size(), cm.n_exact, cm.n_length_adjusted,
                  cm.max_length_change, cm.size_factor, cm.model.connectors.size());
    fill_fe_result(m, r, t, mesh);
    apply_self_checks(m);
  } catch (const Error& e) {
    m.status = ModelStatus::failed("condensed solid model not built: " + with_places(c, e.what()));
  }
}

void apply_self_checks(ModelResult& m) {
  if (evaluate_self_checks(m.self_checks)) return;
  m.status = ModelStatus::failed("failed its self-checks: " + m.self_checks.failure);
}

}  // namespace stiffx::crossval
