#pragma once
/// \file
/// Entry points through which solid elements and distributing couplings enter the generic FE
/// pipeline. Owned by the solid part.
#include <vector>

#include "core/spatial.hpp"
#include "fem/constraints.hpp"
#include "fem/dof_map.hpp"
#include "fem/element/solid_common.hpp"
#include "fem/model.hpp"

namespace stiffx::fem {

/// Adds a tetrahedral mesh given as plain arrays (e.g. from meshes/): one 3-DOF node per entry of
/// `nodes` and one solid element per entry of `tets`.
/// \param nodes    node coordinates [m], base frame
/// \param tets     connectivity in VTK = CalculiX order (first 4 entries used for Tet4), indices
///                 into `nodes`
/// \param type     element type of every entry
/// \param material index into model.materials; \param body optional body label
/// \return model index of nodes[0]; mesh node i becomes model node (return value + i).
int add_solid_mesh(Model& model, const std::vector<Vec3>& nodes,
                   const std::vector<std::array<int, 10>>& tets, SolidType type, int material,
                   int body = -1);

/// Appends the stiffness triplets (full dofs, base frame) of every solid element of the model
/// (the reference path of assemble_stiffness; solves use fem/reduced_assembly.hpp).
void add_solid_triplets(const Model& model, const DofMap& dofs, std::vector<Triplet>& out);

/// Element provider (fem/assembly.hpp) for the solid elements of a model: tet10 gives 30 dofs,
/// tet4 12. `element` is const and thread-safe (no shared scratch).
struct SolidProvider {
  /// Checks every element's material and nodes (InputError naming the element).
  SolidProvider(const Model& model, const DofMap& dofs);
  const Model& model;                ///< the model whose solids are assembled
  const DofMap& dofs;                ///< its dof numbering
  std::vector<LameParameters> lame;  ///< per material
  /// Number of solid elements.
  int n_elements() const { return static_cast<int>(model.solids.size()); }
  /// Full dofs (3 per node, element node order) and base-frame stiffness of solid e. Throws
  /// BadElement (with the element id) for an inverted or degenerate element.
  void element(int e, std::vector<int>& element_dofs, Eigen::MatrixXd& Ke) const;
};

/// Element provider (fem/assembly.hpp) of the solids' stress (geometric) stiffness K_σ
/// (fem/element/tet10_stress_stiffness.hpp, tet4_stress_stiffness.hpp) under the stress of the
/// linear static displacement u_full (σ = D B u_e at the quadrature points; a body force does not
/// enter the stress recovery). Same dofs and element order as SolidProvider.
struct SolidStressStiffnessProvider {
  /// Checks every element (InputError) and the size of u_full (n_full).
  SolidStressStiffnessProvider(const Model& model, const DofMap& dofs, const VecX& u_full);
  const Model& model;                ///< the model whose solids are assembled
  const DofMap& dofs;                ///< its dof numbering
  const VecX& u_full;                ///< static displacement [m] (full dofs)
  std::vector<LameParameters> lame;  ///< per material
  /// Number of solid elements.
  int n_elements() const { return static_cast<int>(model.solids.size()); }
  /// Full dofs and base-frame K_σ of solid e; BadElement for an inverted element.
  void element(int e, std::vector<int>& element_dofs, Eigen::MatrixXd& Ke) const;
};

/// Adds the consistent gravity load of every solid element to f_full (size n_full) for
/// acceleration g [m/s², base frame].
void add_solid_gravity_load(const Model& model, const DofMap& dofs, const Vec3& g, VecX& f_full);

/// The RBE3 relation of one distributing coupling: [u_r; θ_r] = G [u_1; …; u_n] (6 × 3n), the
/// weighted least-squares rigid motion of the face nodes (Nastran RBE3): with weights w_i,
/// centroid c = Σ w_i x_i / W and d_i = x_i − c,
///   θ_r = S⁻¹ Σ w_i d_i × u_i,  S = Σ w_i (|d_i|² I − d_i d_iᵀ),
///   u_r = Σ w_i u_i / W + θ_r × (x_r − c).
/// G reproduces every rigid motion of the face exactly, so the nodal forces Gᵀ F it applies are
/// statically equivalent to the reference wrench F; it adds no stiffness to the face.
/// Throws InputError for fewer than 3 nodes, bad weights or collinear nodes.
Eigen::Matrix<double, 6, Eigen::Dynamic> distributing_coupling_matrix(
    const Model& model, const DistributingCoupling& coupling);

/// Adds the RBE3 constraints of every distributing coupling (reference node = slave of its face
/// nodes) to the set.
void add_distributing_coupling_constraints(const Model& model, const DofMap& dofs,
                                           ConstraintSet& set);

}  // namespace stiffx::fem
