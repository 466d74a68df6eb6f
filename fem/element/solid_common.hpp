#pragma once
/// \file
/// Pieces shared by the solid (continuum) elements: isotropic elasticity, the Voigt convention,
/// tetrahedral quadrature and the von Mises equivalent stress.
///
/// Voigt order used by every solid element in stiffx: [xx yy zz xy yz zx], shear strains as
/// engineering strains (γ = 2ε). Stresses are in Pa, strains dimensionless.
#include <array>

#include "core/types.hpp"

namespace stiffx::fem {

/// Lamé constants of an isotropic linear-elastic material.
struct LameParameters {
  double lambda = 0.0;  ///< first Lamé constant λ [Pa]
  double mu = 0.0;      ///< shear modulus μ = G [Pa]
};

/// Lamé constants from Young's modulus and Poisson's ratio.
/// \param E  Young's modulus [Pa], > 0
/// \param nu Poisson's ratio, in (−1, 0.5)
/// \throws InputError when E or ν is outside its admissible range.
LameParameters lame_from_young_poisson(double E, double nu);

/// 6×6 isotropic elasticity matrix D (σ = D ε) in the Voigt order [xx yy zz xy yz zx].
/// \param E [Pa], \param nu [-]
Mat6 isotropic_elasticity_matrix(double E, double nu);

/// Von Mises equivalent stress of a Voigt stress [xx yy zz xy yz zx] [Pa].
double von_mises(const Vec6& sigma);

/// One point of a tetrahedral quadrature rule in the reference tetrahedron
/// {ξ, η, ζ ≥ 0, ξ + η + ζ ≤ 1} (volume 1/6).
struct TetQuadraturePoint {
  std::array<double, 3> xi;  ///< reference coordinates (ξ, η, ζ)
  double weight;             ///< weight; the weights of a rule sum to 1/6
};

/// The symmetric 4-point rule, exact for polynomials of degree 2 (Keast / Hammer–Stroud). It is
/// the rule of CalculiX/Abaqus C3D10, which is why stiffx uses it for tet10: a straight-edged
/// tet10 has a constant Jacobian, so BᵀDB is quadratic and the rule is exact.
const std::array<TetQuadraturePoint, 4>& tet_rule_4point();

}  // namespace stiffx::fem
