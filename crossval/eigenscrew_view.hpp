#pragma once
/// \file
/// Eigenscrew decomposition of a 6×6 stiffness for reports and glyphs: K t = λ Δ t with the
/// exchange Δ = [0 I; I 0] (Zhang 2018 eqs 28–31 after Patterson & Lipkin): each eigen-twist t
/// is a screw whose wrench K t lies on the same line with the same pitch.
#include <vector>

#include "core/types.hpp"

namespace stiffx::crossval {

/// One eigenscrew.
struct EigenScrew {
  double eigenvalue = 0;           ///< λ [N] (a stiffness times a length over a length·rad)
  double pitch = 0;                ///< [m/rad]
  Vec3 direction = Vec3::UnitZ();  ///< unit axis, base frame
  Vec3 point = Vec3::Zero();       ///< point of the axis closest to the reference point [m]
};

/// The six eigenscrews of K (about `ref`, base frame), sorted by eigenvalue ascending.
/// Eigenvalues with a relative imaginary part above 1e-8 are skipped (not expected for SPD K).
std::vector<EigenScrew> eigenscrews(const Mat6& K, const Vec3& ref);

}  // namespace stiffx::crossval
