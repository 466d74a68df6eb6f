#pragma once
/// \file
/// The beam FE model built from a placed case (fem/ Timoshenko beams + joint connectors + rigid
/// bodies), and its platform stiffness. Same placement as the analytic model: nothing is typed
/// twice.
#include <string>
#include <vector>

#include "crossval/pose.hpp"
#include "fem/model.hpp"
#include "fem/platform_stiffness.hpp"

namespace stiffx::crossval {

/// Switches of the beam model, one per compliance source (for the attribution study).
struct BeamOptions {
  int elements_per_segment = 8;  ///< Timoshenko elements per link segment
  bool shear = true;             ///< Timoshenko shear of the links (false: Euler–Bernoulli)
  bool joint_springs = true;     ///< finite joint stiffnesses (false: those components rigid)
  /// Platform as a beam spider (Case::platform_spider_section; elements_per_segment Timoshenko
  /// elements from the reference point to each platform joint point) instead of rigid offsets.
  /// Needs the case's platform.flexibility; a joint point at the reference point stays rigid.
  bool platform_spider = false;
};

/// The beam FE model and the bookkeeping needed to report on it.
struct BeamModel {
  fem::Model model;
  int reference_node = -1;  ///< the rigid platform's 6-DOF reference node
  /// Per connector: the placed joint it comes from (for glyphs and messages).
  std::vector<const PlacedJoint*> connector_joints;
  /// Per beam element: limb index (for output).
  std::vector<int> beam_limb;
};

/// Builds the beam model: a clamped ground node per base joint, joints in series along each
/// limb as connectors between coincident nodes, N Timoshenko elements per link segment, the
/// platform as one reference node rigidly coupled to its joint points.
BeamModel build_beam_model(const Case& c, const Placement& pl, const BeamOptions& opt = {});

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

/// Result of the beam model at one pose.
using BeamResult = FeResult;

/// The result fields every FE model reports, taken from a finished platform-stiffness solve.
FeResult fe_result_from(const fem::PlatformStiffnessData& data);

/// Solves the beam model for its 6×6 platform stiffness.
/// \throws SingularStiffness naming the joints when the case is a mechanism.
BeamResult solve_beam(const BeamModel& bm, fem::PlatformStiffnessData& data);

}  // namespace stiffx::crossval
