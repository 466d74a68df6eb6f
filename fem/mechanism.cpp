#include "fem/mechanism.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>

#include "core/errors.hpp"
#include "core/spatial.hpp"

namespace stiffx::fem {

namespace {
struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(int n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void unite(int a, int b) { parent[find(a)] = find(b); }
};

/// The dense rigid-body system: columns are the scaled twists (v, L ω) of the bodies about their
/// centroids; a node's scaled motion (u, L θ) is N(x) times its body's columns.
struct RigidSystem {
  const Model& model;
  const BodyPartition& bodies;
  double L;                    // model size: makes rotations commensurable with translations
  std::vector<int> col0;       // first column of each body
  std::vector<int> n_cols;     // 6, or 3 for a lone 3-DOF node
  std::vector<Vec3> centroid;  // per body
  int n_total = 0;
  std::vector<Eigen::RowVectorXd> rows;

  RigidSystem(const Model& m, const BodyPartition& b) : model(m), bodies(b), L(model_size(m)) {
    std::vector<int> count(b.n_bodies, 0), count6(b.n_bodies, 0);
    centroid.assign(b.n_bodies, Vec3::Zero());
    for (std::size_t n = 0; n < m.nodes.size(); ++n) {
      const int k = b.body_of_node[n];
      count[k]++;
      if (m.nodes[n].n_dofs == 6) count6[k]++;
      centroid[k] += m.nodes[n].x;
    }
    for (int k = 0; k < b.n_bodies; ++k) {
      centroid[k] /= std::max(count[k], 1);
      col0.push_back(n_total);
      // A body made of a single 3-DOF node has no rotation of its own.
      n_cols.push_back(count[k] == 1 && count6[k] == 0 ? 3 : 6);
      n_total += n_cols.back();
    }
  }

  /// Scaled motion (u, L θ) of node n in terms of its body's columns (6 × n_cols).
  MatX node_motion(int n) const {
    const int k = bodies.body_of_node[n];
    MatX N = MatX::Zero(6, n_cols[k]);
    N.block<3, 3>(0, 0).setIdentity();
    if (n_cols[k] == 6) {
      N.block<3, 3>(0, 3) = -skew(model.nodes[n].x - centroid[k]) / L;
      N.block<3, 3>(3, 3).setIdentity();
    }
    return N;
  }

  /// Row of the scaled relative motion s · (motion(b) − motion(a)), s a 6-vector over (u, Lθ).
  Eigen::RowVectorXd relative_row(const Vec6& s, int node_a, int node_b) const {
    Eigen::RowVectorXd row = Eigen::RowVectorXd::Zero(n_total);
    const int ka = bodies.body_of_node[node_a], kb = bodies.body_of_node[node_b];
    row.segment(col0[kb], n_cols[kb]) += s.transpose() * node_motion(node_b);
    row.segment(col0[ka], n_cols[ka]) -= s.transpose() * node_motion(node_a);
    return row;
  }

  Eigen::RowVectorXd node_row(const Vec6& s, int node) const {
    Eigen::RowVectorXd row = Eigen::RowVectorXd::Zero(n_total);
    const int k = bodies.body_of_node[node];
    row.segment(col0[k], n_cols[k]) += s.transpose() * node_motion(node);
    return row;
  }

  MatX matrix() const {
    MatX A = MatX::Zero(static_cast<int>(rows.size()), n_total);
    for (std::size_t i = 0; i < rows.size(); ++i) A.row(i) = rows[i];
    return A;
  }
};

/// Orthonormal basis of the null space of A (n_total columns) with relative tolerance tol.
MatX null_space(const MatX& A, int n_cols, double tol, std::vector<double>* sv) {
  if (A.rows() == 0) return MatX::Identity(n_cols, n_cols);
  Eigen::BDCSVD<MatX> svd(A, Eigen::ComputeFullV);
  const VecX s = svd.singularValues();
  if (sv) sv->assign(s.data(), s.data() + s.size());
  const double smax = s.size() > 0 ? s(0) : 0.0;
  int rank = 0;
  for (int i = 0; i < s.size(); ++i)
    if (s(i) > tol * smax && s(i) > 0) ++rank;
  return svd.matrixV().rightCols(n_cols - rank);
}

bool rotation_is_free(const Connector& c, const Vec3& axis_base) {
  // The relative rotation about `axis` must lie in the span of the free rotation axes.
  const Vec3 d = c.R_base_joint.transpose() * axis_base.normalized();
  double constrained = 0;
  for (int i = 0; i < 3; ++i)
    if (c.components[3 + i].kind != JointComponent::Kind::free) constrained += d(i) * d(i);
  return constrained < 1e-12;
}

std::string body_name(const Model& model, const BodyPartition& bodies, int k) {
  std::ostringstream os;
  os << "body " << k;
  for (const BeamElement& b : model.beams)
    if (bodies.body_of_node[b.node_a] == k && b.body >= 0) {
      os << " (link " << b.body << ")";
      return os.str();
    }
  for (const SuperElement& s : model.superelements)
    if (bodies.body_of_node[s.nodes[0]] == k && s.body >= 0) {
      os << " (link " << s.body << ")";
      return os.str();
    }
  for (std::size_t n = 0; n < model.nodes.size(); ++n)
    if (bodies.body_of_node[n] == k) {
      os << " (node " << n << ")";
      break;
    }
  return os.str();
}
}  // namespace

BodyPartition compute_bodies(const Model& model) {
  const int n = static_cast<int>(model.nodes.size());
  UnionFind uf(n);
  auto ok = [&](int i) { return i >= 0 && i < n; };
  for (const BeamElement& b : model.beams)
    if (ok(b.node_a) && ok(b.node_b)) uf.unite(b.node_a, b.node_b);
  for (const SuperElement& s : model.superelements)
    for (int k = 1; k < static_cast<int>(s.nodes.size()); ++k)
      if (ok(s.nodes[0]) && ok(s.nodes[k])) uf.unite(s.nodes[0], s.nodes[k]);
  for (const SolidElement& s : model.solids)
    for (int k = 1; k < n_solid_nodes(s.type); ++k)
      if (ok(s.nodes[0]) && ok(s.nodes[k])) uf.unite(s.nodes[0], s.nodes[k]);
  for (const RigidCoupling& c : model.rigid_couplings)
    for (int s : c.nodes)
      if (ok(s) && ok(c.reference_node)) uf.unite(c.reference_node, s);
  for (const DistributingCoupling& c : model.distributing_couplings)
    for (int s : c.nodes)
      if (ok(s) && ok(c.reference_node)) uf.unite(c.reference_node, s);
  BodyPartition p;
  p.body_of_node.assign(n, -1);
  std::vector<int> id(n, -1);
  for (int i = 0; i < n; ++i) {
    const int r = uf.find(i);
    if (id[r] < 0) id[r] = p.n_bodies++;
    p.body_of_node[i] = id[r];
  }
  return p;
}

namespace {

// Rows of the rigid-body system: every constrained component of a joint and every fixed dof of
// a support.
void add_constraint_rows(const Model& model, RigidSystem& sys) {
  for (const Connector& c : model.connectors) {
    const Mat6 S = rotate6(c.R_base_joint).transpose();
    for (int i = 0; i < 6; ++i)
      if (c.components[i].kind != JointComponent::Kind::free)
        sys.rows.push_back(sys.relative_row(S.row(i).transpose(), c.node_a, c.node_b));
  }
  for (const Support& s : model.supports)
    for (int i = 0; i < model.nodes[s.node].n_dofs; ++i)
      if (s.fixed[i]) sys.rows.push_back(sys.node_row(Vec6::Unit(i), s.node));
}

// The distinct joint and support points of each body (within tol_len): an idle spin's axis
// passes through all of them.
std::vector<std::vector<Vec3>> joint_points(const Model& model, const BodyPartition& bodies,
                                            double tol_len) {
  std::vector<std::vector<Vec3>> points(bodies.n_bodies);
  auto add_point = [&](int k, const Vec3& x) {
    for (const Vec3& p : points[k])
      if ((p - x).norm() <= tol_len) return;
    points[k].push_back(x);
  };
  for (const Connector& c : model.connectors) {
    const int ka = bodies.body_of_node[c.node_a], kb = bodies.body_of_node[c.node_b];
    if (ka == kb) continue;
    add_point(ka, model.nodes[c.node_a].x);
    add_point(kb, model.nodes[c.node_b].x);
  }
  for (const Support& s : model.supports)
    add_point(bodies.body_of_node[s.node], model.nodes[s.node].x);
  return points;
}

/// The candidate spin line of each body (point and unit direction), where it has one.
struct BodyLines {
  std::vector<bool> candidate;
  std::vector<Vec3> p, d;
};

// Candidate line per body: all its joint points collinear (at least two of them).
BodyLines body_lines(const RigidSystem& sys, const std::vector<std::vector<Vec3>>& points,
                     double tol_len) {
  const int n_bodies = static_cast<int>(points.size());
  BodyLines lines;
  lines.candidate.assign(n_bodies, false);
  lines.p.resize(n_bodies);
  lines.d.resize(n_bodies);
  for (int k = 0; k < n_bodies; ++k) {
    const auto& P = points[k];
    if (sys.n_cols[k] != 6 || P.size() < 2) continue;
    std::size_t far = 1;
    for (std::size_t i = 1; i < P.size(); ++i)
      if ((P[i] - P[0]).norm() > (P[far] - P[0]).norm()) far = i;
    const Vec3 d = (P[far] - P[0]).normalized();
    bool collinear = true;
    for (const Vec3& x : P) collinear &= ((x - P[0]) - (x - P[0]).dot(d) * d).norm() <= tol_len;
    if (!collinear) continue;
    lines.candidate[k] = true;
    lines.p[k] = P[0];
    lines.d[k] = d;
  }
  return lines;
}

// A chain of bodies whose joint points all lie on one line: its candidate idle spin.
struct SpinChain {
  std::vector<bool> in;  // per body
  Vec3 d, p0;            // the line: unit direction and a point on it
};

// Idle-mode candidates: chains of bodies whose joint points all lie on one line (a leg between
// two spherical joints, possibly split by a prismatic joint), the platform's excepted.
std::vector<SpinChain> spin_chains(const Model& model, const MechanismOptions& options,
                                   const RigidSystem& sys) {
  const BodyPartition& bodies = sys.bodies;
  const double tol_len = 1e-9 * sys.L;
  const BodyLines lines = body_lines(sys, joint_points(model, bodies, tol_len), tol_len);
  auto same_line = [&](int i, int j) {
    const Vec3 w = lines.p[j] - lines.p[i];
    return lines.d[i].cross(lines.d[j]).norm() <= 1e-9 &&
           (w - w.dot(lines.d[i]) * lines.d[i]).norm() <= tol_len;
  };
  UnionFind chains(bodies.n_bodies);
  for (const Connector& c : model.connectors) {
    const int ka = bodies.body_of_node[c.node_a], kb = bodies.body_of_node[c.node_b];
    if (ka != kb && lines.candidate[ka] && lines.candidate[kb] && same_line(ka, kb))
      chains.unite(ka, kb);
  }
  std::vector<SpinChain> out;
  for (int root = 0; root < bodies.n_bodies; ++root) {
    if (!lines.candidate[root] || chains.find(root) != root) continue;
    std::vector<bool> in(bodies.n_bodies, false);
    for (int k = 0; k < bodies.n_bodies; ++k) in[k] = lines.candidate[k] && chains.find(k) == root;
    if (options.reference_node >= 0 &&
        options.reference_node < static_cast<int>(model.nodes.size()) &&
        in[bodies.body_of_node[options.reference_node]])
      continue;
    out.push_back({std::move(in), lines.d[root], lines.p[root]});
  }
  return out;
}

// The chain's spin about its line: ω = d, v(centroid) = ω × (centroid − p0).
VecX chain_spin(const RigidSystem& sys, const SpinChain& ch) {
  VecX t = VecX::Zero(sys.n_total);
  for (int k = 0; k < sys.bodies.n_bodies; ++k)
    if (ch.in[k]) {
      t.segment<3>(sys.col0[k]) = ch.d.cross(sys.centroid[k] - ch.p0);
      t.segment<3>(sys.col0[k] + 3) = sys.L * ch.d;
    }
  return t;
}

// The suppression of a free chain spin: at the first joint from the chain to the rest whose
// rotation about d is free (none: the spin stays, a mechanism).
bool idle_suppression(const Model& model, const BodyPartition& bodies, const SpinChain& ch,
                      IdleModeSuppression& s) {
  for (std::size_t j = 0; j < model.connectors.size(); ++j) {
    const Connector& c = model.connectors[j];
    const int ka = bodies.body_of_node[c.node_a], kb = bodies.body_of_node[c.node_b];
    if (ch.in[ka] == ch.in[kb] || !rotation_is_free(c, ch.d)) continue;
    s.connector = static_cast<int>(j);
    s.body = ch.in[ka] ? ka : kb;
    s.axis = ch.d;
    std::ostringstream os;
    os << body_name(model, bodies, s.body) << " spins about its axis (" << ch.d.transpose()
       << ") through its joints; suppressed at joint '" << c.name << "'";
    s.description = os.str();
    return true;
  }
  return false;
}

// One chain's spin: if A leaves it free, suppress it (one extra row of the system).
void suppress_chain_spin(const Model& model, const MechanismOptions& options, const MatX& A,
                         double a_scale, const SpinChain& ch, RigidSystem& sys,
                         MechanismReport& report) {
  const VecX t = chain_spin(sys, ch);
  if (A.rows() > 0 && (A * t).norm() > options.tolerance * a_scale * t.norm()) return;
  IdleModeSuppression s;
  if (!idle_suppression(model, sys.bodies, ch, s)) return;
  const Connector& c = model.connectors[static_cast<std::size_t>(s.connector)];
  report.idle.push_back(s);
  Vec6 row = Vec6::Zero();
  row.tail<3>() = ch.d;
  sys.rows.push_back(sys.relative_row(row, c.node_a, c.node_b));
}

// Idle modes, each suppressed by one extra row; A and Z are recomputed when any was.
void suppress_idle_modes(const Model& model, const MechanismOptions& options, double a_scale,
                         RigidSystem& sys, MatX& A, MatX& Z, MechanismReport& report) {
  for (const SpinChain& ch : spin_chains(model, options, sys))
    suppress_chain_spin(model, options, A, a_scale, ch, sys, report);
  if (!report.idle.empty()) {
    A = sys.matrix();
    Z = null_space(A, sys.n_total, options.tolerance, nullptr);
  }
}

// The joints responsible: those whose locking (making their free components rigid) removes
// a free motion (critical). Then the other joints whose free components move in the first
// motion z (moving, largest first).
void responsible_joints(const Model& model, const RigidSystem& sys, const MatX& A, const VecX& z,
                        int rank0, double m_max, double tolerance, std::vector<int>& critical,
                        std::vector<std::pair<double, int>>& moving) {
  for (std::size_t j = 0; j < model.connectors.size(); ++j) {
    const Connector& c = model.connectors[j];
    const Mat6 S = rotate6(c.R_base_joint).transpose();
    std::vector<Eigen::RowVectorXd> extra;
    double rel = 0;
    for (int i = 0; i < 6; ++i)
      if (c.components[i].kind == JointComponent::Kind::free) {
        extra.push_back(sys.relative_row(S.row(i).transpose(), c.node_a, c.node_b));
        rel = std::max(rel, std::abs(extra.back().dot(z)));
      }
    if (extra.empty()) continue;
    MatX Aj(A.rows() + static_cast<int>(extra.size()), sys.n_total);
    Aj.topRows(A.rows()) = A;
    for (std::size_t i = 0; i < extra.size(); ++i) Aj.row(A.rows() + i) = extra[i];
    const MatX Zj = null_space(Aj, sys.n_total, tolerance, nullptr);
    if (sys.n_total - Zj.cols() > rank0)
      critical.push_back(static_cast<int>(j));
    else if (rel > 1e-6 * m_max)
      moving.push_back({rel, static_cast<int>(j)});
  }
  std::sort(moving.begin(), moving.end(), std::greater<>());
}

// A real mechanism: the message that describes the first free motion, the joints that would
// remove it and the bodies it moves.
std::string mechanism_description(const Model& model, const RigidSystem& sys, const MatX& A,
                                  const MatX& Z, const MechanismReport& report,
                                  const MechanismOptions& options) {
  const BodyPartition& bodies = sys.bodies;
  const VecX z = Z.col(0);
  std::vector<double> motion(bodies.n_bodies, 0.0);
  for (int k = 0; k < bodies.n_bodies; ++k)
    motion[k] = z.segment(sys.col0[k], sys.n_cols[k]).norm();
  const double m_max = *std::max_element(motion.begin(), motion.end());
  const int k_max =
      static_cast<int>(std::max_element(motion.begin(), motion.end()) - motion.begin());
  const int rank0 = sys.n_total - static_cast<int>(Z.cols());
  std::vector<int> critical;
  std::vector<std::pair<double, int>> moving;
  responsible_joints(model, sys, A, z, rank0, m_max, options.tolerance, critical, moving);
  std::ostringstream os;
  os << "mechanism: " << Z.cols() << " unrestrained zero-energy motion(s)";
  if (!report.idle.empty()) os << " (after suppressing " << report.idle.size() << " idle mode(s))";
  os << ". Locking any of these joints would remove a free motion: ";
  if (critical.empty()) os << "none (bodies without supports or joints)";
  for (std::size_t i = 0; i < critical.size() && i < 12; ++i) {
    const Connector& c = model.connectors[critical[i]];
    os << (i ? ", " : "") << "'" << c.name << "' (" << to_string(c.type) << ")";
  }
  if (critical.size() > 12) os << " and " << (critical.size() - 12) << " more";
  os << ". Free motion 1 moves ";
  int n_moving = 0;
  for (int k = 0; k < bodies.n_bodies; ++k)
    if (motion[k] > 1e-6 * m_max) {
      if (n_moving++ < 6) os << (n_moving > 1 ? ", " : "") << body_name(model, bodies, k);
    }
  if (n_moving > 6) os << " and " << (n_moving - 6) << " more";
  if (!moving.empty()) {
    os << "; other joints that articulate in it: ";
    for (std::size_t i = 0; i < moving.size() && i < 6; ++i)
      os << (i ? ", " : "") << "'" << model.connectors[moving[i].second].name << "'";
  }
  const VecX tk = z.segment(sys.col0[k_max], sys.n_cols[k_max]);
  const Vec3 v = tk.head<3>();
  os << "; twist of " << body_name(model, bodies, k_max) << " about ("
     << sys.centroid[k_max].transpose() << "): v = (" << v.transpose() << ")";
  if (sys.n_cols[k_max] == 6) os << ", ω·L = (" << tk.tail<3>().transpose() << ")";
  return os.str();
}

// A row of the rigid-body system in sparse form: the blocks of the (at most two) bodies it
// touches, each 1 × n_cols of its body (the rest of the row is zero).
struct SparseRow {
  int k[2] = {-1, -1};
  Eigen::Matrix<double, 1, 6> v[2] = {Eigen::Matrix<double, 1, 6>::Zero(),
                                      Eigen::Matrix<double, 1, 6>::Zero()};
};

// The rows of add_constraint_rows (and later suppressions), sparse: no dense row is formed.
class SparseRigidRows {
 public:
  explicit SparseRigidRows(const RigidSystem& sys) : sys_(sys) {}

  void add_relative(const Vec6& s, int node_a, int node_b) {
    const int ka = sys_.bodies.body_of_node[node_a], kb = sys_.bodies.body_of_node[node_b];
    SparseRow r;
    r.k[0] = kb;
    r.v[0] = s.transpose() * motion(node_b);
    if (ka == kb) {
      r.v[0] -= s.transpose() * motion(node_a);
    } else {
      r.k[1] = ka;
      r.v[1] = -(s.transpose() * motion(node_a));
    }
    rows_.push_back(r);
  }
  void add_node(const Vec6& s, int node) {
    SparseRow r;
    r.k[0] = sys_.bodies.body_of_node[node];
    r.v[0] = s.transpose() * motion(node);
    rows_.push_back(r);
  }
  /// max(1, max |A_ij|): the scale of the idle-spin test.
  double scale() const {
    double m = 0;
    for (const SparseRow& r : rows_)
      for (int b = 0; b < 2 && r.k[b] >= 0; ++b)
        m = std::max(m, r.v[b].head(sys_.n_cols[r.k[b]]).cwiseAbs().maxCoeff());
    return m;
  }
  /// ‖A t‖.
  double residual(const VecX& t) const {
    double sum = 0;
    for (const SparseRow& r : rows_) {
      double x = 0;
      for (int b = 0; b < 2 && r.k[b] >= 0; ++b) {
        const int n = sys_.n_cols[r.k[b]];
        x += r.v[b].head(n).dot(t.segment(sys_.col0[r.k[b]], n));
      }
      sum += x * x;
    }
    return std::sqrt(sum);
  }
  /// AᵀA, accumulated block by block.
  MatX gram() const {
    MatX G = MatX::Zero(sys_.n_total, sys_.n_total);
    for (const SparseRow& r : rows_)
      for (int p = 0; p < 2 && r.k[p] >= 0; ++p)
        for (int q = 0; q < 2 && r.k[q] >= 0; ++q) {
          const int np = sys_.n_cols[r.k[p]], nq = sys_.n_cols[r.k[q]];
          G.block(sys_.col0[r.k[p]], sys_.col0[r.k[q]], np, nq).noalias() +=
              r.v[p].head(np).transpose() * r.v[q].head(nq);
        }
    return G;
  }

 private:
  // Scaled motion (u, L θ) of node n in terms of its body's columns (6 × 6, the first
  // n_cols of its body used), as RigidSystem::node_motion.
  Mat6 motion(int n) const {
    const int k = sys_.bodies.body_of_node[n];
    Mat6 N = Mat6::Zero();
    N.block<3, 3>(0, 0).setIdentity();
    if (sys_.n_cols[k] == 6) {
      N.block<3, 3>(0, 3) = -skew(sys_.model.nodes[n].x - sys_.centroid[k]) / sys_.L;
      N.block<3, 3>(3, 3).setIdentity();
    }
    return N;
  }
  const RigidSystem& sys_;
  std::vector<SparseRow> rows_;
};

// The rank certificate (fem/mechanism.hpp): true when the pose is settled without the SVD, its
// idle modes in `report`; false when the SVD must decide.
bool certify_full_rank(const Model& model, const MechanismOptions& options, const RigidSystem& sys,
                       MechanismReport& report) {
  // m: the certified σ_min / σ_max. 1e4 above the SVD's tolerance, and m² at least 100 times
  // the bound n² ε on the round-off of the Gram matrix and its Cholesky factor (relative to
  // trace(AᵀA)).
  const double eps = std::numeric_limits<double>::epsilon();
  const double m = std::max(1e4 * options.tolerance, 10.0 * sys.n_total * std::sqrt(eps));
  if (!(m < 0.1) || sys.n_total == 0) return false;
  SparseRigidRows rows(sys);
  for (const Connector& c : model.connectors) {
    const Mat6 S = rotate6(c.R_base_joint).transpose();
    for (int i = 0; i < 6; ++i)
      if (c.components[i].kind != JointComponent::Kind::free)
        rows.add_relative(S.row(i).transpose(), c.node_a, c.node_b);
  }
  for (const Support& s : model.supports)
    for (int i = 0; i < model.nodes[s.node].n_dofs; ++i)
      if (s.fixed[i]) rows.add_node(Vec6::Unit(i), s.node);
  const double a_max = rows.scale(), a_scale = std::max(1.0, a_max);
  std::vector<IdleModeSuppression> idle;
  if (options.suppress_idle_modes) {
    for (const SpinChain& ch : spin_chains(model, options, sys)) {
      const VecX t = chain_spin(sys, ch);
      // The SVD path's test, with 1e3 to spare either way (else the SVD decides).
      const double ratio = rows.residual(t) / (options.tolerance * a_scale * t.norm());
      if (!(ratio <= 1e-3 || ratio > 1e3)) return false;
      if (ratio > 1e3) continue;
      IdleModeSuppression s;
      if (!idle_suppression(model, sys.bodies, ch, s)) return false;  // a mechanism
      idle.push_back(s);
    }
    // A free spin is a zero singular value of A only if ‖A t‖ ≤ tol σ_max ‖t‖: a_scale ≤ σ_max
    // needs an entry of A of at least 1 (a support row has them).
    if (!idle.empty() && a_max < 1.0) return false;
    for (const IdleModeSuppression& s : idle) {
      const Connector& c = model.connectors[static_cast<std::size_t>(s.connector)];
      Vec6 row = Vec6::Zero();
      row.tail<3>() = s.axis;
      rows.add_relative(row, c.node_a, c.node_b);
    }
  }
  MatX G = rows.gram();
  const double mu = m * m * G.trace();
  G.diagonal().array() -= mu;
  if (Eigen::LLT<Eigen::Ref<MatX>>(G).info() != Eigen::Success) return false;  // in place
  report.idle = std::move(idle);
  report.n_zero_modes = static_cast<int>(report.idle.size());
  report.certified = true;
  return true;
}

}  // namespace

MechanismReport diagnose_mechanisms(const Model& model, const MechanismOptions& options) {
  MechanismReport report;
  report.bodies = compute_bodies(model);
  RigidSystem sys(model, report.bodies);
  if (options.rank_certificate && certify_full_rank(model, options, sys, report)) return report;
  add_constraint_rows(model, sys);
  MatX A = sys.matrix();
  MatX Z = null_space(A, sys.n_total, options.tolerance, &report.singular_values);
  report.n_zero_modes = static_cast<int>(Z.cols());
  if (Z.cols() == 0) return report;
  const double a_scale = A.rows() > 0 ? std::max(1.0, A.cwiseAbs().maxCoeff()) : 1.0;
  if (options.suppress_idle_modes) suppress_idle_modes(model, options, a_scale, sys, A, Z, report);
  if (Z.cols() == 0) return report;
  throw SingularStiffness(mechanism_description(model, sys, A, Z, report, options));
}

}  // namespace stiffx::fem
