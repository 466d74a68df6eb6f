#pragma once
/// \file
/// The beam FE model built from a placed case (fem/ Timoshenko beams + joint connectors + rigid
/// bodies), and its platform stiffness. Same placement as the analytic model: nothing is typed
/// twice.
#include <string>
#include <vector>

#include "crossval/built_models.hpp"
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

/// Builds the beam model: a clamped ground node per base joint, joints in series along each
/// limb as connectors between coincident nodes, N Timoshenko elements per link segment, the
/// platform as one reference node rigidly coupled to its joint points.
BeamModel build_beam_model(const Case& c, const Placement& pl, const BeamOptions& opt = {});

/// The beam model with one element per segment: the exact joint, ground and platform topology
/// that the solid and condensed builders keep, each swapping a segment's beam for its own body
/// between the same end nodes. \param joint_springs finite joint stiffnesses (as BeamOptions)
BeamModel build_link_topology(const Case& c, const Placement& pl, bool joint_springs);

/// Result of the beam model at one pose.
using BeamResult = FeResult;

/// The result fields every FE model reports, taken from a finished platform-stiffness solve.
FeResult fe_result_from(const fem::PlatformStiffnessData& data);

/// Solves the beam model for its 6×6 platform stiffness.
/// \throws SingularStiffness naming the joints when the case is a mechanism.
BeamResult solve_beam(const BeamModel& bm, fem::PlatformStiffnessData& data);

/// As above with the solver's options (a sweep turns the unit-twist self-check off).
BeamResult solve_beam(const BeamModel& bm, fem::PlatformStiffnessData& data,
                      const fem::PlatformStiffnessOptions& options);

}  // namespace stiffx::crossval
