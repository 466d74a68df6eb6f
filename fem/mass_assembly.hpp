#pragma once
/// \file
/// Mass assembly (docs/architecture.md, "FE modelling", mass): element mass providers in the form
/// of the generic assembly (fem/assembly.hpp) — beams (fem/element/beam_mass.hpp), tet10/tet4
/// (fem/element/tet10_mass.hpp, tet4_mass.hpp), nodal rigid masses (Model::masses: the rigid
/// platform, point masses). Connectors and couplings are massless. The reduced mass is Tᵀ M T with
/// the same elimination u = T q as the stiffness, so an RBE2-tied face or a joint's slave node
/// carries its mass onto its masters.
#include <vector>

#include "fem/constraints.hpp"
#include "fem/dof_map.hpp"
#include "fem/element/beam_mass.hpp"
#include "fem/model.hpp"

namespace stiffx::fem {

/// 6×6 mass of a nodal rigid mass about its node (base frame):
/// [[m I, −m [c]×], [m [c]×, J_c − m [c]×[c]×]].
Mat6 nodal_mass_matrix(const NodalMass& m);

/// Element provider (fem/assembly.hpp) of the beams' mass.
struct BeamMassProvider {
  const Model& model;   ///< the model whose beams are assembled
  const DofMap& dofs;   ///< its dof numbering
  MassOptions options;  ///< formulation
  /// Number of beams.
  int n_elements() const { return static_cast<int>(model.beams.size()); }
  /// Full dofs (12) and base-frame mass (beam_global_mass) of beam e.
  void element(int e, std::vector<int>& element_dofs, Eigen::MatrixXd& Me) const;
};

/// Element provider of the solids' mass (tet10: 30 dofs, tet4: 12).
struct SolidMassProvider {
  const Model& model;   ///< the model whose solids are assembled
  const DofMap& dofs;   ///< its dof numbering
  MassOptions options;  ///< consistent or lumped
  /// Number of solid elements.
  int n_elements() const { return static_cast<int>(model.solids.size()); }
  /// Full dofs and base-frame mass of solid e. Throws BadElement for an inverted element.
  void element(int e, std::vector<int>& element_dofs, Eigen::MatrixXd& Me) const;
};

/// Element provider of the nodal masses (6×6 at a 6-DOF node, 3×3 at a 3-DOF node).
struct NodalMassProvider {
  const Model& model;  ///< the model whose nodal masses are assembled
  const DofMap& dofs;  ///< its dof numbering
  /// Number of nodal masses.
  int n_elements() const { return static_cast<int>(model.masses.size()); }
  /// Full dofs and mass of nodal mass e. Throws InputError for a bad node, a negative mass or
  /// inertia, or an offset / inertia at a 3-DOF node.
  void element(int e, std::vector<int>& element_dofs, Eigen::MatrixXd& Me) const;
};

/// Full (unreduced) mass of the whole model, n_full × n_full, both triangles stored.
SparseMatrix assemble_mass(const Model& model, const DofMap& dofs, const MassOptions& options = {});

/// Rigid-body displacement fields about `point` [m], base frame: n_full × 6, column j the full
/// dofs of the unit twist e_j = (v; ω) at the point (u = v + ω × (x − point), θ = ω).
MatX rigid_body_modes(const Model& model, const DofMap& dofs, const Vec3& point);

/// 6×6 rigid-body mass of the model about `point`: Rᵀ M R (R = rigid_body_modes). Its
/// translational block is the total mass times I, its rotational block the inertia tensor.
Mat6 rigid_body_mass(const Model& model, const DofMap& dofs, const SparseMatrix& M_full,
                     const Vec3& point);

}  // namespace stiffx::fem
