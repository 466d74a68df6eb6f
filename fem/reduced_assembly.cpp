#include "fem/reduced_assembly.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <thread>

#include "core/errors.hpp"
#include "fem/assembly.hpp"
#include "fem/element/connector_spring.hpp"
#include "fem/huge_pages.hpp"
#include "fem/solid_assembly.hpp"

namespace stiffx::fem {
namespace {

using Clock = std::chrono::steady_clock;
using RowT = Eigen::SparseMatrix<double, Eigen::RowMajor>;

double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

int thread_count(int requested, std::size_t work_items) {
  if (requested > 0) return requested;
  // Threads pay off only above a few thousand elements (thread start ~50 µs, tet10 ~3 µs each).
  if (work_items < 4000) return 1;
  return static_cast<int>(std::clamp(std::thread::hardware_concurrency(), 1u, 8u));
}

/// Runs f(t, begin, end) on n_threads threads over [0, n) in equal slices; rethrows the first
/// exception.
template <class F>
void parallel_ranges(int n_threads, std::size_t n, F&& f) {
  if (n_threads <= 1 || n < 2) {
    f(0, std::size_t{0}, n);
    return;
  }
  std::vector<std::exception_ptr> errors(n_threads);
  std::vector<std::thread> pool;
  pool.reserve(n_threads);
  for (int t = 0; t < n_threads; ++t) {
    const std::size_t b = n * t / n_threads, e = n * (t + 1) / n_threads;
    pool.emplace_back([&, t, b, e] {
      try {
        f(t, b, e);
      } catch (...) {
        errors[t] = std::current_exception();
      }
    });
  }
  for (auto& th : pool) th.join();
  for (auto& err : errors)
    if (err) std::rethrow_exception(err);
}

/// Every element of the model behind one index: beams, connector springs, superelements, solids.
struct ElementSource {
  BeamProvider beams;
  ConnectorSpringProvider springs;
  SuperElementProvider supers;
  SolidProvider solids;
  int nb, nc, ns;

  ElementSource(const Model& model, const DofMap& dofs)
      : beams{model, dofs},
        springs{model, dofs},
        supers{model, dofs},
        solids(model, dofs),
        nb(beams.n_elements()),
        nc(springs.n_elements()),
        ns(supers.n_elements()) {}
  int size() const { return nb + nc + ns + solids.n_elements(); }
  void element(int g, std::vector<int>& d, Eigen::MatrixXd& Ke) const {
    if (g < nb)
      beams.element(g, d, Ke);
    else if (g < nb + nc)
      springs.element(g - nb, d, Ke);
    else if (g < nb + nc + ns)
      supers.element(g - nb - nc, d, Ke);
    else
      solids.element(g - nb - nc - ns, d, Ke);
  }
  /// Full dofs only (no element matrix for the solids).
  void dofs_of(int g, std::vector<int>& d, Eigen::MatrixXd& scratch) const {
    if (g < nb + nc + ns) {
      element(g, d, scratch);
      return;
    }
    const SolidElement& s = solids.model.solids[g - nb - nc - ns];
    const int n = n_solid_nodes(s.type);
    d.resize(3 * n);
    for (int a = 0; a < n; ++a)
      for (int i = 0; i < 3; ++i) d[3 * a + i] = solids.dofs.first_dof[s.nodes[a]] + i;
  }
};

/// Sorted distinct reduced dofs that full dofs `full` map to; sets `transformed` if any of them
/// is eliminated.
void reduced_dofs_of(const std::vector<int>& full, const Reduction& r, const RowT& Tr,
                     std::vector<int>& out, bool& transformed) {
  out.clear();
  transformed = false;
  for (int d : full) {
    const int q = r.reduced_of_full[d];
    if (q >= 0) {
      out.push_back(q);
      continue;
    }
    transformed = true;
    for (RowT::InnerIterator it(Tr, d); it; ++it) out.push_back(static_cast<int>(it.col()));
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
}

/// Adds the r×r matrix Kr (rows/columns in the order of the sorted reduced dofs `red`) to the
/// upper triangle of K. Every entry must be in the pattern.
void scatter_upper(const int* red, const int* local, int r, const Eigen::MatrixXd& Ke,
                   UpperMatrix& K) {
  const std::int64_t* cp = K.outerIndexPtr();
  const std::int64_t* ri = K.innerIndexPtr();
  double* v = K.valuePtr();
  for (int jj = 0; jj < r; ++jj) {
    const int c = red[jj], lj = local[jj];
    // The element's first row by bisection, the others by walking on (rows sorted, red ascending).
    std::int64_t p = std::lower_bound(ri + cp[c], ri + cp[c + 1], std::int64_t{red[0]}) - ri;
    for (int ii = 0; ii <= jj; ++ii) {
      const int row = red[ii];
      while (ri[p] != row) ++p;
      STIFFX_ASSERT(p < cp[c + 1]);
      v[p] += Ke(local[ii], lj);
    }
  }
}

// The sorted reduced dofs of every element (P.red_ptr, P.red_dofs) and whether the reduction
// transforms any of its dofs (P.transformed).
void element_reduced_dofs(const ElementSource& src, const Reduction& reduction, const RowT& Tr,
                          int n_el, ReducedPattern& P) {
  P.red_ptr.assign(n_el + 1, 0);
  P.red_dofs.clear();
  P.red_dofs.reserve(static_cast<std::size_t>(30) * P.n_solids + 12 * (src.nb + src.nc));
  advise_huge_pages(P.red_dofs.data(), P.red_dofs.capacity());
  P.transformed.assign(n_el, 0);
  {
    std::vector<int> full, red;
    Eigen::MatrixXd scratch;
    for (int g = 0; g < n_el; ++g) {
      src.dofs_of(g, full, scratch);
      bool tr = false;
      reduced_dofs_of(full, reduction, Tr, red, tr);
      P.transformed[g] = tr ? 1 : 0;
      P.red_dofs.insert(P.red_dofs.end(), red.begin(), red.end());
      P.red_ptr[g + 1] = static_cast<std::int64_t>(P.red_dofs.size());
    }
  }
}

// Incidence: reduced dof → elements (CSR: inc_ptr, inc), for the column-wise pattern pass.
void reduced_incidence(const ReducedPattern& P, int n_el, std::vector<std::int64_t>& inc_ptr,
                       std::vector<int>& inc) {
  const int n = P.n;
  inc_ptr.assign(n + 1, 0);
  for (int q : P.red_dofs) ++inc_ptr[q + 1];
  for (int i = 0; i < n; ++i) inc_ptr[i + 1] += inc_ptr[i];
  inc.reserve(P.red_dofs.size());
  advise_huge_pages(inc.data(), inc.capacity());  // before the first touch
  inc.resize(P.red_dofs.size());
  {
    std::vector<std::int64_t> fill(inc_ptr.begin(), inc_ptr.end() - 1);
    for (int g = 0; g < n_el; ++g)
      for (std::int64_t k = P.red_ptr[g]; k < P.red_ptr[g + 1]; ++k) inc[fill[P.red_dofs[k]]++] = g;
  }
}

// Column c of the upper triangle: ∪ over the elements at c of their reduced dofs ≤ c. One pass
// over contiguous column ranges, each thread collecting its rows (and its own marker), then
// the ranges are copied into place (P.K, values zero).
void upper_pattern(const std::vector<std::int64_t>& inc_ptr, const std::vector<int>& inc, int n_el,
                   int n_threads, ReducedPattern& P) {
  const int n = P.n;
  const int nt = thread_count(n_threads, static_cast<std::size_t>(n_el));
  std::vector<std::int64_t> col_ptr(n + 1, 0);
  std::vector<std::vector<int>> rows_of(nt);
  parallel_ranges(nt, static_cast<std::size_t>(n), [&](int t, std::size_t b, std::size_t e) {
    std::vector<int> mark(n, -1);
    std::vector<int>& rows = rows_of[t];
    rows.reserve((e - b) * 48);  // ~40 upper-triangle entries per tet10 dof column
    advise_huge_pages(rows.data(), rows.capacity());
    for (std::size_t cc = b; cc < e; ++cc) {
      const int c = static_cast<int>(cc);
      const std::size_t start = rows.size();
      for (std::int64_t k = inc_ptr[c]; k < inc_ptr[c + 1]; ++k) {
        const int g = inc[k];
        for (std::int64_t a = P.red_ptr[g]; a < P.red_ptr[g + 1]; ++a) {
          const int q = P.red_dofs[a];
          if (q > c) break;  // sorted
          if (mark[q] != c) {
            mark[q] = c;
            rows.push_back(q);
          }
        }
      }
      // A column no element touches still gets its diagonal slot (CHOLMOD then reports the zero
      // pivot; the mechanism diagnosis names it first).
      if (rows.size() == start) rows.push_back(c);
      std::sort(rows.begin() + static_cast<std::ptrdiff_t>(start), rows.end());
      col_ptr[cc + 1] = static_cast<std::int64_t>(rows.size() - start);
    }
  });
  for (int i = 0; i < n; ++i) col_ptr[i + 1] += col_ptr[i];
  UpperMatrix K(n, n);
  K.resizeNonZeros(col_ptr[n]);
  advise_huge_pages(K.innerIndexPtr(), static_cast<std::size_t>(K.nonZeros()));
  advise_huge_pages(K.valuePtr(), static_cast<std::size_t>(K.nonZeros()));
  std::copy(col_ptr.begin(), col_ptr.end(), K.outerIndexPtr());
  parallel_ranges(nt, static_cast<std::size_t>(n), [&](int t, std::size_t b, std::size_t) {
    std::copy(rows_of[t].begin(), rows_of[t].end(), K.innerIndexPtr() + col_ptr[b]);
    std::fill(K.valuePtr() + col_ptr[b], K.valuePtr() + col_ptr[b] + rows_of[t].size(), 0.0);
    std::vector<int>().swap(rows_of[t]);
  });
  P.K.swap(K);  // Eigen 3.4 SparseMatrix has no move assignment: operator= would deep-copy
}

// Colours: an element takes the lowest colour none of its reduced dofs has seen; colours run one
// after the other, their elements in parallel; elements that find no free colour (e.g. the
// many elements of one RBE2 face, which all touch its reference node) form the last, serial
// group. Every matrix entry thus gets its contributions in an order fixed by the pattern
// alone, whatever the thread count. (Contiguous element blocks, for cache locality, were
// tried: gmsh's element and node numbers are not spatially coherent, so no block had an
// interior.)
void colour_elements(int n_el, ReducedPattern& P) {
  const int n = P.n;
  constexpr int kColours = 63;
  const int n_groups = kColours + 1;
  std::vector<int> group(n_el, 0), count(n_groups + 1, 0);
  std::vector<std::uint64_t> used(n, 0);
  for (int g = 0; g < n_el; ++g) {
    std::uint64_t m = 0;
    for (std::int64_t a = P.red_ptr[g]; a < P.red_ptr[g + 1]; ++a) m |= used[P.red_dofs[a]];
    const std::uint64_t free = ~m & ((std::uint64_t{1} << kColours) - 1);
    int c = kColours;  // serial
    if (free != 0) {
      c = __builtin_ctzll(free);
      for (std::int64_t a = P.red_ptr[g]; a < P.red_ptr[g + 1]; ++a)
        used[P.red_dofs[a]] |= std::uint64_t{1} << c;
    }
    group[g] = c;
    ++count[c + 1];
  }
  P.group_ptr.assign(n_groups + 1, 0);
  for (int c = 0; c < n_groups; ++c) P.group_ptr[c + 1] = P.group_ptr[c] + count[c + 1];
  P.by_group.assign(n_el, 0);
  std::vector<int> fill(P.group_ptr.begin(), P.group_ptr.end() - 1);
  for (int g = 0; g < n_el; ++g) P.by_group[fill[group[g]]++] = g;
}

// Everything the pattern depends on (ReducedPattern::key): the dofs per node, each element's
// nodes (a connector's only when it has a spring: else it has no dofs), and T's pattern.
std::vector<std::int64_t> pattern_key(const Model& model, const DofMap& dofs, const Reduction& r) {
  std::vector<std::int64_t> key;
  key.reserve(dofs.n_node_dofs.size() + 3 * model.beams.size() + 3 * model.connectors.size() +
              11 * model.solids.size() + r.reduced_of_full.size() + 2 * r.T.nonZeros() + 16);
  auto mark = [&](std::size_t n) { key.push_back(-1 - static_cast<std::int64_t>(n)); };
  mark(dofs.n_node_dofs.size());
  key.insert(key.end(), dofs.n_node_dofs.begin(), dofs.n_node_dofs.end());
  mark(model.beams.size());
  for (const BeamElement& b : model.beams) key.insert(key.end(), {b.node_a, b.node_b});
  mark(model.connectors.size());
  for (const Connector& c : model.connectors)
    if (has_spring(c))
      key.insert(key.end(), {c.node_a, c.node_b});
    else
      key.push_back(-1);
  mark(model.superelements.size());
  for (const SuperElement& s : model.superelements) {
    mark(s.nodes.size());
    key.insert(key.end(), s.nodes.begin(), s.nodes.end());
  }
  mark(model.solids.size());
  for (const SolidElement& s : model.solids) {
    key.push_back(static_cast<std::int64_t>(s.type));
    key.insert(key.end(), s.nodes.begin(), s.nodes.begin() + n_solid_nodes(s.type));
  }
  mark(r.reduced_of_full.size());
  key.insert(key.end(), r.reduced_of_full.begin(), r.reduced_of_full.end());
  mark(static_cast<std::size_t>(r.T.nonZeros()));
  key.insert(key.end(), r.T.outerIndexPtr(), r.T.outerIndexPtr() + r.T.outerSize() + 1);
  key.insert(key.end(), r.T.innerIndexPtr(), r.T.innerIndexPtr() + r.T.nonZeros());
  return key;
}

}  // namespace

void build_reduced_pattern(const Model& model, const DofMap& dofs, const Reduction& reduction,
                           ReducedPattern& P, int n_threads) {
  const auto t0 = Clock::now();
  std::vector<std::int64_t> key = pattern_key(model, dofs, reduction);
  P.reused = !P.red_ptr.empty() && key == P.key;
  if (P.reused) {
    P.seconds = since(t0);
    return;
  }
  P.key.swap(key);
  const ElementSource src(model, dofs);
  const RowT Tr = reduction.T;
  const int n_el = src.size();
  P.n = reduction.n_reduced;
  P.n_beams = src.nb;
  P.n_connectors = src.nc;
  P.n_superelements = src.ns;
  P.n_solids = src.solids.n_elements();
  element_reduced_dofs(src, reduction, Tr, n_el, P);
  std::vector<std::int64_t> inc_ptr;
  std::vector<int> inc;
  reduced_incidence(P, n_el, inc_ptr, inc);
  upper_pattern(inc_ptr, inc, n_el, n_threads, P);
  colour_elements(n_el, P);
  P.seconds = since(t0);
}

double assemble_reduced_values(const Model& model, const DofMap& dofs, const Reduction& reduction,
                               ReducedPattern& P, int n_threads) {
  const auto t0 = Clock::now();
  const ElementSource src(model, dofs);
  STIFFX_CHECK(src.size() + 1 == static_cast<int>(P.red_ptr.size()) && src.nb == P.n_beams &&
                   src.nc == P.n_connectors && src.ns == P.n_superelements &&
                   P.n == reduction.n_reduced,
               InputError, "reduced assembly: the model's topology differs from its pattern's");
  const RowT Tr = reduction.T;
  UpperMatrix& K = P.K;
  std::fill(K.valuePtr(), K.valuePtr() + K.nonZeros(), 0.0);

  struct Scratch {
    std::vector<int> full, red, local;
    std::vector<std::pair<int, int>> order;
    Eigen::MatrixXd Ke, Te, Kr;
  };
  auto add_element = [&](int g, Scratch& s) {
    src.element(g, s.full, s.Ke);
    const int m = static_cast<int>(s.full.size());
    if (m == 0) return;
    if (!P.transformed[g]) {
      s.order.resize(m);
      for (int i = 0; i < m; ++i) s.order[i] = {reduction.reduced_of_full[s.full[i]], i};
      std::sort(s.order.begin(), s.order.end());
      s.red.resize(m);
      s.local.resize(m);
      for (int i = 0; i < m; ++i) {
        s.red[i] = s.order[i].first;
        s.local[i] = s.order[i].second;
      }
      scatter_upper(s.red.data(), s.local.data(), m, s.Ke, K);
      return;
    }
    // Kr = Teᵀ Ke Te over the element's reduced dofs R (sorted, as in the pattern).
    const int* R = P.red_dofs.data() + P.red_ptr[g];
    const int r = static_cast<int>(P.red_ptr[g + 1] - P.red_ptr[g]);
    if (r == 0) return;  // every dof clamped
    auto pos = [&](int q) { return static_cast<int>(std::lower_bound(R, R + r, q) - R); };
    s.Te.setZero(m, r);
    for (int i = 0; i < m; ++i) {
      const int q = reduction.reduced_of_full[s.full[i]];
      if (q >= 0) {
        s.Te(i, pos(q)) = 1.0;
        continue;
      }
      for (RowT::InnerIterator it(Tr, s.full[i]); it; ++it)
        s.Te(i, pos(static_cast<int>(it.col()))) += it.value();
    }
    s.Kr.noalias() = s.Te.transpose() * s.Ke * s.Te;
    s.local.resize(r);
    for (int i = 0; i < r; ++i) s.local[i] = i;
    scatter_upper(R, s.local.data(), r, s.Kr, K);
  };

  const int nt = thread_count(n_threads, static_cast<std::size_t>(src.size()));
  const int n_groups = static_cast<int>(P.group_ptr.size()) - 1;
  std::vector<Scratch> scratch(nt);
  // Colour by colour; small colours serially (a barrier per colour costs more than it saves,
  // and a preempted thread on a loaded machine stalls it).
  for (int grp = 0; grp < n_groups; ++grp) {
    const int b = P.group_ptr[grp], e = P.group_ptr[grp + 1];
    if (b == e) continue;
    const bool serial = grp == n_groups - 1 || e - b < 2000;
    parallel_ranges(serial ? 1 : nt, static_cast<std::size_t>(e - b),
                    [&](int t, std::size_t lo, std::size_t hi) {
                      for (std::size_t k = lo; k < hi; ++k)
                        add_element(P.by_group[b + k], scratch[t]);
                    });
  }
  return since(t0);
}

double symmetric_inf_norm(const UpperMatrix& U) {
  VecX row(U.rows());
  row.setZero();
  for (Eigen::Index j = 0; j < U.outerSize(); ++j)
    for (UpperMatrix::InnerIterator it(U, j); it; ++it) {
      row(it.row()) += std::abs(it.value());
      if (it.row() != j) row(j) += std::abs(it.value());
    }
  return U.rows() > 0 ? row.maxCoeff() : 0.0;
}

MatX symmetric_product(const UpperMatrix& U, const MatX& X) {
  STIFFX_CHECK(X.rows() == U.cols(), InputError,
               "symmetric_product: X has " << X.rows() << " rows, matrix " << U.cols());
  MatX Y = MatX::Zero(U.rows(), X.cols());
  for (Eigen::Index k = 0; k < X.cols(); ++k) {
    const double* x = X.col(k).data();
    double* y = Y.col(k).data();
    for (Eigen::Index j = 0; j < U.outerSize(); ++j) {
      double yj = 0;
      for (UpperMatrix::InnerIterator it(U, j); it; ++it) {
        const Eigen::Index i = it.row();
        yj += it.value() * x[i];
        if (i != j) y[i] += it.value() * x[j];
      }
      y[j] += yj;
    }
  }
  return Y;
}

SparseMatrix full_from_upper(const UpperMatrix& U) {
  std::vector<Triplet> t;
  t.reserve(2 * static_cast<std::size_t>(U.nonZeros()));
  for (Eigen::Index j = 0; j < U.outerSize(); ++j)
    for (UpperMatrix::InnerIterator it(U, j); it; ++it) {
      t.emplace_back(static_cast<int>(it.row()), static_cast<int>(j), it.value());
      if (it.row() != j)
        t.emplace_back(static_cast<int>(j), static_cast<int>(it.row()), it.value());
    }
  SparseMatrix A(U.rows(), U.cols());
  A.setFromTriplets(t.begin(), t.end());
  return A;
}

UpperMatrix upper_of(const SparseMatrix& A) {
  STIFFX_CHECK(A.rows() == A.cols(), InputError,
               "upper_of: matrix is " << A.rows() << "x" << A.cols() << ", not square");
  UpperMatrix U(A.rows(), A.cols());
  std::int64_t nnz = 0;
  for (Eigen::Index j = 0; j < A.outerSize(); ++j)
    for (SparseMatrix::InnerIterator it(A, j); it; ++it) nnz += it.row() <= j ? 1 : 0;
  U.resizeNonZeros(nnz);
  std::int64_t k = 0;
  U.outerIndexPtr()[0] = 0;
  for (Eigen::Index j = 0; j < A.outerSize(); ++j) {
    for (SparseMatrix::InnerIterator it(A, j); it; ++it) {
      if (it.row() > j) continue;  // Eigen keeps inner indices sorted
      U.innerIndexPtr()[k] = it.row();
      U.valuePtr()[k++] = it.value();
    }
    U.outerIndexPtr()[j + 1] = k;
  }
  return U;
}

}  // namespace stiffx::fem
