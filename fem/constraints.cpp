#include "fem/constraints.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/errors.hpp"
#include "core/spatial.hpp"
#include "fem/solid_assembly.hpp"

namespace stiffx::fem {

namespace {
/// Sorts terms by dof and merges duplicates. Zero coefficients are kept on purpose: which terms
/// exist must depend on the topology only, not on the pose, so that the sparsity pattern of
/// Tᵀ K T (and CHOLMOD's symbolic analysis) survives a pose change.
void compress(std::vector<MpcTerm>& terms) {
  std::sort(terms.begin(), terms.end(),
            [](const MpcTerm& a, const MpcTerm& b) { return a.dof < b.dof; });
  std::vector<MpcTerm> out;
  for (const MpcTerm& t : terms) {
    if (!out.empty() && out.back().dof == t.dof)
      out.back().coef += t.coef;
    else
      out.push_back(t);
  }
  terms.swap(out);
}
}  // namespace

ConstraintSet::ConstraintSet(int n) : n_full_(n), slave_of_(n, -1) {}

void ConstraintSet::add(LinearConstraint c) {
  STIFFX_CHECK(c.slave_dof >= 0 && c.slave_dof < n_full_, InputError,
               "constraint '" << c.name << "': slave dof " << c.slave_dof << " out of range");
  const int prev = slave_of_[c.slave_dof];
  STIFFX_CHECK(prev < 0, InputError,
               "dof " << c.slave_dof << " is made a slave twice: by '" << constraints_[prev].name
                      << "' and by '" << c.name << "' (over-constrained)");
  for (const MpcTerm& t : c.terms) {
    STIFFX_CHECK(t.dof >= 0 && t.dof < n_full_, InputError,
                 "constraint '" << c.name << "': master dof " << t.dof << " out of range");
    STIFFX_CHECK(std::isfinite(t.coef), InputError,
                 "constraint '" << c.name << "': non-finite coefficient");
  }
  slave_of_[c.slave_dof] = static_cast<int>(constraints_.size());
  constraints_.push_back(std::move(c));
}

void ConstraintSet::resolve_into(int dof, double scale, std::vector<MpcTerm>& out,
                                 std::vector<int>& stack) const {
  const int k = slave_of_[dof];
  if (k < 0) {
    out.push_back({dof, scale});
    return;
  }
  if (std::find(stack.begin(), stack.end(), k) != stack.end()) {
    std::ostringstream os;
    os << "cyclic constraints: ";
    for (int s : stack)
      os << "'" << constraints_[s].name << "' (dof " << constraints_[s].slave_dof << ") -> ";
    os << "'" << constraints_[k].name << "'";
    throw InputError(os.str());
  }
  stack.push_back(k);
  for (const MpcTerm& t : constraints_[k].terms) resolve_into(t.dof, scale * t.coef, out, stack);
  stack.pop_back();
}

std::vector<MpcTerm> ConstraintSet::resolve(int dof) const {
  STIFFX_CHECK(dof >= 0 && dof < n_full_, InputError, "resolve: dof " << dof << " out of range");
  if (slave_of_[dof] < 0) return {{dof, 1.0}};  // independent (what the recursion returns)
  std::vector<MpcTerm> out;
  std::vector<int> stack;
  resolve_into(dof, 1.0, out, stack);
  compress(out);
  return out;
}

namespace {

/// Rows of a rigid constraint expressed in independent dofs: G (rows × columns) and the
/// independent dof of each column.
struct RowMatrix {
  MatX G;
  std::map<int, int> column_of;  ///< independent dof → column
  std::vector<int> dof_of_column;
};

RowMatrix expand_rows(const ConstraintSet& set, const std::string& name,
                      const std::vector<std::vector<MpcTerm>>& rows) {
  RowMatrix m;
  std::vector<std::vector<MpcTerm>> expanded(rows.size());
  for (std::size_t r = 0; r < rows.size(); ++r) {
    for (const MpcTerm& t : rows[r]) {
      STIFFX_CHECK(t.dof >= 0 && t.dof < set.n_full_dofs(), InputError,
                   "constraint '" << name << "': dof " << t.dof << " out of range");
      for (const MpcTerm& e : set.resolve(t.dof)) expanded[r].push_back({e.dof, e.coef * t.coef});
    }
    compress(expanded[r]);
    for (const MpcTerm& t : expanded[r]) m.column_of.emplace(t.dof, 0);
  }
  for (auto& kv : m.column_of) {
    kv.second = static_cast<int>(m.dof_of_column.size());
    m.dof_of_column.push_back(kv.first);
  }
  m.G = MatX::Zero(static_cast<int>(rows.size()), static_cast<int>(m.dof_of_column.size()));
  for (std::size_t r = 0; r < rows.size(); ++r)
    for (const MpcTerm& t : expanded[r]) m.G(static_cast<int>(r), m.column_of[t.dof]) = t.coef;
  return m;
}

/// Chooses `rank` pivot (slave) columns of G, group by group of `preferred_slaves` (dofs), then
/// from the rest: each column taken is the most independent of those already taken (QR with
/// column pivoting on the part of the candidates outside their span). \return the columns.
std::vector<int> choose_pivots(const RowMatrix& m, int rank, double tol,
                               const std::vector<std::vector<int>>& preferred_slaves) {
  const MatX& G = m.G;
  const int n_rows = static_cast<int>(G.rows()), n_cols = static_cast<int>(G.cols());
  std::vector<int> pivots;
  std::vector<bool> used(n_cols, false);
  MatX Q1(n_rows, 0);  // orthonormal basis of the span of the chosen pivot columns
  auto take_from = [&](const std::vector<int>& cols) {
    if (static_cast<int>(pivots.size()) >= rank || cols.empty()) return;
    MatX Gc(n_rows, static_cast<int>(cols.size()));
    for (std::size_t j = 0; j < cols.size(); ++j) Gc.col(j) = G.col(cols[j]);
    if (Q1.cols() > 0) Gc -= Q1 * (Q1.transpose() * Gc);
    Eigen::ColPivHouseholderQR<MatX> qr(Gc);
    const MatX R = qr.matrixR().template triangularView<Eigen::Upper>();
    const int n_take =
        std::min<int>(rank - static_cast<int>(pivots.size()), std::min<int>(Gc.rows(), Gc.cols()));
    for (int k = 0; k < n_take; ++k) {
      if (std::abs(R(k, k)) <= tol) break;
      const int col = cols[qr.colsPermutation().indices()(k)];
      pivots.push_back(col);
      used[col] = true;
    }
    if (pivots.empty()) return;
    // Re-orthonormalize the basis of the pivot columns.
    MatX Gp(n_rows, static_cast<int>(pivots.size()));
    for (std::size_t j = 0; j < pivots.size(); ++j) Gp.col(j) = G.col(pivots[j]);
    Eigen::HouseholderQR<MatX> hq(Gp);
    Q1 = hq.householderQ() * MatX::Identity(n_rows, static_cast<int>(pivots.size()));
  };
  for (const std::vector<int>& group : preferred_slaves) {
    std::vector<int> cols;
    for (int d : group) {
      auto it = m.column_of.find(d);
      if (it != m.column_of.end() && !used[it->second]) cols.push_back(it->second);
    }
    take_from(cols);
  }
  std::vector<int> rest;
  for (int c = 0; c < n_cols; ++c)
    if (!used[c]) rest.push_back(c);
  take_from(rest);
  return pivots;
}

}  // namespace

void ConstraintSet::add_rigid_rows(const std::string& name,
                                   const std::vector<std::vector<MpcTerm>>& rows,
                                   const std::vector<std::vector<int>>& preferred_slaves) {
  if (rows.empty()) return;
  // 1. Express every row in independent dofs only.
  const RowMatrix m = expand_rows(*this, name, rows);
  const MatX& G = m.G;
  const int n_rows = static_cast<int>(rows.size());
  const int n_cols = static_cast<int>(m.dof_of_column.size());

  // Rank tolerance: relative to the largest coefficient; rows are O(1) (rotation entries) or
  // O(lever arm) after substitution, so 1e-10 separates exact dependence from round-off.
  const double g_max = n_cols > 0 ? G.cwiseAbs().maxCoeff() : 0.0;
  const double tol = 1e-10 * std::max(g_max, 1e-300);
  int rank = 0;
  if (n_cols > 0) {
    Eigen::ColPivHouseholderQR<MatX> qr(G);
    qr.setThreshold(1e-10);
    rank = g_max > 0 ? static_cast<int>(qr.rank()) : 0;
  }
  if (rank < n_rows) {
    std::ostringstream os;
    os << name << ": " << (n_rows - rank) << " of " << n_rows
       << " rigid rows already enforced by earlier constraints (dropped)";
    redundant_.push_back(os.str());
  }
  if (rank == 0) return;

  // 2. Choose `rank` pivot columns, group by group.
  const std::vector<int> pivots = choose_pivots(m, rank, tol, preferred_slaves);
  STIFFX_CHECK(static_cast<int>(pivots.size()) == rank, SolverError,
               "constraint '" << name << "': could not choose " << rank << " slave dofs");

  // 3. u_p = −G_p⁺ G_o u_o (exact: the columns of G_o lie in the span of G_p).
  std::vector<bool> used(n_cols, false);
  for (int p : pivots) used[p] = true;
  std::vector<int> others;
  for (int c = 0; c < n_cols; ++c)
    if (!used[c]) others.push_back(c);
  MatX Gp(n_rows, rank), Go(n_rows, static_cast<int>(others.size()));
  for (int j = 0; j < rank; ++j) Gp.col(j) = G.col(pivots[j]);
  for (std::size_t j = 0; j < others.size(); ++j) Go.col(j) = G.col(others[j]);
  const MatX X = others.empty() ? MatX(rank, 0) : MatX(Gp.colPivHouseholderQr().solve(Go));
  for (int i = 0; i < rank; ++i) {
    LinearConstraint c;
    c.name = name;
    c.slave_dof = m.dof_of_column[pivots[i]];
    for (std::size_t j = 0; j < others.size(); ++j)
      c.terms.push_back({m.dof_of_column[others[j]], -X(i, j)});
    add(std::move(c));
  }
}

void add_support_constraints(const Model& model, const DofMap& dofs, ConstraintSet& set) {
  for (const Support& s : model.supports) {
    STIFFX_CHECK(s.node >= 0 && s.node < static_cast<int>(model.nodes.size()), InputError,
                 "support '" << s.name << "': bad node " << s.node);
    for (int i = 0; i < dofs.n_node_dofs[s.node]; ++i)
      if (s.fixed[i]) set.add({s.name, dofs.first_dof[s.node] + i, {}});
  }
}

void add_rigid_coupling_constraints(const Model& model, const DofMap& dofs, ConstraintSet& set) {
  for (const RigidCoupling& c : model.rigid_couplings) {
    const int r = c.reference_node;
    STIFFX_CHECK(r >= 0 && r < static_cast<int>(model.nodes.size()) && dofs.n_node_dofs[r] == 6,
                 InputError, "rigid coupling '" << c.name << "': reference node must be 6-DOF");
    const int r0 = dofs.first_dof[r];
    for (int s : c.nodes) {
      STIFFX_CHECK(s >= 0 && s < static_cast<int>(model.nodes.size()) && s != r, InputError,
                   "rigid coupling '" << c.name << "': bad node " << s);
      // u_s = u_r + θ_r × d = u_r − skew(d) θ_r, d = x_s − x_r
      const Mat3 A = -skew(model.nodes[s].x - model.nodes[r].x);
      const int s0 = dofs.first_dof[s];
      for (int i = 0; i < 3; ++i) {
        LinearConstraint lc{c.name, s0 + i, {{r0 + i, 1.0}}};
        for (int j = 0; j < 3; ++j)
          if (j != i) lc.terms.push_back({r0 + 3 + j, A(i, j)});  // skew: zero diagonal
        set.add(std::move(lc));
      }
      if (dofs.n_node_dofs[s] == 6)
        for (int i = 3; i < 6; ++i) set.add({c.name, s0 + i, {{r0 + i, 1.0}}});
    }
  }
}

void add_connector_constraints(const Model& model, const DofMap& dofs,
                               const std::vector<IdleModeSuppression>& idle, ConstraintSet& set) {
  for (std::size_t k = 0; k < model.connectors.size(); ++k) {
    const Connector& c = model.connectors[k];
    const Mat6 S = rotate6(c.R_base_joint).transpose();  // base → joint components
    const int a0 = dofs.first_dof[c.node_a], b0 = dofs.first_dof[c.node_b];
    std::vector<std::vector<MpcTerm>> rows;
    auto add_row = [&](const Vec6& s) {
      std::vector<MpcTerm> row;
      // Rotation rows touch only rotation dofs, translation rows only translations; within a
      // block every entry is kept (zero or not) so the pattern is pose-independent.
      const int j0 = s.head<3>().isZero(0) ? 3 : 0, j1 = s.tail<3>().isZero(0) ? 3 : 6;
      for (int j = j0; j < j1; ++j) {
        row.push_back({b0 + j, s(j)});
        row.push_back({a0 + j, -s(j)});
      }
      rows.push_back(std::move(row));
    };
    for (int i = 0; i < 6; ++i)
      if (c.components[i].kind == JointComponent::Kind::rigid) add_row(S.row(i).transpose());
    for (const IdleModeSuppression& s : idle)
      if (s.connector == static_cast<int>(k)) {
        Vec6 row = Vec6::Zero();
        row.tail<3>() = s.axis.normalized();
        add_row(row);
      }
    std::vector<int> gb, ga;
    for (int j = 0; j < 6; ++j) {
      gb.push_back(b0 + j);
      ga.push_back(a0 + j);
    }
    set.add_rigid_rows(c.name, rows, {gb, ga});
  }
}

ConstraintSet build_model_constraints(const Model& model, const DofMap& dofs,
                                      const std::vector<IdleModeSuppression>& idle) {
  ConstraintSet set(dofs.n_dofs);
  add_support_constraints(model, dofs, set);
  add_rigid_coupling_constraints(model, dofs, set);
  add_distributing_coupling_constraints(model, dofs, set);
  add_connector_constraints(model, dofs, idle, set);
  return set;
}

Reduction build_reduction(const ConstraintSet& set) {
  Reduction r;
  r.n_full = set.n_full_dofs();
  r.reduced_of_full.assign(r.n_full, -1);
  for (int i = 0; i < r.n_full; ++i)
    if (set.slave_constraint(i) < 0) {
      r.reduced_of_full[i] = r.n_reduced++;
      r.full_of_reduced.push_back(i);
    }
  std::vector<Triplet> trip;
  trip.reserve(r.n_full + 8 * set.constraints().size());
  for (int i = 0; i < r.n_full; ++i) {
    if (set.slave_constraint(i) < 0) {
      trip.emplace_back(i, r.reduced_of_full[i], 1.0);
    } else {
      for (const MpcTerm& t : set.resolve(i))
        trip.emplace_back(i, r.reduced_of_full[t.dof], t.coef);
    }
  }
  r.T.resize(r.n_full, r.n_reduced);
  r.T.setFromTriplets(trip.begin(), trip.end());
  return r;
}

SparseMatrix reduce_matrix(const Reduction& r, const SparseMatrix& K_full) {
  STIFFX_CHECK(K_full.rows() == r.n_full && K_full.cols() == r.n_full, InputError,
               "reduce_matrix: K is " << K_full.rows() << "x" << K_full.cols() << ", T has "
                                      << r.n_full << " rows");
  const SparseMatrix KT = K_full * r.T;
  SparseMatrix Kr = SparseMatrix(r.T.transpose()) * KT;
  Kr.makeCompressed();
  return Kr;
}

std::vector<int> node_groups(const DofMap& dofs, const Reduction& r) {
  std::vector<int> group(r.n_reduced, 0);
  int n_groups = 0;
  for (std::size_t node = 0; node < dofs.first_dof.size(); ++node) {
    bool any = false;
    for (int k = 0; k < dofs.n_node_dofs[node]; ++k) {
      const int q = r.reduced_of_full[dofs.first_dof[node] + k];
      if (q < 0) continue;
      group[q] = n_groups;
      any = true;
    }
    n_groups += any ? 1 : 0;
  }
  return group;
}

}  // namespace stiffx::fem
