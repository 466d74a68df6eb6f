#pragma once
/// \file
/// ParaView outputs of a case run: per unit wrench, the deformed beam model (`beam_<dof>.vtu`,
/// point array `displacement`, connector arrays `joint_axis_z` / `joint_axis_x` as glyph-ready
/// unit vectors), the platform's eigenscrew axes (`eigenscrews.vtu`: lines with `eigenstiffness`,
/// `pitch` and `direction`), and `<case>.pvd` collecting them (timestep = load case 0..5,
/// part 0 = beam, 2 = eigenscrews).
#include <string>

#include "crossval/run.hpp"

namespace stiffx::crossval {

/// Writes the .vtu/.pvd files of `run` into `dir` (which must exist). Returns the number of
/// files written (0 when VTK or the beam model is unavailable). \throws Error on write failure.
int write_vtk_outputs(const CaseRun& run, const std::string& dir);

}  // namespace stiffx::crossval
