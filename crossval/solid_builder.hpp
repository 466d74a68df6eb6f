#pragma once
/// \file
/// The solid FE model built from a placed case: the beam model's geometry, joints, rigid platform
/// and ground, with every link segment replaced by a gmsh tet10 mesh of its section (curved
/// midside nodes) whose two end faces are tied to the segment's end nodes by RBE2 (or RBE3)
/// couplings. Built from the same placement as the analytic and beam models.
#include <string>
#include <vector>

#include "crossval/beam_builder.hpp"
#include "crossval/built_models.hpp"
#include "crossval/pose.hpp"
#include "fem/model.hpp"
#include "fem/platform_stiffness.hpp"

namespace stiffx::crossval {

/// How a link's end face is tied to its end node (the node the joint connectors attach to).
enum class FaceCoupling {
  rigid,         ///< RBE2: the face moves as a rigid body (stiffens the face's Poisson motion)
  distributing,  ///< RBE3: the node follows the face's weighted mean motion (adds no stiffness)
};

/// Settings of the solid model.
struct SolidOptions {
  /// Mesh level. The element size is h = factor · d with d the section's outer diameter
  /// (rectangle: its smaller side) and factor = solid_size_factor(case mesh, level).
  MeshLevel level = MeshLevel::standard;
  /// If > 0, overrides the level: h = size_factor · d [-].
  double size_factor = 0;
  FaceCoupling coupling = FaceCoupling::rigid;  ///< end-face ties
  bool joint_springs = true;                    ///< finite joint stiffnesses (as BeamOptions)
};

/// Builds the solid model (see the file comment). Segments of equal section and length share one
/// mesh (meshed once in the local frame, then placed).
/// \throws InputError for a "general" section (no shape to mesh) or a gmsh failure.
SolidModel build_solid_model(const Case& c, const Placement& pl, const SolidOptions& opt = {});

/// Result of the solid model at one pose (fields as BeamResult).
using SolidResult = BeamResult;

/// Solves the solid model for its 6×6 platform stiffness.
/// \param twist_path also compute K by the unit-twist path (see SolidOptions::twist_path)
/// \throws SingularStiffness naming the joints when the case is a mechanism.
SolidResult solve_solid(const SolidModel& sm, fem::PlatformStiffnessData& data,
                        bool twist_path = false);

}  // namespace stiffx::crossval
