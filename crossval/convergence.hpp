#pragma once
/// \file
/// Mesh-convergence bookkeeping (in the manner of MFEM's ConvergenceStudy): the levels of a
/// solid-model refinement study, and Richardson extrapolation with the grid convergence index
/// of one quantity over its three finest levels.
#include <string>
#include <vector>

#include "core/types.hpp"

namespace stiffx::crossval {

/// One level of the solid mesh convergence study.
struct ConvergenceLevel {
  double size_factor = 0;  ///< h / d [-]
  int n_elements = 0;      ///< tet10 elements
  int n_dofs = 0;          ///< full dofs
  double h_eff = 0;        ///< representative size (V / n_elements)^(1/3) [m] (Celik et al. 2008)
  double seconds = 0;      ///< build + solve wall time [s]
  Vec6 K_ii = Vec6::Zero();
  Vec6 inv_C_ii = Vec6::Zero();
  Mat6 K = Mat6::Zero();  ///< the level's full K (RBE2 end faces)
};

/// Richardson extrapolation and GCI of one quantity on the three finest levels (Roache; the
/// procedure of Celik et al. 2008, J. Fluids Eng. 130, 078001, for non-constant ratios).
struct ConvergenceEstimate {
  bool valid = false;       ///< false: oscillatory or converged to round-off (see note)
  std::string note;         ///< e.g. "oscillatory convergence"
  double r21 = 0, r32 = 0;  ///< refinement ratios h2/h1, h3/h2 (1 = finest)
  double order = 0;         ///< observed order p
  double extrapolated = 0;  ///< φ_ext
  double gci_fine = 0;      ///< GCI of the finest level, Fs = 1.25, order p_gci (relative)
  /// Order used in the GCI: min(p, formal order) (Roache's conservative choice when the observed
  /// order exceeds the formal one, i.e. the coarse level is not yet asymptotic).
  double p_gci = 0;
  double e_a21 = 0;  ///< |φ1 − φ2| / |φ1|
};

/// A solid mesh convergence study: its levels (coarse to fine), the estimate per dof of K_ii,
/// and what was run (or why not).
struct ConvergenceStudy {
  std::vector<ConvergenceLevel> levels;   ///< coarse to fine
  std::vector<ConvergenceEstimate> K_ii;  ///< per dof (6) when ≥ 3 levels
  std::string note;                       ///< what was run, or why not
};

/// Richardson / GCI for values phi[0..2] on levels with sizes h[0..2], coarse to fine.
/// \param formal_order the discretisation's formal order of convergence of phi (tet10
///        stiffness: 4, twice the displacement order in energy) caps the order in the GCI.
ConvergenceEstimate richardson_gci(const double h[3], const double phi[3], double formal_order = 4);

}  // namespace stiffx::crossval
