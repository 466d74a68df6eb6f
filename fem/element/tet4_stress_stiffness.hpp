#pragma once
/// \file
/// Stress (geometric) stiffness of the linear tetrahedron (tet4): with the constant Cauchy
/// stress σ and the constant shape-function gradients ∇N_a, K_σ,ab = V (∇N_aᵀ σ ∇N_b) I₃
/// (exact). Node order and dofs as fem/element/tet4.hpp; see tet10_stress_stiffness.hpp for
/// the derivation.
#include "fem/element/tet4.hpp"

namespace stiffx::fem {

/// K_σ of a tet4 under the constant stress sigma.
/// \param X 3×4 nodal coordinates [m]; \param sigma Voigt [xx yy zz xy yz zx] [Pa]
/// \param K output 12×12 [N/m], symmetric; \param element_id quoted in the BadElement message
/// \throws BadElement when the signed volume is ≤ 0.
void compute_tet4_stress_stiffness(const Tet4Nodes& X, const Vec6& sigma, Tet4Matrix& K,
                                   long element_id = -1);

/// K_σ of the stress the element's nodal displacement u [m] produces (compute_tet4_stress).
void compute_tet4_stress_stiffness(const Tet4Nodes& X, const LameParameters& lame,
                                   const Tet4Vector& u, Tet4Matrix& K, long element_id = -1);

}  // namespace stiffx::fem
