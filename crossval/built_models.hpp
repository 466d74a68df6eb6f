#pragma once
/// \file
/// The built models as data (docs/architecture.md, "crossval layers": data): what the builders
/// produce and the FE writers (VTK, CalculiX deck, .msh) read, without either side including the
/// other. A built model is not changed by solving it (Model/Data split); FeResult is the solve's
/// output.
#include <string>
#include <vector>

#include "analytic/overall_jacobian.hpp"
#include "crossval/pose.hpp"
#include "fem/model.hpp"

namespace stiffx::crossval {

/// The analytic model at one pose.
struct AnalyticResult {
  analytic::OverallJacobian jacobian;  ///< rows about the reference point, base frame
  Mat6 K = Mat6::Zero();               ///< 6×6 stiffness about the reference point, base frame
  /// Per limb: number of transmitted wrenches (constraint + actuation) and of constraints.
  std::vector<int> n_wrenches, n_constraints;
  /// Limbs' wrench bases W (6×m each), about the reference point, base frame.
  std::vector<MatX> wrench_bases;
};

/// The beam FE model and the bookkeeping needed to report on it.
struct BeamModel {
  fem::Model model;
  int reference_node = -1;  ///< the rigid platform's 6-DOF reference node
  /// Per connector: the placed joint it comes from (for glyphs and messages).
  std::vector<const PlacedJoint*> connector_joints;
  /// Per beam element: limb index (for output).
  std::vector<int> beam_limb;
  /// Per beam element: its segment in the limb (0-based, base → platform); −1 for a
  /// platform-spider element (buckling modes name the segment that buckles).
  std::vector<int> beam_segment;
};

/// The solid FE model and the bookkeeping needed to report on it.
struct SolidModel {
  fem::Model model;
  int reference_node = -1;  ///< the rigid platform's 6-DOF reference node
  /// Per connector: the placed joint it comes from (for glyphs and messages).
  std::vector<const PlacedJoint*> connector_joints;
  std::vector<int> solid_limb;  ///< per solid element: limb index
  int n_elements = 0;           ///< tet10 elements
  int n_nodes = 0;              ///< solid (3-DOF) nodes
  double size_factor = 0;       ///< h / d used [-]
  double h_min = 0, h_max = 0;  ///< smallest / largest target element size over the segments [m]
  int n_straightened_elements = 0;  ///< curved tets gmsh left invalid, made straight-edged
};

/// The condensed solid model at one pose: the beam model's topology (ground, joints as
/// connectors, rigid platform) with each link segment one two-node superelement
/// (fem::SuperElement), condensed from its tet10 mesh (crossval/condensed_builder.hpp).
struct CondensedSolidModel {
  fem::Model model;
  int reference_node = -1;  ///< the rigid platform's 6-DOF reference node
  /// Per connector: the placed joint it comes from (for messages).
  std::vector<const PlacedJoint*> connector_joints;
  int n_exact = 0;  ///< superelements condensed at the segment's own length
  /// Superelements of variable-length segments condensed at a nearby reference length and
  /// adjusted by a Timoshenko length change (docs/architecture.md, "Superelements").
  int n_length_adjusted = 0;
  double max_length_change = 0;  ///< largest |L − L_ref| over the adjusted segments [m]
  double size_factor = 0;        ///< h / d of the meshes [-]
  int n_elements = 0;            ///< tet10 elements behind the superelements (each mesh once)
};

/// Result of an FE model (beam or solid) at one pose.
struct FeResult {
  Mat6 K = Mat6::Zero();  ///< base frame, about the reference point
  Mat6 C = Mat6::Zero();
  int n_dofs = 0;                       ///< full dofs
  int n_reduced_dofs = 0;               ///< after elimination of rigid components
  double seconds = 0;                   ///< wall time of the solve
  std::vector<std::string> idle_modes;  ///< suppressed idle modes, described
  bool twist_path = false;              ///< the unit-twist path was computed
  double twist_path_deviation = 0;      ///< max |K_twist − K| / max |K| (twist path only)
  double backward_error = 0;            ///< max normwise backward error of the 6 load cases
  double asymmetry_C = 0;               ///< relative asymmetry of C before symmetrization
  MatX displacements;                   ///< n_full × 6, unit-wrench load cases
};

}  // namespace stiffx::crossval
