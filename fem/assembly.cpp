#include "fem/assembly.hpp"

#include "core/errors.hpp"
#include "fem/element/connector_spring.hpp"
#include "fem/element/superelement.hpp"
#include "fem/element/timoshenko_beam.hpp"
#include "fem/solid_assembly.hpp"

namespace stiffx::fem {

namespace {
void node_dofs(const DofMap& dofs, int node, std::vector<int>& out) {
  for (int i = 0; i < dofs.n_node_dofs[node]; ++i) out.push_back(dofs.first_dof[node] + i);
}
}  // namespace

void BeamProvider::element(int e, std::vector<int>& element_dofs, Eigen::MatrixXd& Ke) const {
  const BeamElement& b = model.beams[e];
  element_dofs.clear();
  node_dofs(dofs, b.node_a, element_dofs);
  node_dofs(dofs, b.node_b, element_dofs);
  Ke = timoshenko_global_stiffness(model, b);
}

void ConnectorSpringProvider::element(int e, std::vector<int>& element_dofs,
                                      Eigen::MatrixXd& Ke) const {
  const Connector& c = model.connectors[e];
  element_dofs.clear();
  if (!has_spring(c)) {
    Ke.resize(0, 0);
    return;
  }
  node_dofs(dofs, c.node_a, element_dofs);
  node_dofs(dofs, c.node_b, element_dofs);
  Ke = connector_spring_stiffness(c);
}

void SuperElementProvider::element(int e, std::vector<int>& element_dofs,
                                   Eigen::MatrixXd& Ke) const {
  const SuperElement& s = model.superelements[e];
  element_dofs.clear();
  for (int n : s.nodes) node_dofs(dofs, n, element_dofs);
  Ke = superelement_global_stiffness(s);
}

std::vector<Triplet> assemble_triplets(const Model& model, const DofMap& dofs) {
  std::vector<Triplet> triplets;
  std::size_t n_spring = 0;
  for (const Connector& c : model.connectors) n_spring += has_spring(c) ? 144 : 0;
  triplets.reserve(144 * model.beams.size() + n_spring + 900 * model.solids.size());
  add_element_triplets(BeamProvider{model, dofs}, triplets);
  add_element_triplets(ConnectorSpringProvider{model, dofs}, triplets);
  add_element_triplets(SuperElementProvider{model, dofs}, triplets);
  add_solid_triplets(model, dofs, triplets);
  return triplets;
}

SparseMatrix assemble_stiffness(const Model& model, const DofMap& dofs) {
  const std::vector<Triplet> triplets = assemble_triplets(model, dofs);
  SparseMatrix K(dofs.n_dofs, dofs.n_dofs);
  K.setFromTriplets(triplets.begin(), triplets.end());
  return K;
}

VecX assemble_gravity_load(const Model& model, const DofMap& dofs, const Vec3& g) {
  VecX f = VecX::Zero(dofs.n_dofs);
  for (const BeamElement& b : model.beams) {
    const Vec12 fe = timoshenko_gravity_load(model, b, g);
    f.segment<6>(dofs.first_dof[b.node_a]) += fe.head<6>();
    f.segment<6>(dofs.first_dof[b.node_b]) += fe.tail<6>();
  }
  add_solid_gravity_load(model, dofs, g, f);
  return f;
}

}  // namespace stiffx::fem
