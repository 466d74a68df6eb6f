#include "fem/cholmod_solver.hpp"

#include <cholmod.h>

#include <chrono>
#include <cstring>

#include "core/errors.hpp"

namespace stiffx::fem {

namespace {
double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
const char* ordering_name(int o) {
  switch (o) {
    case CHOLMOD_NATURAL:
      return "natural";
    case CHOLMOD_GIVEN:
      return "given";
    case CHOLMOD_AMD:
      return "AMD";
    case CHOLMOD_METIS:
      return "METIS";
    case CHOLMOD_NESDIS:
      return "NESDIS";
    case CHOLMOD_COLAMD:
      return "COLAMD";
    case CHOLMOD_POSTORDERED:
      return "postordered";
  }
  return "?";
}
}  // namespace

struct CholmodSolver::Impl {
  cholmod_common common;
  cholmod_factor* L = nullptr;
  // Upper triangle of the analyzed pattern (CSC, 64-bit indices), kept to check reuse and to
  // hand CHOLMOD the values without reallocating.
  std::vector<SuiteSparse_long> col_ptr, row_idx;
  std::vector<double> values;
  long n = -1;
  bool factorized = false;
  CholmodStats stats;

  Impl() {
    cholmod_l_start(&common);
    common.print = 0;  // the library never prints; errors become exceptions
    common.error_handler = nullptr;
    common.supernodal = CHOLMOD_SUPERNODAL;
    common.final_ll = 1;  // keep L Lᵀ (not LDLᵀ)
  }
  ~Impl() {
    if (L) cholmod_l_free_factor(&L, &common);
    cholmod_l_finish(&common);
  }

  /// Copies the upper triangle of A into (col_ptr, row_idx, values); returns true if the pattern
  /// equals the stored one (only checked when `compare`).
  bool load_upper(const SparseMatrix& A, bool compare) {
    STIFFX_CHECK(A.rows() == A.cols(), SolverError,
                 "CHOLMOD: matrix is " << A.rows() << "x" << A.cols() << ", not square");
    const long m = A.cols();
    std::vector<SuiteSparse_long> cp(m + 1, 0), ri;
    std::vector<double> v;
    ri.reserve(A.nonZeros() / 2 + m);
    v.reserve(A.nonZeros() / 2 + m);
    for (long j = 0; j < m; ++j) {
      for (SparseMatrix::InnerIterator it(A, j); it; ++it) {
        if (it.row() > j) continue;
        ri.push_back(it.row());
        v.push_back(it.value());
      }
      cp[j + 1] = static_cast<SuiteSparse_long>(ri.size());
    }
    bool same = compare && m == n && cp == col_ptr && ri == row_idx;
    col_ptr.swap(cp);
    row_idx.swap(ri);
    values.swap(v);
    n = m;
    return same;
  }

  cholmod_sparse view() {
    cholmod_sparse s;
    std::memset(&s, 0, sizeof(s));
    s.nrow = s.ncol = static_cast<size_t>(n);
    s.nzmax = values.size();
    s.p = col_ptr.data();
    s.i = row_idx.data();
    s.x = values.data();
    s.stype = 1;  // symmetric, upper triangle stored
    s.itype = CHOLMOD_LONG;
    s.xtype = CHOLMOD_REAL;
    s.dtype = CHOLMOD_DOUBLE;
    s.sorted = 1;  // Eigen keeps inner indices sorted
    s.packed = 1;
    return s;
  }

  void do_analyze() {
    const auto t0 = std::chrono::steady_clock::now();
    if (L) cholmod_l_free_factor(&L, &common);
    factorized = false;
    cholmod_sparse A = view();
    L = cholmod_l_analyze(&A, &common);
    STIFFX_CHECK(L != nullptr && common.status >= CHOLMOD_OK, SolverError,
                 "CHOLMOD analyze failed (status " << common.status << ")");
    stats.analyze_seconds = seconds_since(t0);
    stats.n_analyze++;
    stats.n = static_cast<int>(n);
    stats.nnz_A = static_cast<long>(values.size());
    stats.nnz_L = common.lnz;
    stats.flops = common.fl;
    stats.ordering = ordering_name(common.method[common.selected].ordering);
  }
};

CholmodSolver::CholmodSolver() : impl_(std::make_unique<Impl>()) {}
CholmodSolver::~CholmodSolver() = default;
CholmodSolver::CholmodSolver(CholmodSolver&&) noexcept = default;
CholmodSolver& CholmodSolver::operator=(CholmodSolver&&) noexcept = default;

void CholmodSolver::analyze(const SparseMatrix& A) {
  impl_->load_upper(A, false);
  impl_->do_analyze();
}

void CholmodSolver::factorize(const SparseMatrix& A) {
  Impl& s = *impl_;
  const bool same = s.L != nullptr && s.load_upper(A, true);
  if (!same) {
    if (s.L == nullptr) s.load_upper(A, false);
    s.do_analyze();
  }
  const auto t0 = std::chrono::steady_clock::now();
  cholmod_sparse view = s.view();
  const int ok = cholmod_l_factorize(&view, s.L, &s.common);
  s.stats.factorize_seconds = seconds_since(t0);
  s.stats.n_factorize++;
  STIFFX_CHECK(ok && s.common.status != CHOLMOD_OUT_OF_MEMORY, SolverError,
               "CHOLMOD factorize failed (status " << s.common.status << ")");
  STIFFX_CHECK(s.common.status != CHOLMOD_NOT_POSDEF, SolverError,
               "CHOLMOD: matrix not positive definite (leading minor of order "
                   << s.L->minor << " of " << s.n << ")");
  s.stats.supernodal = s.L->is_super != 0;
  s.factorized = true;
}

MatX CholmodSolver::solve(const MatX& B) {
  Impl& s = *impl_;
  STIFFX_CHECK(s.factorized, SolverError, "CholmodSolver::solve called before factorize");
  STIFFX_CHECK(B.rows() == s.n, SolverError,
               "CholmodSolver::solve: right-hand side has " << B.rows() << " rows, matrix " << s.n);
  const auto t0 = std::chrono::steady_clock::now();
  cholmod_dense b;
  std::memset(&b, 0, sizeof(b));
  MatX Bc = B;  // CHOLMOD does not modify B, but takes a non-const pointer
  b.nrow = static_cast<size_t>(B.rows());
  b.ncol = static_cast<size_t>(B.cols());
  b.nzmax = b.nrow * b.ncol;
  b.d = b.nrow;
  b.x = Bc.data();
  b.xtype = CHOLMOD_REAL;
  b.dtype = CHOLMOD_DOUBLE;
  cholmod_dense* x = cholmod_l_solve(CHOLMOD_A, s.L, &b, &s.common);
  STIFFX_CHECK(x != nullptr, SolverError,
               "CHOLMOD solve failed (status " << s.common.status << ")");
  MatX X = Eigen::Map<const MatX>(static_cast<const double*>(x->x), B.rows(), B.cols());
  cholmod_l_free_dense(&x, &s.common);
  s.stats.solve_seconds = seconds_since(t0);
  return X;
}

bool CholmodSolver::has_pattern_of(const SparseMatrix& A) const {
  const Impl& s = *impl_;
  if (s.L == nullptr || A.rows() != s.n || A.cols() != s.n) return false;
  std::size_t k = 0;
  for (long j = 0; j < A.cols(); ++j) {
    if (static_cast<std::size_t>(s.col_ptr[j]) != k) return false;
    for (SparseMatrix::InnerIterator it(A, j); it; ++it) {
      if (it.row() > j) continue;
      if (k >= s.row_idx.size() || s.row_idx[k] != it.row()) return false;
      ++k;
    }
  }
  return k == s.row_idx.size();
}

bool CholmodSolver::factorized() const {
  return impl_->factorized;
}
const CholmodStats& CholmodSolver::stats() const {
  return impl_->stats;
}

}  // namespace stiffx::fem
