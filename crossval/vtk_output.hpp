#pragma once
/// \file
/// ParaView outputs of a case run: per unit wrench, the deformed beam model (`beam_<dof>.vtu`,
/// point array `displacement`, connector arrays `joint_axis_z` / `joint_axis_x` as glyph-ready
/// unit vectors), the platform's eigenscrew axes (`eigenscrews.vtu`: lines with `eigenstiffness`,
/// `pitch` and `direction`), per unit wrench the deformed solid model (`solid_<dof>.vtu`: tet10
/// cells (VTK 24) with point arrays `displacement` and `rotation`, cell arrays `von_mises`,
/// `von_mises_max`, `stress` [Pa] and `limb`; connectors as vertices), and `<case>.pvd`
/// collecting them (timestep = load case 0..5, part 0 = beam, 1 = solid, 2 = eigenscrews).
/// Further poses of a run write the same files prefixed by the pose name, and `<case>_<pose>.pvd`.
#include <string>
#include <vector>

#include "fem/io/vtk.hpp"

#include "crossval/results.hpp"

namespace stiffx::crossval {

/// Writes the .vtu/.pvd files of one pose into `dir` (which must exist), every file name
/// prefixed by `prefix` ("" for the first pose). Returns the number of files written (0 when
/// neither FE model is available). \throws Error on write failure.
int write_vtk_outputs(const Case& c, const PoseRun& pose, const std::string& dir,
                      const std::string& prefix = "");

/// Writes `<prefix><Fx..Mz>.vtu`, the solid model deformed by each unit wrench with its stresses,
/// into `dir`; appends part-1 entries to `entries` when given. Returns the number of files.
int write_solid_vtus(const SolidModel& sm, const FeResult& sr, const std::string& dir,
                     const std::string& prefix, std::vector<fem::PvdEntry>* entries = nullptr);

}  // namespace stiffx::crossval
