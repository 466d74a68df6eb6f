#pragma once
/// \file
/// Files of the solid model for other tools: the CalculiX deck (`model.inp`: six *STEPs, one per
/// unit wrench at the platform reference node) and the gmsh mesh of the solid links (.msh 4.1
/// ASCII, one volume entity and physical group per limb).
#include <string>

#include "crossval/built_models.hpp"
#include "crossval/results.hpp"
#include "fem/io/ccx.hpp"

namespace stiffx::crossval {

/// Writes the CalculiX deck of the solid model to `path`: C3D10 links, RBE2 / RBE3 end faces,
/// rigid platform, joint connectors and idle-mode suppressions as *EQUATION rows in independent
/// dofs, joint springs as SPRING2 / SPRING1 (fem/io/ccx.hpp), ground supports as *BOUNDARY, and
/// one *STEP per unit wrench [Fx Fy Fz Mx My Mz] at the reference node (ccx node id
/// info.ccx_node[reference_node], rotations on info.ccx_rot_node[reference_node]).
/// \throws InputError / SingularStiffness as fem::write_ccx_deck.
/// The deck prints only the reference node and its rotation companion (named sets NREF, NREFROT,
/// NREFALL), and with `result_files` also writes every step's displacements and stresses to the
/// .frd.
fem::CcxDeckInfo write_solid_ccx_deck(const SolidModel& sm, const std::string& path,
                                      const std::string& heading, bool result_files = false);

/// The format of model.stiffx.json, the sidecar of an exported deck.
inline constexpr const char* kCcxSidecarFormat = "stiffx-ccx-deck-1";

/// Writes `folder`/model.inp (write_solid_ccx_deck) and `folder`/model.stiffx.json, what
/// `stiffx compare-ccx` compares ccx's answer with: the case, the build, the ccx ids of the
/// reference node and its rotation companion, the step order and stiffx's solid C (6×6, SI, base
/// frame, about the reference point). The pose must carry its solid model and result.
void write_solid_ccx_export(const std::string& case_name, const PoseRun& pose,
                            const std::string& folder, bool result_files = false);

/// Writes the tet10 mesh of the solid model (links only, base frame, metres) as gmsh .msh 4.1
/// ASCII to `path`: element type 11 in gmsh node order, one volume entity per limb with a
/// physical group named after the limb. \throws Error when the file cannot be written.
void write_solid_msh(const SolidModel& sm, const std::vector<std::string>& limb_names,
                     const std::string& path);

}  // namespace stiffx::crossval
