#pragma once
/// \file
/// ParaView outputs of a case run: per unit wrench, the deformed beam model (`beam_<dof>.vtu`,
/// point array `displacement`, connector arrays `joint_axis_z` / `joint_axis_x` as glyph-ready
/// unit vectors), the platform's eigenscrew axes (`eigenscrews.vtu`: lines with `eigenstiffness`,
/// `pitch` and `direction`), per unit wrench the deformed solid model (`solid_<dof>.vtu`: tet10
/// cells (VTK 24) with point arrays `displacement` and `rotation`, cell arrays `von_mises`,
/// `von_mises_max`, `stress` [Pa] and `limb`; connectors as vertices), and `<case>.pvd`
/// collecting them (timestep = load case 0..5, part 0 = beam, 1 = solid, 2 = eigenscrews listed at
/// every load case; blocks named "beam Fx", "solid Fx", "eigenscrews"). The beam and solid files
/// draw the rigid platform (cells with `part` "platform", moved by the platform twist) and mark
/// every cell's `kind` and `part`; every file has FieldData (vtu_identity, the load case, the
/// platform twist). Further poses of a run write the same files prefixed by the pose name, and
/// `<case>_<pose>.pvd`.
#include <string>
#include <vector>

#include "fem/io/vtk.hpp"

#include "crossval/built_models.hpp"
#include "crossval/results.hpp"

namespace stiffx::crossval {

/// Writes the .vtu/.pvd files of one pose into `dir` (which must exist), every file name
/// prefixed by `prefix` ("" for the first pose). Returns the number of files written (0 when
/// neither FE model is available). \throws Error on write failure.
int write_vtk_outputs(const Case& c, const PoseRun& pose, const std::string& dir,
                      const std::string& prefix = "");

/// Writes `<prefix><Fx..Mz>.vtu`, the solid model of `pose` deformed by each unit wrench with its
/// stresses, into `dir`; appends part-1 entries to `entries` when given. Returns the number of
/// files. \throws Error when the pose has no solid model or its result no displacements.
int write_solid_vtus(const PoseRun& pose, const std::string& dir, const std::string& prefix,
                     std::vector<fem::PvdEntry>* entries = nullptr);

/// The FieldData of every .vtu of `pose` (docs/outputs.md, "Opening the results in ParaView"):
/// `model`, `pose`, `units` ("SI: m, N, Pa"), `stiffx_version`, `stiffx_commit` (strings).
std::vector<fem::VtkFieldValue> vtu_identity(const PoseRun& pose, ModelKind model);

/// FieldData `platform_twist`: the 6 dofs (v; ω) of `reference_node` in `u` (zeros without u),
/// the twist the platform cells move by.
fem::VtkFieldValue platform_twist_field(const fem::DofMap& dofs, int reference_node, const VecX& u);

/// What a beam model's .vtu carries besides its displacement: cell arrays `limb` (−1 at
/// connectors and the platform), `part` (the limb's name; a connector's: its joint's limb;
/// "platform"), `joint_axis_z` / `joint_axis_x` at the connectors, and the rigid platform drawn
/// through the limbs' platform joint points (fem::VtkRigidBody).
fem::VtuContent beam_vtu_content(const Placement& pl, const BeamModel& bm);

/// The same for the solid model (`limb` per tet10 element, −1 elsewhere).
fem::VtuContent solid_vtu_content(const Placement& pl, const SolidModel& sm);

}  // namespace stiffx::crossval
