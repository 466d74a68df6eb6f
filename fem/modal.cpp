#include "fem/modal.hpp"

#include <Spectra/SymGEigsShiftSolver.h>
#include <dlfcn.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/constants.hpp"
#include "core/errors.hpp"
#include "fem/mass_assembly.hpp"

namespace stiffx::fem {
namespace {
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

/// OpenBLAS on one thread for its lifetime (looked up with dlsym as in fem/cholmod_solver.cpp; a
/// no-op with another BLAS). Lanczos does one single-right-hand-side solve per step: memory-bound
/// triangular solves, where OpenBLAS's second thread only adds its spin-wait. Measured
/// (bench/modal, 2.8e4 dofs, 20 modes, 2-core VM at load 9): Lanczos 1.65 s on one thread
/// against 8.8 s on two.
class SingleThreadBlas {
 public:
  SingleThreadBlas() {
    set_ = reinterpret_cast<void (*)(int)>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"));
    auto get = reinterpret_cast<int (*)()>(dlsym(RTLD_DEFAULT, "openblas_get_num_threads"));
    if (set_ == nullptr || get == nullptr) return;
    saved_ = get();
    set_(1);
  }
  ~SingleThreadBlas() {
    if (set_ != nullptr && saved_ > 0) set_(saved_);
  }
  SingleThreadBlas(const SingleThreadBlas&) = delete;
  SingleThreadBlas& operator=(const SingleThreadBlas&) = delete;

 private:
  void (*set_)(int) = nullptr;
  int saved_ = 0;
};

/// y = (K − σM)⁻¹ x with the factor in hand (Spectra's OpType for the shift-invert mode). The
/// factor is computed once before Lanczos starts; set_shift only confirms the shift.
class FactorSolveOp {
 public:
  using Scalar = double;
  FactorSolveOp(CholmodSolver& solver, Eigen::Index n, double sigma, int& n_ops)
      : solver_(&solver), n_(n), sigma_(sigma), n_ops_(&n_ops) {}
  Eigen::Index rows() const { return n_; }
  Eigen::Index cols() const { return n_; }
  void set_shift(double sigma) {
    // Checked in every build: a factor of K − σ'M used for another shift σ would give wrong modes.
    STIFFX_CHECK(
        sigma == sigma_, SolverError,
        "shift-invert asked for shift " << sigma << ", the factor is of K - " << sigma_ << " M");
  }
  void perform_op(const double* x_in, double* y_out) const {
    MatX b = Eigen::Map<const VecX>(x_in, n_);
    const MatX y = solver_->solve(b);
    Eigen::Map<VecX>(y_out, n_) = y.col(0);
    ++*n_ops_;
  }

 private:
  CholmodSolver* solver_;
  Eigen::Index n_;
  double sigma_;
  int* n_ops_;
};

/// y = M x (Spectra's BOpType).
class MassProductOp {
 public:
  using Scalar = double;
  explicit MassProductOp(const SparseMatrix& M) : M_(M) {}
  Eigen::Index rows() const { return M_.rows(); }
  Eigen::Index cols() const { return M_.cols(); }
  void perform_op(const double* x_in, double* y_out) const {
    Eigen::Map<VecX>(y_out, M_.rows()).noalias() = M_ * Eigen::Map<const VecX>(x_in, M_.cols());
  }

 private:
  const SparseMatrix& M_;
};

double inf_norm(const SparseMatrix& A) {
  VecX row = VecX::Zero(A.rows());
  for (int j = 0; j < A.outerSize(); ++j)
    for (SparseMatrix::InnerIterator it(A, j); it; ++it) row(it.row()) += std::abs(it.value());
  return A.rows() > 0 ? row.maxCoeff() : 0.0;
}

/// The reduced mass matrix, refused when no dof (or fewer than the modes asked) carries mass.
void reduce_mass(const Model& model, const ModalOptions& o, ModalData& data) {
  auto t0 = Clock::now();
  data.M_full = assemble_mass(model, data.dofs, o.mass);
  data.seconds.assemble_M = since(t0);
  t0 = Clock::now();
  data.M_reduced = reduce_matrix(data.reduction, data.M_full);
  data.seconds.reduce_M = since(t0);
  // A modal run needs mass: count the reduced dofs that carry any (the rank of M is at most that;
  // M is positive semi-definite, so a zero diagonal means a zero row).
  int n_massive = 0;
  for (int i = 0; i < data.n_reduced_dofs; ++i) n_massive += data.M_reduced.coeff(i, i) > 0 ? 1 : 0;
  STIFFX_CHECK(n_massive > 0, InputError,
               "modal: the model has no mass (every density and nodal mass is zero); give the "
               "materials a density or the platform a mass");
  STIFFX_CHECK(o.n_modes <= n_massive, InputError,
               "modal: " << o.n_modes << " modes asked but only " << n_massive
                         << " reduced dofs carry mass");
}

/// Assembles the reduced K and factors K − σM once. \return K (full storage, for residuals).
SparseMatrix factor_shifted_stiffness(const Model& model, const ModalOptions& o, ModalData& data) {
  data.solver.release();
  data.seconds.assemble_K = 0;
  build_reduced_pattern(model, data.dofs, data.reduction, data.assembly, o.n_threads);
  data.seconds.assemble_K =
      data.assembly.seconds +
      assemble_reduced_values(model, data.dofs, data.reduction, data.assembly, o.n_threads);
  SparseMatrix K = full_from_upper(data.assembly.K);
  UpperMatrix A_upper;
  if (o.shift != 0.0) {
    const SparseMatrix A = K - o.shift * data.M_reduced;
    A_upper = upper_of(A);
  } else {
    A_upper = data.assembly.K;
  }
  auto t0 = Clock::now();
  if (data.n_reduced_dofs >= o.node_ordering_min_dofs)
    data.solver.analyze(A_upper, node_groups(data.dofs, data.reduction));
  else
    data.solver.analyze(A_upper);
  data.seconds.analyze = since(t0);
  t0 = Clock::now();
  data.solver.factorize(A_upper);  // SolverError if K − σM is not positive definite
  data.seconds.factorize = since(t0);
  data.solver_stats = data.solver.stats();
  return K;
}

/// Few dofs carry mass (massless legs, a rigid platform): condense exactly onto them. With
/// A = K − σM and X = A⁻¹ E (E: the massive dofs' unit columns), A φ = μ M φ (μ = λ − σ)
/// becomes X_mm⁻¹ y = μ M_mm y on the massive dofs, and φ = μ X M_mm y.
void condensed_modes(const ModalOptions& o, const std::vector<int>& massive, ModalData& data,
                     VecX& lambda, MatX& Q) {
  const int n = data.n_reduced_dofs, k = static_cast<int>(massive.size()), nev = o.n_modes;
  MatX E = MatX::Zero(n, k);
  for (int j = 0; j < k; ++j) E(massive[j], j) = 1.0;
  const MatX X = data.solver.solve(E);
  data.n_operations = 1;
  MatX X_mm(k, k), M_mm(k, k);
  for (int a = 0; a < k; ++a)
    for (int b = 0; b < k; ++b) {
      X_mm(a, b) = 0.5 * (X(massive[a], b) + X(massive[b], a));
      M_mm(a, b) = data.M_reduced.coeff(massive[a], massive[b]);
    }
  Eigen::LLT<MatX> llt_x(X_mm);
  STIFFX_CHECK(llt_x.info() == Eigen::Success, SolverError,
               "modal: the condensed flexibility is not positive definite");
  MatX A_c = llt_x.solve(MatX::Identity(k, k));
  A_c = 0.5 * (A_c + A_c.transpose()).eval();
  STIFFX_CHECK(Eigen::LLT<MatX>(M_mm).info() == Eigen::Success, InputError,
               "modal: the mass on the dofs that carry any is singular (a rotation without "
               "inertia?)");
  const Eigen::GeneralizedSelfAdjointEigenSolver<MatX> eig(A_c, M_mm);
  STIFFX_CHECK(eig.info() == Eigen::Success, SolverError, "modal: condensed eigenproblem failed");
  lambda = eig.eigenvalues().head(nev).array() + o.shift;
  Q.resize(n, nev);
  for (int i = 0; i < nev; ++i)
    Q.col(i) = eig.eigenvalues()(i) * (X * (M_mm * eig.eigenvectors().col(i)));
}

/// Shift-invert Lanczos (Spectra) on the factor of K − σM.
void lanczos_modes(const ModalOptions& o, ModalData& data, VecX& lambda, MatX& Q) {
  const int n = data.n_reduced_dofs, nev = o.n_modes;
  const SingleThreadBlas one_thread;
  FactorSolveOp op(data.solver, n, o.shift, data.n_operations);
  MassProductOp bop(data.M_reduced);
  const int ncv = o.ncv > 0 ? std::min(n, o.ncv) : std::min(n, std::max(2 * nev + 1, nev + 20));
  Spectra::SymGEigsShiftSolver<FactorSolveOp, MassProductOp, Spectra::GEigsMode::ShiftInvert> eigs(
      op, bop, nev, ncv, o.shift);
  eigs.init();
  const Eigen::Index n_conv = eigs.compute(Spectra::SortRule::LargestMagn, o.max_iterations,
                                           o.tolerance, Spectra::SortRule::SmallestAlge);
  STIFFX_CHECK(eigs.info() == Spectra::CompInfo::Successful && n_conv >= nev, SolverError,
               "modal: Lanczos converged " << n_conv << " of " << nev << " modes in "
                                           << eigs.num_iterations() << " restarts");
  data.n_iterations = static_cast<int>(eigs.num_iterations());
  lambda = eigs.eigenvalues();
  Q = eigs.eigenvectors();
}

/// Mass-normalizes the modes and checks their residuals on the reduced system (the one solved)
/// and that none is a zero-stiffness mode.
void normalize_and_check(const SparseMatrix& K, const ModalOptions& o, const VecX& lambda, MatX& Q,
                         ModalData& data) {
  const int nev = o.n_modes;
  const double K_norm = inf_norm(K), M_norm = inf_norm(data.M_reduced);
  data.omega2.assign(nev, 0.0);
  data.frequency_hz.assign(nev, 0.0);
  data.residual.assign(nev, 0.0);
  data.relative_residual.assign(nev, 0.0);
  const double lambda_max = lambda.cwiseAbs().maxCoeff();
  for (int i = 0; i < nev; ++i) {
    VecX q = Q.col(i);
    const double mq = q.dot(data.M_reduced * q);
    STIFFX_CHECK(mq > 0, SolverError, "modal: mode " << i + 1 << " has no kinetic energy");
    q /= std::sqrt(mq);
    Q.col(i) = q;
    const double l = lambda(i);
    const VecX Mq = data.M_reduced * q;
    const VecX r = K * q - l * Mq;
    data.residual[i] = r.lpNorm<Eigen::Infinity>() /
                       ((K_norm + std::abs(l) * M_norm) * q.lpNorm<Eigen::Infinity>());
    // A rigid-body mode of a free structure has λ at the round-off of K (≤ 1e-8 of the first
    // elastic λ, tests/fem/modal_test.cpp): its relative residual means nothing; the backward
    // error above still gates it.
    const bool zero_mode = o.allow_zero_modes && std::abs(l) <= 1e-6 * lambda_max;
    data.relative_residual[i] = zero_mode ? 0.0 : r.norm() / (std::abs(l) * Mq.norm());
    STIFFX_CHECK(std::isfinite(data.relative_residual[i]) &&
                     data.relative_residual[i] <= o.relative_residual_tolerance,
                 SolverError,
                 "modal: mode " << i + 1 << " relative residual " << data.relative_residual[i]
                                << " exceeds " << o.relative_residual_tolerance);
    STIFFX_CHECK(std::isfinite(data.residual[i]) && data.residual[i] <= o.residual_tolerance,
                 SolverError,
                 "modal: mode " << i + 1 << " residual " << data.residual[i] << " exceeds "
                                << o.residual_tolerance);
    if (!o.allow_zero_modes)
      STIFFX_CHECK(l > o.zero_mode_tolerance * lambda_max, SingularStiffness,
                   "modal: mode " << i + 1 << " has omega^2 = " << l
                                  << " (zero stiffness: a mechanism the diagnosis missed)");
    data.omega2[i] = l;
    data.frequency_hz[i] = l > 0 ? std::sqrt(l) / (2 * kPi) : 0.0;
  }
}

}  // namespace

void compute_modes(const Model& model, const ModalOptions& o, ModalData& data) {
  const auto t_start = Clock::now();
  STIFFX_CHECK(o.n_modes >= 1, InputError, "modal: n_modes must be >= 1 (got " << o.n_modes << ")");
  STIFFX_CHECK(o.shift <= 0 && std::isfinite(o.shift), InputError,
               "modal: the shift must be <= 0 so that K - shift*M is positive definite (got "
                   << o.shift << ")");
  validate_model(model);
  auto t0 = Clock::now();
  data.mechanisms =
      o.diagnose_mechanisms ? diagnose_mechanisms(model, o.mechanism) : MechanismReport{};
  data.seconds.diagnose = since(t0);

  t0 = Clock::now();
  data.dofs = build_dof_map(model);
  const ConstraintSet set = build_model_constraints(model, data.dofs, data.mechanisms.idle);
  data.reduction = build_reduction(set);
  data.n_reduced_dofs = data.reduction.n_reduced;
  data.seconds.constraints = since(t0);
  const int n = data.n_reduced_dofs;
  STIFFX_CHECK(n > 0, InputError, "modal: every dof of the model is constrained");

  reduce_mass(model, o, data);
  const SparseMatrix K = factor_shifted_stiffness(model, o, data);

  t0 = Clock::now();
  data.n_operations = 0;
  VecX lambda;
  MatX Q;
  std::vector<int> massive;
  for (int i = 0; i < n; ++i)
    if (data.M_reduced.coeff(i, i) > 0) massive.push_back(i);
  const int k = static_cast<int>(massive.size());
  const int ncv_default = std::min(n, std::max(2 * o.n_modes + 1, o.n_modes + 20));
  const int dense_limit =
      o.dense_max_massive_dofs >= 0 ? o.dense_max_massive_dofs : ncv_default - 1;
  data.dense_condensation = k <= dense_limit && static_cast<double>(k) * n <= o.dense_max_entries;
  if (data.dense_condensation)
    condensed_modes(o, massive, data, lambda, Q);
  else
    lanczos_modes(o, data, lambda, Q);
  data.seconds.eigen = since(t0);

  normalize_and_check(K, o, lambda, Q, data);
  data.shapes = data.reduction.T * Q;
  if (o.sturm_check) {
    data.sturm = sturm_count(data, data.omega2, o.sturm_margin);
    check_sturm(data.sturm);
  }
  data.seconds.total = since(t_start);
}

void check_sturm(const SturmCount& s) {
  STIFFX_CHECK(
      !s.computed || s.passed(), SolverError,
      "modal: Sturm count: K - sigma M at sigma = "
          << s.sigma << " has " << s.negative << " negative pivots (eigenvalues below sigma)"
          << (s.zero > 0 ? " and " + std::to_string(s.zero) + " zero pivots" : std::string())
          << " but " << s.found << " modes were found below it: " << s.negative - s.found
          << " mode(s) missed below the last cluster");
}

SturmCount sturm_count(const ModalData& data, const std::vector<double>& omega2, double margin) {
  SturmCount s;
  if (omega2.empty()) return s;
  const double top = *std::max_element(omega2.begin(), omega2.end());
  if (!(top > 0)) return s;
  const SparseMatrix K = full_from_upper(data.assembly.K);
  // Eigenvalues of (K, M) below x, by the inertia of K − xM; and the modes found below x.
  const auto count = [&](double x, long& negative, int& found) {
    found = 0;
    for (double l : omega2) found += l < x ? 1 : 0;
    const SparseMatrix A = K - x * data.M_reduced;
    const Inertia in = ldl_inertia(upper_of(A));
    negative = in.negative;
    s.zero += in.zero;
    s.seconds += in.seconds;
  };
  s.sigma = top * (1 + margin);
  count(s.sigma, s.negative, s.found);
  s.computed = true;
  if (s.negative > s.found) {
    long negative_low = 0;
    int found_low = 0;
    count(top * (1 - margin), negative_low, found_low);
    s.missed = negative_low != found_low;
    if (!s.missed) s.cut_cluster_partners = s.negative - s.found;
  } else {
    s.missed = s.negative != s.found;
  }
  return s;
}

MatX effective_modal_masses(const Model& model, const ModalData& data, const Vec3& point) {
  const MatX R = rigid_body_modes(model, data.dofs, point);
  const MatX G = data.shapes.transpose() * (data.M_full * R);  // n_modes × 6 participation
  return G.cwiseProduct(G);
}

}  // namespace stiffx::fem
