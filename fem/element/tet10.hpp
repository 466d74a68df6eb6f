#pragma once
/// \file
/// Quadratic 10-node tetrahedron (tet10), isotropic linear elasticity.
///
/// Node order, reference coordinates and shape functions are those of the reference element in
/// core/tet10_reference.hpp: the VTK (cell type 24) = CalculiX C3D10 order, corners 0–3, then the
/// midside nodes of edges (0,1), (1,2), (2,0), (0,3), (1,3), (2,3). Degrees of freedom are
/// node-major: [u0x u0y u0z u1x ... u9z] [m].
///
/// Quadrature: the 4-point degree-2 rule (solid_common.hpp). For straight edges the Jacobian is
/// constant and the stiffness integrand BᵀDB is quadratic, so the rule is exact. For curved
/// (isoparametric) elements no polynomial rule is exact (B is rational); the 4-point rule is the
/// one CalculiX and Abaqus use for C3D10 and it keeps the full rank (30 − 6 = 24, checked by a
/// test), so stiffx matches ccx on identical curved meshes to round-off.
#include <array>

#include "core/tet10_reference.hpp"
#include "core/types.hpp"
#include "fem/element/solid_common.hpp"

namespace stiffx::fem {

/// Nodal coordinates of one tet10, one column per node (VTK order) [m].
using Tet10Nodes = Eigen::Matrix<double, 3, 10>;
/// 30×30 element stiffness [N/m], dofs node-major.
using Tet10Matrix = Eigen::Matrix<double, 30, 30>;
/// 30-vector of nodal forces [N] or displacements [m], node-major.
using Tet10Vector = Eigen::Matrix<double, 30, 1>;

/// The 10 shape functions at reference point xi = (ξ, η, ζ), VTK order: the reference element's
/// (core/tet10_reference.hpp).
inline Eigen::Matrix<double, 10, 1> tet10_shape(const std::array<double, 3>& xi) {
  return tet10_reference::shape(xi);
}

/// Derivatives ∂N_a/∂ξ_k (10×3, rows in VTK order) at reference point xi: the reference
/// element's (core/tet10_reference.hpp).
inline Eigen::Matrix<double, 10, 3> tet10_shape_derivatives(const std::array<double, 3>& xi) {
  return tet10_reference::shape_derivatives(xi);
}

/// Element stiffness K = ∫ Bᵀ D B dV with the 4-point rule.
/// \param X          3×10 nodal coordinates [m], VTK order
/// \param lame       Lamé constants [Pa]
/// \param K          output 30×30 [N/m], symmetric
/// \param element_id id quoted in the BadElement message
/// \throws BadElement when det J ≤ 0 (inverted or degenerate) at a quadrature point.
void compute_tet10_stiffness(const Tet10Nodes& X, const LameParameters& lame, Tet10Matrix& K,
                             long element_id = -1);

/// Consistent nodal forces of a body force density, f_a = ∫ N_a b dV (4-point rule; exact for a
/// straight-edged element, where corners get −V b/20 and midsides V b/5).
/// \param X 3×10 nodal coordinates [m]; \param b body force per volume, e.g. ρ g [N/m³]
/// \param f output 30-vector [N]; \param element_id for the BadElement message
void compute_tet10_body_force(const Tet10Nodes& X, const Vec3& b, Tet10Vector& f,
                              long element_id = -1);

/// Element volume [m³] by the 4-point rule (exact for straight edges).
double compute_tet10_volume(const Tet10Nodes& X, long element_id = -1);

/// Smallest det J over the 4 quadrature points and the 10 nodes, divided by 6·(volume), a
/// dimensionless quality measure: 1 for a straight-edged element, ≤ 0 for an invalid one.
double tet10_min_scaled_jacobian(const Tet10Nodes& X);

/// Cauchy stress (Voigt [xx yy zz xy yz zx], Pa) at reference point xi.
/// \param u 30-vector of nodal displacements [m]
Vec6 compute_tet10_stress(const Tet10Nodes& X, const LameParameters& lame, const Tet10Vector& u,
                          const std::array<double, 3>& xi, long element_id = -1);

/// The 4 quadrature-point stresses, one column each (Voigt, Pa), in the order of
/// tet_rule_4point().
Eigen::Matrix<double, 6, 4> compute_tet10_quadrature_stresses(const Tet10Nodes& X,
                                                              const LameParameters& lame,
                                                              const Tet10Vector& u,
                                                              long element_id = -1);

}  // namespace stiffx::fem
