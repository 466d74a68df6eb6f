#pragma once
/// \file
/// Linear 4-node tetrahedron (tet4, constant strain), isotropic linear elasticity.
///
/// Node order as VTK cell 10 / CalculiX C3D4 / gmsh type 4 (all identical). Dofs node-major
/// [u0x u0y u0z ... u3z] [m]. The strain is constant, so one-point integration is exact.
#include "core/types.hpp"
#include "fem/element/solid_common.hpp"

namespace stiffx::fem {

/// Nodal coordinates of one tet4, one column per node [m].
using Tet4Nodes = Eigen::Matrix<double, 3, 4>;
/// 12×12 element stiffness [N/m].
using Tet4Matrix = Eigen::Matrix<double, 12, 12>;
/// 12-vector of nodal forces [N] or displacements [m].
using Tet4Vector = Eigen::Matrix<double, 12, 1>;

/// Element stiffness K = V Bᵀ D B (exact).
/// \param X 3×4 nodal coordinates [m]; \param lame Lamé constants [Pa]
/// \param K output 12×12 [N/m]; \param element_id quoted in the BadElement message
/// \throws BadElement when the signed volume is ≤ 0.
void compute_tet4_stiffness(const Tet4Nodes& X, const LameParameters& lame, Tet4Matrix& K,
                            long element_id = -1);

/// Consistent nodal forces of a body force density b [N/m³]: each node gets V b / 4.
void compute_tet4_body_force(const Tet4Nodes& X, const Vec3& b, Tet4Vector& f,
                             long element_id = -1);

/// Signed volume [m³] (positive for the right-handed node order).
double tet4_signed_volume(const Tet4Nodes& X);

/// Constant Cauchy stress (Voigt [xx yy zz xy yz zx], Pa) from nodal displacements u [m].
Vec6 compute_tet4_stress(const Tet4Nodes& X, const LameParameters& lame, const Tet4Vector& u,
                         long element_id = -1);

}  // namespace stiffx::fem
