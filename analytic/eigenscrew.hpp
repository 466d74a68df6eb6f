#pragma once
/// \file
/// Eigenscrew decomposition of a spatial stiffness (Huang & Schimmels 2000, as used in Zhang 2018
/// eqs 28–31): K Δ e = λ e; each eigenvector is a unit wrench w = (n; ρ × n + h n) in ray
/// coordinates of pitch h = ½ wᵀ Δ w, and K = Σ k_m w_m w_mᵀ with k_m = λ_m / (2 h_m) — a body
/// suspended by six screw springs.
#include <array>

#include "core/types.hpp"

namespace stiffx::analytic {

/// One eigenscrew of K (one row of Zhang 2018 Table III).
struct Eigenscrew {
  double eigenvalue = 0;          ///< λ of K Δ (eq 29) [N, i.e. (N/m)·m or (N·m/rad)/m]
  double pitch = 0;               ///< h = ½ wᵀ Δ w (eq 30) [m/rad]
  double spring_stiffness = 0;    ///< k = λ / (2h) (eq 30) [N/m along the screw]
  double helix_pitch = 0;         ///< p = −2π h, Table III's "p_m (−2π h_m)" [m per turn]
  Vec6 wrench = Vec6::Zero();     ///< unit eigenscrew w = (n; ρ × n + h n), |n| = 1, about the
                                  ///< reference point of K, base frame
  Vec3 direction = Vec3::Zero();  ///< n [-]
  Vec3 point = Vec3::Zero();      ///< ρ, the point of the axis nearest the reference point [m]
};

/// The six eigenscrews of K, sorted by ascending eigenvalue.
struct EigenscrewDecomposition {
  std::array<Eigenscrew, 6> screws;
  /// max |K − Σ k w wᵀ| / max |K|: the decomposition's own reconstruction residual.
  double reconstruction_residual = 0;
};

/// Eigenscrew decomposition of a symmetric positive-definite K (6×6, twist (v; ω) → wrench (f; m)
/// about one point). K Δ is similar to the symmetric Lᵀ Δ L (K = L Lᵀ), so the eigenvalues are
/// real, three positive and three negative. Repeated eigenvalues (e.g. an isotropic K) are
/// accepted: the eigenscrews are then one Δ-orthogonal choice among many and K = Σ k w wᵀ still
/// holds. Throws SingularStiffness if K is not positive definite and Error if an eigenscrew has
/// (numerically) infinite pitch (|n| ≈ 0).
EigenscrewDecomposition compute_eigenscrews(const Mat6& K);

}  // namespace stiffx::analytic
