#pragma once
/// \file
/// Files of the solid model for other tools: the CalculiX deck (`model.inp`: six *STEPs, one per
/// unit wrench at the platform reference node) and the gmsh mesh of the solid links (.msh 4.1
/// ASCII, one volume entity and physical group per limb).
#include <string>

#include "crossval/built_models.hpp"
#include "fem/io/ccx.hpp"

namespace stiffx::crossval {

/// Writes the CalculiX deck of the solid model to `path`: C3D10 links, RBE2 / RBE3 end faces,
/// rigid platform, joint connectors and idle-mode suppressions as *EQUATION rows in independent
/// dofs, joint springs as SPRING2 / SPRING1 (fem/io/ccx.hpp), ground supports as *BOUNDARY, and
/// one *STEP per unit wrench [Fx Fy Fz Mx My Mz] at the reference node (ccx node id
/// info.ccx_node[reference_node], rotations on info.ccx_rot_node[reference_node]).
/// \throws InputError / SingularStiffness as fem::write_ccx_deck.
fem::CcxDeckInfo write_solid_ccx_deck(const SolidModel& sm, const std::string& path,
                                      const std::string& heading);

/// Writes the tet10 mesh of the solid model (links only, base frame, metres) as gmsh .msh 4.1
/// ASCII to `path`: element type 11 in gmsh node order, one volume entity per limb with a
/// physical group named after the limb. \throws Error when the file cannot be written.
void write_solid_msh(const SolidModel& sm, const std::vector<std::string>& limb_names,
                     const std::string& path);

}  // namespace stiffx::crossval
