// Solid elements (tet4, tet10) and distributing couplings (RBE3) in the generic FE pipeline.
#include "fem/solid_assembly.hpp"

#include "core/errors.hpp"
#include "fem/assembly.hpp"
#include "fem/element/tet10.hpp"
#include "fem/element/tet10_stress_stiffness.hpp"
#include "fem/element/tet4.hpp"
#include "fem/element/tet4_stress_stiffness.hpp"

namespace stiffx::fem {
namespace {

std::vector<LameParameters> material_lame(const Model& model) {
  std::vector<LameParameters> lame;
  lame.reserve(model.materials.size());
  for (const Material& m : model.materials) lame.push_back(lame_from_young_poisson(m.E, m.nu));
  return lame;
}

void check_solid(const Model& model, const DofMap& dofs, std::size_t e) {
  const SolidElement& s = model.solids[e];
  STIFFX_CHECK(s.material >= 0 && s.material < static_cast<int>(model.materials.size()), InputError,
               "solid element " << e << ": material index " << s.material << " out of range");
  const int n = n_solid_nodes(s.type);
  for (int a = 0; a < n; ++a) {
    const int node = s.nodes[a];
    STIFFX_CHECK(node >= 0 && node < static_cast<int>(model.nodes.size()), InputError,
                 "solid element " << e << ": node " << node << " out of range");
    STIFFX_CHECK(dofs.n_node_dofs[node] >= 3, InputError,
                 "solid element " << e << ": node " << node << " has no translations");
  }
}

// The element's dofs: three per node, in node order.
void solid_element_dofs(const DofMap& dofs, const SolidElement& s, std::vector<int>& out) {
  const int n = n_solid_nodes(s.type);
  out.resize(3 * n);
  for (int a = 0; a < n; ++a)
    for (int i = 0; i < 3; ++i) out[3 * a + i] = dofs.first_dof[s.nodes[a]] + i;
}

}  // namespace

int add_solid_mesh(Model& model, const std::vector<Vec3>& nodes,
                   const std::vector<std::array<int, 10>>& tets, SolidType type, int material,
                   int body) {
  const int first = static_cast<int>(model.nodes.size());
  const int n = static_cast<int>(nodes.size());
  model.nodes.reserve(model.nodes.size() + nodes.size());
  for (const Vec3& x : nodes) model.nodes.push_back(Node{x, 3});
  model.solids.reserve(model.solids.size() + tets.size());
  const int npe = n_solid_nodes(type);
  for (std::size_t e = 0; e < tets.size(); ++e) {
    SolidElement s;
    s.type = type;
    s.material = material;
    s.body = body;
    for (int a = 0; a < npe; ++a) {
      STIFFX_CHECK(tets[e][a] >= 0 && tets[e][a] < n, InputError,
                   "solid mesh element " << e << ": node " << tets[e][a] << " out of range");
      s.nodes[a] = first + tets[e][a];
    }
    model.solids.push_back(s);
  }
  return first;
}

void add_solid_triplets(const Model& model, const DofMap& dofs, std::vector<Triplet>& out) {
  add_element_triplets(SolidProvider(model, dofs), out);
}

SolidProvider::SolidProvider(const Model& m, const DofMap& d)
    : model(m), dofs(d), lame(material_lame(m)) {
  for (std::size_t e = 0; e < model.solids.size(); ++e) check_solid(model, dofs, e);
}

void SolidProvider::element(int e, std::vector<int>& element_dofs, Eigen::MatrixXd& Ke) const {
  const SolidElement& s = model.solids[e];
  solid_element_dofs(dofs, s, element_dofs);
  if (s.type == SolidType::tet10) {
    Tet10Nodes X;
    for (int a = 0; a < 10; ++a) X.col(a) = model.nodes[s.nodes[a]].x;
    Tet10Matrix K;
    compute_tet10_stiffness(X, lame[s.material], K, static_cast<long>(e));
    Ke = K;
  } else {
    Tet4Nodes X;
    for (int a = 0; a < 4; ++a) X.col(a) = model.nodes[s.nodes[a]].x;
    Tet4Matrix K;
    compute_tet4_stiffness(X, lame[s.material], K, static_cast<long>(e));
    Ke = K;
  }
}

SolidStressStiffnessProvider::SolidStressStiffnessProvider(const Model& m, const DofMap& d,
                                                           const VecX& u)
    : model(m), dofs(d), u_full(u), lame(material_lame(m)) {
  STIFFX_CHECK(
      u.size() == d.n_dofs, InputError,
      "stress stiffness: displacement has " << u.size() << " entries, expected " << d.n_dofs);
  for (std::size_t e = 0; e < model.solids.size(); ++e) check_solid(model, dofs, e);
}

void SolidStressStiffnessProvider::element(int e, std::vector<int>& element_dofs,
                                           Eigen::MatrixXd& Ke) const {
  const SolidElement& s = model.solids[e];
  solid_element_dofs(dofs, s, element_dofs);
  if (s.type == SolidType::tet10) {
    Tet10Nodes X;
    Tet10Vector ue;
    for (int a = 0; a < 10; ++a) X.col(a) = model.nodes[s.nodes[a]].x;
    for (int k = 0; k < 30; ++k) ue(k) = u_full(element_dofs[k]);
    Tet10Matrix K;
    compute_tet10_stress_stiffness(X, lame[s.material], ue, K, static_cast<long>(e));
    Ke = K;
  } else {
    Tet4Nodes X;
    Tet4Vector ue;
    for (int a = 0; a < 4; ++a) X.col(a) = model.nodes[s.nodes[a]].x;
    for (int k = 0; k < 12; ++k) ue(k) = u_full(element_dofs[k]);
    Tet4Matrix K;
    compute_tet4_stress_stiffness(X, lame[s.material], ue, K, static_cast<long>(e));
    Ke = K;
  }
}

void add_solid_gravity_load(const Model& model, const DofMap& dofs, const Vec3& g, VecX& f_full) {
  STIFFX_CHECK(f_full.size() == dofs.n_dofs, InputError,
               "gravity load vector has size " << f_full.size() << ", expected " << dofs.n_dofs);
  Tet10Nodes X10;
  Tet10Vector f10;
  Tet4Nodes X4;
  Tet4Vector f4;
  for (std::size_t e = 0; e < model.solids.size(); ++e) {
    check_solid(model, dofs, e);
    const SolidElement& s = model.solids[e];
    const Vec3 b = model.materials[s.material].rho * g;
    if (s.type == SolidType::tet10) {
      for (int a = 0; a < 10; ++a) X10.col(a) = model.nodes[s.nodes[a]].x;
      compute_tet10_body_force(X10, b, f10, static_cast<long>(e));
      for (int a = 0; a < 10; ++a)
        f_full.segment<3>(dofs.first_dof[s.nodes[a]]) += f10.segment<3>(3 * a);
    } else {
      for (int a = 0; a < 4; ++a) X4.col(a) = model.nodes[s.nodes[a]].x;
      compute_tet4_body_force(X4, b, f4, static_cast<long>(e));
      for (int a = 0; a < 4; ++a)
        f_full.segment<3>(dofs.first_dof[s.nodes[a]]) += f4.segment<3>(3 * a);
    }
  }
}

Eigen::Matrix<double, 6, Eigen::Dynamic> distributing_coupling_matrix(
    const Model& model, const DistributingCoupling& c) {
  const int n = static_cast<int>(c.nodes.size());
  STIFFX_CHECK(n >= 3, InputError,
               "distributing coupling '" << c.name << "': needs at least 3 face nodes, got " << n);
  STIFFX_CHECK(c.weights.empty() || static_cast<int>(c.weights.size()) == n, InputError,
               "distributing coupling '" << c.name << "': " << c.weights.size() << " weights for "
                                         << n << " nodes");
  STIFFX_CHECK(c.reference_node >= 0 && c.reference_node < static_cast<int>(model.nodes.size()),
               InputError, "distributing coupling '" << c.name << "': reference node out of range");
  std::vector<double> w(n, 1.0);
  double W = 0.0;
  Vec3 centroid = Vec3::Zero();
  for (int i = 0; i < n; ++i) {
    STIFFX_CHECK(
        c.nodes[i] >= 0 && c.nodes[i] < static_cast<int>(model.nodes.size()), InputError,
        "distributing coupling '" << c.name << "': node " << c.nodes[i] << " out of range");
    if (!c.weights.empty()) w[i] = c.weights[i];
    STIFFX_CHECK(w[i] >= 0.0, InputError,
                 "distributing coupling '" << c.name << "': negative weight " << w[i]);
    W += w[i];
    centroid += w[i] * model.nodes[c.nodes[i]].x;
  }
  STIFFX_CHECK(W > 0.0, InputError, "distributing coupling '" << c.name << "': weights sum to 0");
  centroid /= W;
  // S = Σ w_i (|d_i|² I − d_i d_iᵀ): the weighted "polar inertia" of the face about its centroid.
  Mat3 S = Mat3::Zero();
  for (int i = 0; i < n; ++i) {
    const Vec3 d = model.nodes[c.nodes[i]].x - centroid;
    S += w[i] * (d.squaredNorm() * Mat3::Identity() - d * d.transpose());
  }
  Eigen::SelfAdjointEigenSolver<Mat3> es(S);
  STIFFX_CHECK(es.eigenvalues()(0) > 1e-12 * std::max(es.eigenvalues()(2), 1e-300), InputError,
               "distributing coupling '" << c.name
                                         << "': face nodes are collinear, the rotation of the "
                                            "reference node is undetermined");
  const Mat3 S_inv = S.inverse();
  const Vec3 e = model.nodes[c.reference_node].x - centroid;
  Eigen::Matrix<double, 6, Eigen::Dynamic> G(6, 3 * n);
  for (int i = 0; i < n; ++i) {
    const Vec3 d = model.nodes[c.nodes[i]].x - centroid;
    const Mat3 B_rot = w[i] * S_inv * skew(d);  // θ = Σ B_rot,i u_i
    G.block<3, 3>(0, 3 * i) = (w[i] / W) * Mat3::Identity() - skew(e) * B_rot;
    G.block<3, 3>(3, 3 * i) = B_rot;
  }
  return G;
}

void add_distributing_coupling_constraints(const Model& model, const DofMap& dofs,
                                           ConstraintSet& set) {
  for (const DistributingCoupling& c : model.distributing_couplings) {
    const Eigen::Matrix<double, 6, Eigen::Dynamic> G = distributing_coupling_matrix(model, c);
    STIFFX_CHECK(dofs.n_node_dofs[c.reference_node] == 6, InputError,
                 "distributing coupling '" << c.name << "': reference node " << c.reference_node
                                           << " must have 6 dofs");
    for (int r = 0; r < 6; ++r) {
      LinearConstraint lc;
      lc.name = c.name;
      lc.slave_dof = dofs.first_dof[c.reference_node] + r;
      lc.terms.reserve(G.cols());
      for (int i = 0; i < static_cast<int>(c.nodes.size()); ++i)
        for (int k = 0; k < 3; ++k)
          if (G(r, 3 * i + k) != 0.0)
            lc.terms.push_back({dofs.first_dof[c.nodes[i]] + k, G(r, 3 * i + k)});
      set.add(std::move(lc));
    }
  }
}

}  // namespace stiffx::fem
