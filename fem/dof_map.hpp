#pragma once
/// \file
/// Node → global dof numbering for mixed 6-DOF (beam / reference) and 3-DOF (solid) nodes.
#include <vector>

#include "fem/model.hpp"

namespace stiffx::fem {

/// Global ("full", before elimination) dof numbering: node n owns dofs
/// first_dof[n] … first_dof[n] + n_node_dofs[n] − 1, ordered [ux uy uz (θx θy θz)].
struct DofMap {
  std::vector<int> first_dof;    ///< per node
  std::vector<int> n_node_dofs;  ///< per node: 6 or 3
  int n_dofs = 0;                ///< total number of full dofs

  /// Global index of local dof `i` (0..5) of `node`. Debug-checked.
  int dof(int node, int i) const;
};

/// Numbers the dofs of every node in node order. Throws InputError if a node has neither 3 nor 6
/// dofs.
DofMap build_dof_map(const Model& model);

}  // namespace stiffx::fem
