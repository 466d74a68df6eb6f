#pragma once
/// \file
/// Generic assembly: any element provider → triplets → compressed sparse matrix. The loop knows
/// no element type and never calls a solver (LehrFEM++ style, docs/architecture.md, "Conventions").
/// This full-matrix path is the reference (tests, reactions); solves assemble the reduced matrix
/// directly through the same providers (fem/reduced_assembly.hpp).
#include <Eigen/Sparse>
#include <vector>

#include "fem/constraints.hpp"
#include "fem/dof_map.hpp"
#include "fem/model.hpp"

namespace stiffx::fem {

/// Adds the triplets of every element of `provider`.
///
/// A provider has `int n_elements() const` and
/// `void element(int e, std::vector<int>& dofs, Eigen::MatrixXd& Ke) const` filling the full
/// dof indices of element e and its (dofs.size())² stiffness in the base frame.
template <class Provider>
void add_element_triplets(const Provider& provider, std::vector<Triplet>& out) {
  std::vector<int> dofs;
  Eigen::MatrixXd Ke;
  const int n = provider.n_elements();
  for (int e = 0; e < n; ++e) {
    provider.element(e, dofs, Ke);
    const int m = static_cast<int>(dofs.size());
    // Zeros are kept: the pattern must not depend on the pose (an entry that happens to vanish
    // at one orientation would change it and defeat the reuse of the symbolic analysis).
    for (int j = 0; j < m; ++j)
      for (int i = 0; i < m; ++i) out.emplace_back(dofs[i], dofs[j], Ke(i, j));
  }
}

/// Element provider for the Timoshenko beams of a model.
struct BeamProvider {
  const Model& model;  ///< the model whose beams are assembled
  const DofMap& dofs;  ///< its dof numbering
  /// Number of beams.
  int n_elements() const { return static_cast<int>(model.beams.size()); }
  /// Full dofs (12) and base-frame stiffness (12×12, timoshenko_global_stiffness) of beam e.
  void element(int e, std::vector<int>& element_dofs, Eigen::MatrixXd& Ke) const;
};

/// Element provider for the spring components of the connectors of a model (connectors without
/// springs give an empty element).
struct ConnectorSpringProvider {
  const Model& model;  ///< the model whose connector springs are assembled
  const DofMap& dofs;  ///< its dof numbering
  /// Number of connectors.
  int n_elements() const { return static_cast<int>(model.connectors.size()); }
  /// Full dofs (12) and 12×12 spring stiffness (connector_spring_stiffness) of connector e;
  /// empty if it has no spring component.
  void element(int e, std::vector<int>& element_dofs, Eigen::MatrixXd& Ke) const;
};

/// Element provider for the superelements (condensed bodies) of a model.
struct SuperElementProvider {
  const Model& model;  ///< the model whose superelements are assembled
  const DofMap& dofs;  ///< its dof numbering
  /// Number of superelements.
  int n_elements() const { return static_cast<int>(model.superelements.size()); }
  /// Full dofs (6 per node) and base-frame stiffness (superelement_global_stiffness) of
  /// superelement e.
  void element(int e, std::vector<int>& element_dofs, Eigen::MatrixXd& Ke) const;
};

/// Stiffness triplets (full dofs, base frame) of every element of the model: beams, connector
/// springs, superelements and solids (fem/solid_assembly.hpp). Duplicates are summed by the
/// consumer.
std::vector<Triplet> assemble_triplets(const Model& model, const DofMap& dofs);

/// Full (unreduced) stiffness of the whole model, n_full × n_full, both triangles stored.
SparseMatrix assemble_stiffness(const Model& model, const DofMap& dofs);

/// Full consistent gravity load vector (base frame) [N, N·m] for acceleration g [m/s²]:
/// beams (timoshenko_gravity_load) and solids (fem/solid_assembly.hpp).
VecX assemble_gravity_load(const Model& model, const DofMap& dofs, const Vec3& g);

}  // namespace stiffx::fem
