#include "fem/cholmod_solver.hpp"

#include <cholmod.h>
#include <dlfcn.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <mutex>

#include "core/errors.hpp"
#include "fem/huge_pages.hpp"
#include "fem/reduced_assembly.hpp"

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

/// FNV-1a of the pattern (order, column pointers, row indices): identifies the analyzed pattern
/// without keeping a copy of it.
std::uint64_t pattern_hash(const UpperMatrix& U) {
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&h](std::uint64_t x) {
    h ^= x;
    h *= 1099511628211ull;
  };
  mix(static_cast<std::uint64_t>(U.cols()));
  const std::int64_t* cp = U.outerIndexPtr();
  for (Eigen::Index j = 0; j <= U.cols(); ++j) mix(static_cast<std::uint64_t>(cp[j]));
  const std::int64_t* ri = U.innerIndexPtr();
  for (std::int64_t k = 0; k < U.nonZeros(); ++k) mix(static_cast<std::uint64_t>(ri[k]));
  return h;
}

/// CHOLMOD's view of U (no copy; CHOLMOD only reads it).
cholmod_sparse view_of(const UpperMatrix& U) {
  STIFFX_CHECK(U.rows() == U.cols() && U.isCompressed(), SolverError,
               "CHOLMOD: matrix is " << U.rows() << "x" << U.cols() << " or not compressed");
  cholmod_sparse s;
  std::memset(&s, 0, sizeof(s));
  s.nrow = s.ncol = static_cast<size_t>(U.cols());
  s.nzmax = static_cast<size_t>(U.nonZeros());
  s.p = const_cast<std::int64_t*>(U.outerIndexPtr());
  s.i = const_cast<std::int64_t*>(U.innerIndexPtr());
  s.x = const_cast<double*>(U.valuePtr());
  s.stype = 1;  // symmetric, upper triangle stored
  s.itype = CHOLMOD_LONG;
  s.xtype = CHOLMOD_REAL;
  s.dtype = CHOLMOD_DOUBLE;
  s.sorted = 1;
  s.packed = 1;
  return s;
}
static_assert(sizeof(SuiteSparse_long) == sizeof(std::int64_t), "CHOLMOD long is 64-bit");

// CHOLMOD's allocations (above all the factor: 0.75 GB at 1.6e5 dofs, ~6 GB at 7e5) go through
// SuiteSparse_config. On this VM a first-touch 4 kB page fault costs 6–30 µs, i.e. seconds per
// factorization, so blocks of 8 MB and more are 2 MB-aligned and advised as transparent huge
// pages (512× fewer faults). Everything is still freed by free().
constexpr std::size_t kHugeBlock = std::size_t{8} << 20;
void* thp_malloc(std::size_t n) {
  if (n < kHugeBlock) return std::malloc(n);
  void* p = nullptr;
  if (posix_memalign(&p, std::size_t{2} << 20, n) != 0) return nullptr;
  advise_huge_pages(static_cast<char*>(p), n);
  return p;
}
void* thp_calloc(std::size_t count, std::size_t size) {
  if (size != 0 && count > SIZE_MAX / size) return nullptr;
  const std::size_t n = count * size;
  if (n < kHugeBlock) return std::calloc(count, size);
  void* p = thp_malloc(n);
  if (p != nullptr) std::memset(p, 0, n);
  return p;
}
void* thp_realloc(void* p, std::size_t n) {
  void* q = std::realloc(p, n);
  if (q != nullptr && n >= kHugeBlock) advise_huge_pages(static_cast<char*>(q), n);
  return q;
}
// OpenBLAS's thread count, set at run time when the BLAS behind libblas.so is OpenBLAS (looked up
// with dlsym, so any other BLAS still links and runs, with its own threading).
using SetThreads = void (*)(int);
using GetThreads = int (*)();
SetThreads openblas_set_threads() {
  static const SetThreads f =
      reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"));
  return f;
}
GetThreads openblas_get_threads() {
  static const GetThreads f =
      reinterpret_cast<GetThreads>(dlsym(RTLD_DEFAULT, "openblas_get_num_threads"));
  return f;
}

// The count OpenBLAS had before a small factorization left it on one thread (0: none).
std::atomic<int>& pending_restore() {
  static std::atomic<int> n{0};
  return n;
}

/// The BLAS thread count for CHOLMOD's calls, for its lifetime: n = 1 for a small factorization
/// (and its solves), else (n <= 0) the count as it is. With `leave`, a small call leaves
/// OpenBLAS on one thread (CholmodSolver::Options::leave_blas_single_threaded) and a large one
/// restores the count it had. A no-op without OpenBLAS.
class BlasThreads {
 public:
  BlasThreads(int n, bool leave) {
    if (openblas_set_threads() == nullptr || openblas_get_threads() == nullptr) return;
    const int current = openblas_get_threads()();
    if (n != 1) {
      if (current == 1 && pending_restore() > 1)
        openblas_set_threads()(pending_restore().exchange(0));
      return;
    }
    if (current == 1) return;
    if (leave) {
      pending_restore() = current;
    } else {
      saved_ = current;
    }
    openblas_set_threads()(1);
  }
  ~BlasThreads() {
    if (saved_ > 0) openblas_set_threads()(saved_);
  }
  BlasThreads(const BlasThreads&) = delete;
  BlasThreads& operator=(const BlasThreads&) = delete;

 private:
  int saved_ = 0;
};

void install_huge_page_allocator() {
  static std::once_flag once;
  std::call_once(once, [] {
    SuiteSparse_config.malloc_func = thp_malloc;
    SuiteSparse_config.calloc_func = thp_calloc;
    SuiteSparse_config.realloc_func = thp_realloc;
    SuiteSparse_config.free_func = std::free;
  });
}
}  // namespace

struct CholmodSolver::Impl {
  cholmod_common common;
  cholmod_factor* L = nullptr;
  long n = -1;
  long nnz = -1;
  std::uint64_t hash = 0;
  bool factorized = false;
  CholmodStats stats;
  Options options;

  Impl() {
    install_huge_page_allocator();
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

  bool same_pattern(const UpperMatrix& U) const {
    return L != nullptr && U.cols() == n && U.nonZeros() == nnz && pattern_hash(U) == hash;
  }

  /// METIS ordering of the group graph, expanded to dofs (groups in METIS order, dofs of a group
  /// ascending).
  std::vector<SuiteSparse_long> group_ordering(const UpperMatrix& U,
                                               const std::vector<int>& group) {
    const long m = U.cols();
    STIFFX_CHECK(static_cast<long>(group.size()) == m, SolverError,
                 "CHOLMOD: " << group.size() << " dof groups for a matrix of order " << m);
    int n_groups = 0;
    for (int g : group) {
      STIFFX_CHECK(g >= 0, SolverError, "CHOLMOD: negative dof group");
      n_groups = std::max(n_groups, g + 1);
    }
    // Dofs of each group.
    std::vector<SuiteSparse_long> gp(n_groups + 1, 0), gd(m);
    for (int g : group) ++gp[g + 1];
    for (int g = 0; g < n_groups; ++g) gp[g + 1] += gp[g];
    {
      std::vector<SuiteSparse_long> fill(gp.begin(), gp.end() - 1);
      for (long d = 0; d < m; ++d) gd[fill[group[d]]++] = d;
    }
    // Upper pattern of the group graph: every stored entry (i ≤ j) of U links group(i) and
    // group(j); it goes to column max(group) with row min(group).
    std::vector<std::vector<SuiteSparse_long>> adj(n_groups);
    for (long j = 0; j < m; ++j) {
      const long gj = group[j];
      for (std::int64_t k = U.outerIndexPtr()[j]; k < U.outerIndexPtr()[j + 1]; ++k) {
        const long gi = group[U.innerIndexPtr()[k]];
        if (gi == gj) continue;
        adj[std::max(gi, gj)].push_back(std::min(gi, gj));
      }
    }
    std::vector<SuiteSparse_long> cp(n_groups + 1, 0), ri;
    for (int g = 0; g < n_groups; ++g) {
      auto& a = adj[g];
      std::sort(a.begin(), a.end());
      a.erase(std::unique(a.begin(), a.end()), a.end());
      ri.insert(ri.end(), a.begin(), a.end());
      ri.push_back(g);  // diagonal (METIS ignores it)
      std::vector<SuiteSparse_long>().swap(a);
      cp[g + 1] = static_cast<SuiteSparse_long>(ri.size());
    }
    std::vector<double> x(ri.size(), 1.0);
    cholmod_sparse G;
    std::memset(&G, 0, sizeof(G));
    G.nrow = G.ncol = static_cast<size_t>(n_groups);
    G.nzmax = ri.size();
    G.p = cp.data();
    G.i = ri.data();
    G.x = x.data();
    G.stype = 1;
    G.itype = CHOLMOD_LONG;
    G.xtype = CHOLMOD_PATTERN;
    G.dtype = CHOLMOD_DOUBLE;
    G.sorted = 1;
    G.packed = 1;
    std::vector<SuiteSparse_long> gperm(n_groups);
    const int ok = cholmod_l_metis(&G, nullptr, 0, 0, gperm.data(), &common);
    STIFFX_CHECK(
        ok && common.status >= CHOLMOD_OK, SolverError,
        "CHOLMOD METIS ordering of the node graph failed (status " << common.status << ")");
    std::vector<SuiteSparse_long> perm;
    perm.reserve(m);
    for (SuiteSparse_long g : gperm)
      for (SuiteSparse_long k = gp[g]; k < gp[g + 1]; ++k) perm.push_back(gd[k]);
    return perm;
  }

  void analyze(const UpperMatrix& U, const std::vector<int>& group) {
    const auto t0 = std::chrono::steady_clock::now();
    if (L) cholmod_l_free_factor(&L, &common);
    factorized = false;
    cholmod_sparse A = view_of(U);
    if (group.empty()) {
      common.nmethods = 0;  // CHOLMOD's default strategy
      L = cholmod_l_analyze(&A, &common);
    } else {
      std::vector<SuiteSparse_long> perm = group_ordering(U, group);
      common.nmethods = 1;
      common.method[0].ordering = CHOLMOD_GIVEN;
      L = cholmod_l_analyze_p(&A, perm.data(), nullptr, 0, &common);
      common.nmethods = 0;
    }
    STIFFX_CHECK(L != nullptr && common.status >= CHOLMOD_OK, SolverError,
                 "CHOLMOD analyze failed (status " << common.status << ")");
    n = U.cols();
    nnz = U.nonZeros();
    hash = pattern_hash(U);
    stats.analyze_seconds = seconds_since(t0);
    stats.n_analyze++;
    stats.n = static_cast<int>(n);
    stats.nnz_A = static_cast<long>(nnz);
    stats.nnz_L = common.lnz;
    stats.flops = common.fl;
    stats.ordering = group.empty() ? ordering_name(common.method[common.selected].ordering)
                                   : "METIS (node graph)";
  }
};

CholmodSolver::CholmodSolver() : impl_(std::make_unique<Impl>()) {}
CholmodSolver::~CholmodSolver() = default;
CholmodSolver::CholmodSolver(CholmodSolver&&) noexcept = default;
CholmodSolver& CholmodSolver::operator=(CholmodSolver&&) noexcept = default;

void CholmodSolver::analyze(const SparseMatrix& A) {
  impl_->analyze(upper_of(A), {});
}

void CholmodSolver::analyze(const UpperMatrix& U, const std::vector<int>& dof_group) {
  impl_->analyze(U, dof_group);
}

void CholmodSolver::factorize(const SparseMatrix& A) {
  factorize(upper_of(A));
}

void CholmodSolver::factorize(const UpperMatrix& U) {
  Impl& s = *impl_;
  if (!s.same_pattern(U)) s.analyze(U, {});
  const auto t0 = std::chrono::steady_clock::now();
  cholmod_sparse view = view_of(U);
  // Small factorizations run their BLAS on one thread (see CholmodSolver::Options).
  const BlasThreads blas(s.stats.flops < s.options.single_thread_below_flops ? 1 : 0,
                         s.options.leave_blas_single_threaded);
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
  b.nrow = static_cast<size_t>(B.rows());
  b.ncol = static_cast<size_t>(B.cols());
  b.nzmax = b.nrow * b.ncol;
  b.d = b.nrow;
  b.x = const_cast<double*>(B.data());  // CHOLMOD reads B only
  b.xtype = CHOLMOD_REAL;
  b.dtype = CHOLMOD_DOUBLE;
  // The solve of a factorization that ran on one BLAS thread runs on one too: with the default
  // threads its triangular solves changed the RBE3 attribution's K at 2e-13 between 1 and 2
  // threads, and a one-thread factorization is small enough that one thread costs nothing.
  const BlasThreads blas(s.stats.flops < s.options.single_thread_below_flops ? 1 : 0,
                         s.options.leave_blas_single_threaded);
  cholmod_dense* x = cholmod_l_solve(CHOLMOD_A, s.L, &b, &s.common);
  STIFFX_CHECK(x != nullptr, SolverError,
               "CHOLMOD solve failed (status " << s.common.status << ")");
  MatX X = Eigen::Map<const MatX>(static_cast<const double*>(x->x), B.rows(), B.cols());
  cholmod_l_free_dense(&x, &s.common);
  s.stats.solve_seconds = seconds_since(t0);
  return X;
}

void restore_blas_threads() {
  if (openblas_set_threads() == nullptr || openblas_get_threads() == nullptr) return;
  const int n = pending_restore().exchange(0);
  if (n > 1 && openblas_get_threads()() == 1) openblas_set_threads()(n);
}

void CholmodSolver::release() {
  Impl& s = *impl_;
  if (s.L) cholmod_l_free_factor(&s.L, &s.common);
  s.L = nullptr;
  s.factorized = false;
  s.n = s.nnz = -1;
}

Inertia ldl_inertia(const UpperMatrix& U) {
  const auto t0 = std::chrono::steady_clock::now();
  install_huge_page_allocator();
  cholmod_common c;
  cholmod_l_start(&c);
  c.print = 0;
  c.error_handler = nullptr;
  c.supernodal = CHOLMOD_SIMPLICIAL;  // LDLᵀ exists only as a simplicial factor in CHOLMOD 3.0
  c.final_ll = 0;
  cholmod_sparse A = view_of(U);
  cholmod_factor* L = cholmod_l_analyze(&A, &c);
  const int ok = L != nullptr && cholmod_l_factorize(&A, L, &c);
  // NOT_POSDEF is expected here (an indefinite matrix): for LDLᵀ CHOLMOD raises it only for a
  // zero pivot, counted below. Anything else is a failure.
  const bool failed = !ok || (c.status < CHOLMOD_OK) || L == nullptr || L->is_ll || L->is_super;
  Inertia in;
  if (!failed) {
    const auto* p = static_cast<const SuiteSparse_long*>(L->p);
    const auto* x = static_cast<const double*>(L->x);
    // Simplicial LDLᵀ: D(j) sits in the first (diagonal) entry of column j (cholmod_core.h).
    for (std::size_t j = 0; j < L->n; ++j) {
      const double d = x[p[j]];
      if (d < 0)
        ++in.negative;
      else if (d > 0)
        ++in.positive;
      else
        ++in.zero;  // zero or NaN
    }
    // At a zero pivot CHOLMOD may stop (L->minor < n): the columns after it are not counted.
    if (L->minor < L->n) in.zero += static_cast<long>(L->n - L->minor);
  }
  const int status = c.status;
  if (L) cholmod_l_free_factor(&L, &c);
  cholmod_l_finish(&c);
  STIFFX_CHECK(!failed, SolverError, "CHOLMOD LDL' factorization failed (status " << status << ")");
  in.seconds = seconds_since(t0);
  return in;
}

bool CholmodSolver::has_pattern_of(const SparseMatrix& A) const {
  if (impl_->L == nullptr || A.rows() != impl_->n || A.cols() != impl_->n) return false;
  return impl_->same_pattern(upper_of(A));
}

bool CholmodSolver::has_pattern_of(const UpperMatrix& U) const {
  return impl_->same_pattern(U);
}

void CholmodSolver::set_options(const Options& options) {
  impl_->options = options;
}

bool CholmodSolver::factorized() const {
  return impl_->factorized;
}
const CholmodStats& CholmodSolver::stats() const {
  return impl_->stats;
}

}  // namespace stiffx::fem
