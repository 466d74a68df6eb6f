#include "fem/mechanism.hpp"

#include <algorithm>
#include <cmath>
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
    if (c.components[3 + i].kind != JointComponent::Kind::Free) constrained += d(i) * d(i);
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

MechanismReport diagnose_mechanisms(const Model& model, const MechanismOptions& options) {
  MechanismReport report;
  report.bodies = compute_bodies(model);
  const BodyPartition& bodies = report.bodies;
  RigidSystem sys(model, bodies);
  const double L = sys.L;

  for (const Connector& c : model.connectors) {
    const Mat6 S = rotate6(c.R_base_joint).transpose();
    for (int i = 0; i < 6; ++i)
      if (c.components[i].kind != JointComponent::Kind::Free)
        sys.rows.push_back(sys.relative_row(S.row(i).transpose(), c.node_a, c.node_b));
  }
  for (const Support& s : model.supports)
    for (int i = 0; i < model.nodes[s.node].n_dofs; ++i)
      if (s.fixed[i]) sys.rows.push_back(sys.node_row(Vec6::Unit(i), s.node));

  MatX A = sys.matrix();
  MatX Z = null_space(A, sys.n_total, options.tolerance, &report.singular_values);
  report.n_zero_modes = static_cast<int>(Z.cols());
  if (Z.cols() == 0) return report;
  const double a_scale = A.rows() > 0 ? std::max(1.0, A.cwiseAbs().maxCoeff()) : 1.0;

  // Idle modes: a body spinning about the line through its two joint points.
  if (options.suppress_idle_modes) {
    for (int k = 0; k < bodies.n_bodies; ++k) {
      if (sys.n_cols[k] != 6) continue;
      std::vector<Vec3> points;
      std::vector<int> adjacent;  // connectors touching body k
      auto add_point = [&](const Vec3& x) {
        for (const Vec3& p : points)
          if ((p - x).norm() <= 1e-9 * L) return;
        points.push_back(x);
      };
      for (std::size_t j = 0; j < model.connectors.size(); ++j) {
        const Connector& c = model.connectors[j];
        const bool at_a = bodies.body_of_node[c.node_a] == k;
        const bool at_b = bodies.body_of_node[c.node_b] == k;
        if (at_a == at_b) continue;  // not adjacent, or internal to the body
        adjacent.push_back(static_cast<int>(j));
        add_point(model.nodes[at_a ? c.node_a : c.node_b].x);
      }
      for (const Support& s : model.supports)
        if (bodies.body_of_node[s.node] == k) add_point(model.nodes[s.node].x);
      if (points.size() != 2) continue;
      const Vec3 d = (points[1] - points[0]).normalized();
      // Spin about the axis through points[0]: ω = d, v(centroid) = ω × (centroid − p0).
      VecX t = VecX::Zero(sys.n_total);
      t.segment<3>(sys.col0[k]) = d.cross(sys.centroid[k] - points[0]);
      t.segment<3>(sys.col0[k] + 3) = L * d;
      if (A.rows() > 0 && (A * t).norm() > options.tolerance * a_scale * t.norm()) continue;
      // Suppress it at the first adjacent joint whose rotation about d is free.
      for (int j : adjacent) {
        const Connector& c = model.connectors[j];
        if (!rotation_is_free(c, d)) continue;
        IdleModeSuppression s;
        s.connector = j;
        s.body = k;
        s.axis = d;
        std::ostringstream os;
        os << body_name(model, bodies, k) << " spins about its axis (" << d.transpose()
           << ") through its joints; suppressed at joint '" << c.name << "'";
        s.description = os.str();
        report.idle.push_back(s);
        Vec6 row = Vec6::Zero();
        row.tail<3>() = d;
        sys.rows.push_back(sys.relative_row(row, c.node_a, c.node_b));
        break;
      }
    }
    if (!report.idle.empty()) {
      A = sys.matrix();
      Z = null_space(A, sys.n_total, options.tolerance, nullptr);
    }
  }
  if (Z.cols() == 0) return report;

  // A real mechanism: describe the first free motion.
  const VecX z = Z.col(0);
  std::vector<double> motion(bodies.n_bodies, 0.0);
  for (int k = 0; k < bodies.n_bodies; ++k)
    motion[k] = z.segment(sys.col0[k], sys.n_cols[k]).norm();
  const double m_max = *std::max_element(motion.begin(), motion.end());
  const int k_max =
      static_cast<int>(std::max_element(motion.begin(), motion.end()) - motion.begin());
  // Joints ranked by how much their free components move in this mode.
  std::vector<std::pair<double, int>> joints;
  for (std::size_t j = 0; j < model.connectors.size(); ++j) {
    const Connector& c = model.connectors[j];
    const int ka = bodies.body_of_node[c.node_a], kb = bodies.body_of_node[c.node_b];
    if (motion[ka] <= 1e-6 * m_max && motion[kb] <= 1e-6 * m_max) continue;
    const Mat6 S = rotate6(c.R_base_joint).transpose();
    double rel = 0;
    for (int i = 0; i < 6; ++i)
      if (c.components[i].kind == JointComponent::Kind::Free)
        rel = std::max(rel,
                       std::abs(sys.relative_row(S.row(i).transpose(), c.node_a, c.node_b).dot(z)));
    if (rel > 1e-6 * m_max) joints.push_back({rel, static_cast<int>(j)});
  }
  std::sort(joints.begin(), joints.end(), std::greater<>());
  std::ostringstream os;
  os << "mechanism: " << Z.cols() << " unrestrained zero-energy motion(s)";
  if (!report.idle.empty()) os << " (after suppressing " << report.idle.size() << " idle mode(s))";
  os << ". Free motion 1 moves ";
  int n_moving = 0;
  for (int k = 0; k < bodies.n_bodies; ++k)
    if (motion[k] > 1e-6 * m_max) {
      if (n_moving++ < 6) os << (n_moving > 1 ? ", " : "") << body_name(model, bodies, k);
    }
  if (n_moving > 6) os << " and " << (n_moving - 6) << " more";
  os << "; joints whose free components move: ";
  if (joints.empty()) os << "none (the bodies are unsupported)";
  for (std::size_t i = 0; i < joints.size() && i < 8; ++i) {
    const Connector& c = model.connectors[joints[i].second];
    os << (i ? ", " : "") << "'" << c.name << "' (" << to_string(c.type) << ")";
  }
  const VecX tk = z.segment(sys.col0[k_max], sys.n_cols[k_max]);
  const Vec3 v = tk.head<3>();
  os << "; twist of " << body_name(model, bodies, k_max) << " about ("
     << sys.centroid[k_max].transpose() << "): v = (" << v.transpose() << ")";
  if (sys.n_cols[k_max] == 6) os << ", ω·L = (" << tk.tail<3>().transpose() << ")";
  throw SingularStiffness(os.str());
}

}  // namespace stiffx::fem
