#include "fem/dof_map.hpp"

#include "core/errors.hpp"

namespace stiffx::fem {

int DofMap::dof(int node, int i) const {
  STIFFX_ASSERT(node >= 0 && node < static_cast<int>(first_dof.size()));
  STIFFX_ASSERT(i >= 0 && i < n_node_dofs[node]);
  return first_dof[node] + i;
}

DofMap build_dof_map(const Model& model) {
  DofMap m;
  m.first_dof.reserve(model.nodes.size());
  m.n_node_dofs.reserve(model.nodes.size());
  for (std::size_t i = 0; i < model.nodes.size(); ++i) {
    const int n = model.nodes[i].n_dofs;
    STIFFX_CHECK(n == 6 || n == 3, InputError, "node " << i << " has " << n << " dofs");
    m.first_dof.push_back(m.n_dofs);
    m.n_node_dofs.push_back(n);
    m.n_dofs += n;
  }
  return m;
}

}  // namespace stiffx::fem
