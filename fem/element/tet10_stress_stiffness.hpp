#pragma once
/// \file
/// Stress (geometric, initial-stress) stiffness of the quadratic tetrahedron (tet10).
///
/// With the Green–Lagrange strain E = ½(H + Hᵀ + HᵀH), H = ∂u/∂X, a prestress σ does the
/// second-order work ½ ∫ σ : HᵀH dV, whose Hessian in the nodal displacements is
///   K_σ = ∫ Gᵀ S G dV,  i.e. the 3×3 blocks  K_σ,ab = (∇N_aᵀ σ ∇N_b) I₃,
/// ∇N_a the physical gradient of shape function a and σ the 3×3 Cauchy stress of the linear
/// static state (σ = D B u_e). Node order, dofs (node-major) and quadrature (the 4-point rule of
/// tet_rule_4point(), the rule of the stiffness and of CalculiX C3D10) are those of
/// fem/element/tet10.hpp. On a straight-edged element ∇N_a is linear: the rule is exact for a
/// uniform σ (quadratic integrand), not for the linear σ of a tet10 displacement (cubic); it is
/// the rule CalculiX integrates its C3D10 stress stiffness with.
#include "fem/element/tet10.hpp"

namespace stiffx::fem {

/// Voigt stresses at the 4 quadrature points, one column each (order of tet_rule_4point()),
/// [xx yy zz xy yz zx] [Pa].
using Tet10QuadratureStresses = Eigen::Matrix<double, 6, 4>;

/// K_σ = Σ_g w_g det J_g Gᵀ S_g G from given quadrature-point stresses.
/// \param X      3×10 nodal coordinates [m], VTK order
/// \param sigma  6×4 Voigt stresses at the quadrature points [Pa]
/// \param K      output 30×30 [N/m], symmetric (bit for bit), dofs node-major
/// \param element_id id quoted in the BadElement message
/// \throws BadElement when det J ≤ 0 at a quadrature point.
void compute_tet10_stress_stiffness(const Tet10Nodes& X, const Tet10QuadratureStresses& sigma,
                                    Tet10Matrix& K, long element_id = -1);

/// K_σ of the stress the element's nodal displacement u produces (σ = D B u at each
/// quadrature point, compute_tet10_quadrature_stresses).
/// \param u 30-vector of nodal displacements [m], node-major
void compute_tet10_stress_stiffness(const Tet10Nodes& X, const LameParameters& lame,
                                    const Tet10Vector& u, Tet10Matrix& K, long element_id = -1);

}  // namespace stiffx::fem
