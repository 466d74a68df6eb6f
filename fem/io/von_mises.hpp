#pragma once
/// \file
/// Per-element stresses of the solid elements for output (e.g. VTK cell arrays).
#include <vector>

#include "fem/dof_map.hpp"
#include "fem/io/vtk.hpp"
#include "fem/model.hpp"

namespace stiffx::fem {

/// Stresses of every solid element (model order) for one displacement field.
struct SolidStressData {
  /// Volume-weighted mean Cauchy stress of each element, Voigt [xx yy zz xy yz zx] [Pa] (the mean
  /// over the element's quadrature points: the 4 Gauss points of a tet10, the constant stress of
  /// a tet4).
  std::vector<Vec6> mean_stress;
  std::vector<double> von_mises;      ///< von Mises of mean_stress [Pa]
  std::vector<double> von_mises_max;  ///< largest von Mises over the quadrature points [Pa]
};

/// Computes SolidStressData for the full displacement vector u_full (size dofs.n_dofs, base
/// frame [m]). Throws InputError on a size mismatch, BadElement on an invalid element.
void compute_solid_stresses(const Model& model, const DofMap& dofs, const VecX& u_full,
                            SolidStressData& data);

/// The stresses as VTK cell arrays on the solid cells: "von_mises" (1), "von_mises_max" (1) and
/// "stress" (6, Voigt [xx yy zz xy yz zx]), all in Pa.
std::vector<VtkArray> solid_stress_vtk_arrays(const SolidStressData& data);

}  // namespace stiffx::fem
