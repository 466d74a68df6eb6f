#include "fem/platform_stiffness.hpp"

#include <chrono>
#include <cmath>

#include "core/errors.hpp"
#include "core/spatial.hpp"
#include "fem/assembly.hpp"

namespace stiffx::fem {

namespace {
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

/// Diagnosis, constraints, assembly and factorization shared by both entry points. Returns the
/// reduced stiffness (upper triangle, held in data.assembly).
const UpperMatrix& prepare(const Model& model, const PlatformStiffnessOptions& options,
                           int reference_node, PlatformStiffnessData& data) {
  validate_model(model);
  auto t0 = Clock::now();
  MechanismOptions mo = options.mechanism;
  if (mo.reference_node < 0) mo.reference_node = reference_node;
  data.mechanisms =
      options.diagnose_mechanisms ? diagnose_mechanisms(model, mo) : MechanismReport{};
  data.seconds.diagnose = since(t0);

  t0 = Clock::now();
  data.dofs = build_dof_map(model);
  const ConstraintSet set = build_model_constraints(model, data.dofs, data.mechanisms.idle);
  data.reduction = build_reduction(set);
  data.seconds.constraints = since(t0);
  data.n_full_dofs = data.reduction.n_full;
  data.n_reduced_dofs = data.reduction.n_reduced;
  STIFFX_CHECK(data.n_reduced_dofs > 0, InputError,
               "every dof of the model is constrained; nothing to solve");

  // The previous factor is dropped before the new matrix is built: peak memory is one factor.
  data.solver_inner.release();
  build_reduced_pattern(model, data.dofs, data.reduction, data.assembly, options.n_threads);
  data.seconds.pattern = data.assembly.seconds;
  data.seconds.assemble =
      assemble_reduced_values(model, data.dofs, data.reduction, data.assembly, options.n_threads);
  const UpperMatrix& K = data.assembly.K;

  data.reused_analysis = data.solver.has_pattern_of(K);
  if (!data.reused_analysis) {
    data.solver.release();
    t0 = Clock::now();
    if (data.n_reduced_dofs >= options.node_ordering_min_dofs)
      data.solver.analyze(K, node_groups(data.dofs, data.reduction));
    else
      data.solver.analyze(K);
    data.seconds.analyze = since(t0);
  } else {
    data.seconds.analyze = 0;
  }
  t0 = Clock::now();
  data.solver.factorize(K);
  data.seconds.factorize = since(t0);
  data.solver_stats = data.solver.stats();
  return K;
}

/// Solves K Q = Tᵀ F, checks the residual, returns U = T Q.
MatX solve_full(const UpperMatrix& K, const MatX& F_full, const PlatformStiffnessOptions& options,
                PlatformStiffnessData& data) {
  const auto t0 = Clock::now();
  const MatX F = data.reduction.T.transpose() * F_full;
  MatX Q = data.solver.solve(F);
  data.refinement_steps = 0;
  // Normwise backward error ‖K q − f‖∞ / (‖K‖∞ ‖q‖∞ + ‖f‖∞): what a backward-stable Cholesky
  // bounds by a small multiple of machine epsilon whatever cond(K) is. The plain ‖K q − f‖/‖f‖
  // grows with cond(K) and has a rounding floor (a tet10 + RBE3 model stalls at 2e-8).
  const double K_norm = symmetric_inf_norm(K);
  const auto residual_of = [&](const MatX& Qc, MatX& R) {
    R = F - symmetric_product(K, Qc);
    double r = 0;
    for (int j = 0; j < F.cols(); ++j) {
      const double scale =
          K_norm * Qc.col(j).lpNorm<Eigen::Infinity>() + F.col(j).lpNorm<Eigen::Infinity>();
      if (scale > 0) r = std::max(r, R.col(j).lpNorm<Eigen::Infinity>() / scale);
    }
    return r;
  };
  MatX R;
  double res = residual_of(Q, R);
  // Cholesky is backward stable, but its residual relative to ‖f‖ grows with cond(K): tet10 links
  // with rigid end-face ties reach cond ~1e10. Iterative refinement with the factor already in
  // hand (one extra multi-RHS solve each) restores the residual instead of loosening the check.
  for (int step = 0; step < options.max_refinement_steps && res > options.residual_tolerance;
       ++step) {
    Q += data.solver.solve(R);
    res = residual_of(Q, R);
    ++data.refinement_steps;
  }
  data.seconds.solve = since(t0);
  data.solver_stats = data.solver.stats();
  data.residual = res;
  STIFFX_CHECK(std::isfinite(res) && res <= options.residual_tolerance, SolverError,
               "solve residual " << res << " exceeds " << options.residual_tolerance
                                 << " (ill-conditioned or nearly singular model)");
  return data.reduction.T * Q;
}
}  // namespace

void compute_platform_stiffness(const Model& model, int reference_node,
                                const PlatformStiffnessOptions& options,
                                PlatformStiffnessData& data) {
  const auto t_start = Clock::now();
  STIFFX_CHECK(reference_node >= 0 && reference_node < static_cast<int>(model.nodes.size()) &&
                   model.nodes[reference_node].n_dofs == 6,
               InputError, "reference node " << reference_node << " is not a 6-DOF node");
  data.reference_node = reference_node;
  data.reference_point = model.nodes[reference_node].x;
  const UpperMatrix& K_upper = prepare(model, options, reference_node, data);
  const int r0 = data.dofs.first_dof[reference_node];

  MatX F_full = MatX::Zero(data.n_full_dofs, 6);
  for (int i = 0; i < 6; ++i) F_full(r0 + i, i) = 1.0;
  data.displacements = solve_full(K_upper, F_full, options, data);
  data.C = data.displacements.middleRows(r0, 6);

  data.asymmetry_C = relative_asymmetry(data.C);
  STIFFX_CHECK(
      data.asymmetry_C <= options.symmetry_tolerance, SolverError,
      "platform compliance is not symmetric (relative asymmetry " << data.asymmetry_C << ")");
  data.C = 0.5 * (data.C + data.C.transpose()).eval();
  Eigen::LLT<Mat6> llt(data.C);
  STIFFX_CHECK(llt.info() == Eigen::Success, SolverError,
               "platform compliance is not positive definite");
  data.K = llt.solve(Mat6::Identity());
  data.K = 0.5 * (data.K + data.K.transpose()).eval();

  data.K_twist.setZero();
  data.twist_path_deviation = 0;
  if (options.twist_path) {
    const auto t0 = Clock::now();
    // Unit twists of the reference node with all other dofs free: K_rr − K_ro K_oo⁻¹ K_or.
    std::vector<int> r(6);
    for (int i = 0; i < 6; ++i) {
      r[i] = data.reduction.reduced_of_full[r0 + i];
      STIFFX_CHECK(r[i] >= 0, InputError,
                   "twist path: dof " << i << " of reference node " << reference_node
                                      << " is eliminated by a constraint; use a master node");
    }
    const int n = data.n_reduced_dofs;
    std::vector<int> o_of(n, -1);
    for (int i = 0; i < 6; ++i) o_of[r[i]] = -2;
    int n_o = 0;
    std::vector<Triplet> so, sr;
    for (int i = 0; i < n; ++i)
      if (o_of[i] == -1) so.emplace_back(i, n_o++, 1.0);
    for (int i = 0; i < 6; ++i) sr.emplace_back(r[i], i, 1.0);
    SparseMatrix S_o(n, n_o), S_r(n, 6);
    S_o.setFromTriplets(so.begin(), so.end());
    S_r.setFromTriplets(sr.begin(), sr.end());
    const SparseMatrix K = full_from_upper(K_upper);
    const SparseMatrix KS_r = K * S_r;
    const Mat6 K_rr = MatX(SparseMatrix(S_r.transpose()) * KS_r);
    Mat6 K_tw = K_rr;
    if (n_o > 0) {
      const SparseMatrix K_oo = SparseMatrix(S_o.transpose()) * (K * S_o);
      const MatX K_or = MatX(SparseMatrix(S_o.transpose()) * KS_r);
      if (!data.solver_inner.has_pattern_of(K_oo)) data.solver_inner.analyze(K_oo);
      data.solver_inner.factorize(K_oo);
      const MatX X = data.solver_inner.solve(K_or);
      K_tw -= K_or.transpose() * X;
    }
    data.K_twist = 0.5 * (K_tw + K_tw.transpose());
    data.twist_path_deviation =
        (data.K_twist - data.K).cwiseAbs().maxCoeff() / data.K.cwiseAbs().maxCoeff();
    data.seconds.twist_path = since(t0);
  }
  data.seconds.total = since(t_start);
}

MatX compute_static_response(const Model& model, const MatX& f_full,
                             const PlatformStiffnessOptions& options, PlatformStiffnessData& data) {
  const auto t_start = Clock::now();
  const UpperMatrix& K = prepare(model, options, -1, data);
  STIFFX_CHECK(f_full.rows() == data.n_full_dofs, InputError,
               "static response: load has " << f_full.rows() << " rows, model has "
                                            << data.n_full_dofs << " dofs");
  MatX U = solve_full(K, f_full, options, data);
  data.seconds.total = since(t_start);
  return U;
}

}  // namespace stiffx::fem
