#pragma once
/// \file
/// CalculiX (ccx 2.20) cross-check: export a deck of the same mesh and boundary conditions, run
/// ccx, read back the nodal displacements it prints.
///
/// Deck layout: *NODE (every model node; a 6-DOF node n also gets a companion "rotation node"
/// whose three translations carry θx θy θz, the CalculiX convention for rigid-body reference
/// nodes), *ELEMENT C3D10 / C3D4 per material, *MATERIAL/*ELASTIC, *SOLID SECTION, then the
/// constraints:
///  - supports → *BOUNDARY;
///  - RBE2 → *RIGID BODY,NSET=..,REF NODE=..,ROT NODE=.. (ccx's own implementation, an
///    independent check of stiffx's elimination) or, with CcxRigidStyle::equation, *EQUATION;
///  - RBE3, rigid connector components and suppressed idle modes → *EQUATION, one per slave dof
///    of stiffx's elimination, written in terms of independent dofs only (no chains, which ccx
///    mishandles);
///  - connector springs → SPRING2 between the (rotation) nodes for a component along a base
///    axis; any other direction n gets an auxiliary node X (NSET NSPRINGAUX) with
///    *EQUATION u_X1 = n·(u_b − u_a) (or n·(θ_b − θ_a)), dofs 2–3 held, and a SPRING1 on dof 1.
/// One *STEP (*STATIC) per load case with *CLOAD and *NODE PRINT,NSET=NALLMODEL U (every node, or
/// NREFALL with CcxDeckOptions::print_node);
/// or one *FREQUENCY step (CcxDeckOptions::frequency_modes), or one *BUCKLE step with the load
/// case's *CLOAD (CcxDeckOptions::buckle_modes).
/// Beams are not exported (InputError): the deck is the solid model's. `**` comment lines say
/// what each part is (units, numbering, the load case of each step).
#include <map>
#include <string>
#include <vector>

#include "core/types.hpp"
#include "fem/dof_map.hpp"
#include "fem/model.hpp"

namespace stiffx::fem {

/// How rigid couplings (RBE2) are written.
enum class CcxRigidStyle {
  rigid_body,  ///< *RIGID BODY (ccx's own rigid-body MPC)
  equation     ///< linear *EQUATION rows u_s = u_r + θ_r × (x_s − x_r)
};

/// A load case: nodal wrenches [N, N·m], base frame.
struct CcxLoadCase {
  std::string name;
  std::vector<std::pair<int, Wrench>> loads;  ///< (model node, wrench); moments need 6-DOF nodes
};

/// The six unit wrenches [Fx Fy Fz Mx My Mz] = 1 N or 1 N·m at `node`, one load case each.
std::vector<CcxLoadCase> unit_wrench_load_cases(int node);

/// Deck options.
struct CcxDeckOptions {
  CcxRigidStyle rigid_style = CcxRigidStyle::rigid_body;
  std::string heading = "stiffx solid model";
  /// > 0: the deck is a modal one: materials get *DENSITY and a single *FREQUENCY step for this
  /// many modes replaces the static steps (the load cases must be empty). Nodal masses are not
  /// exported (InputError): ccx 2.20 has no rotary inertia for a rigid mass.
  int frequency_modes = 0;
  /// > 0: the deck is a linear buckling one: a single *BUCKLE step (no *STATIC step, so no
  /// preload) for this many buckling factors, with the loads of the one load case as *CLOAD in
  /// it: ccx solves the static state of that load, builds its stress stiffness and scales the
  /// load to buckling. Exactly one load case.
  int buckle_modes = 0;
  /// Accuracy of ccx's buckling eigensolver (second field of the *BUCKLE data line; ccx's
  /// default 0.01 is far too loose for a comparison).
  double buckle_accuracy = 1e-10;
  /// ≥ 0: the model node whose displacements the static steps print (a 6-DOF reference node):
  /// the deck names it *NSET NREF (the node) and NREFROT (its rotation companion, whose
  /// translations are the rotations), and prints only NREFALL (both) instead of every node
  /// (3.7 MB of .dat at Zhang's quick mesh otherwise). −1: every node (the cross-check tests).
  int print_node = -1;
  /// Also write the results of every static step to the .frd (*NODE FILE U, *EL FILE S) for
  /// viewing in CalculiX GraphiX or ParaView's CalculiX reader.
  bool result_files = false;
};

/// Node numbering of a written deck.
struct CcxDeckInfo {
  std::vector<int> ccx_node;      ///< per model node: ccx node id (translations)
  std::vector<int> ccx_rot_node;  ///< per model node: ccx rotation node id, −1 for 3-DOF nodes
  int n_steps = 0;
  int n_equations = 0;
  int n_boundary_dofs = 0;
  int n_spring_aux_nodes = 0;  ///< auxiliary nodes of springs in rotated joint frames
};

/// Writes the deck to `path` (.inp). Runs the mechanism diagnosis first (ccx solves
/// unsupported models silently): throws SingularStiffness for a mechanism, InputError for
/// beams.
CcxDeckInfo write_ccx_deck(const Model& model, const std::vector<CcxLoadCase>& load_cases,
                           const std::string& path, const CcxDeckOptions& options = {});

/// Eigenvalues ω² [rad²/s²] of the *FREQUENCY step printed in a .dat file ("E I G E N V A L U E
/// O U T P U T" table), in mode order. Throws InputError if the table is missing or malformed.
std::vector<double> read_ccx_dat_eigenvalues(const std::string& dat_path);

/// Buckling factors of the *BUCKLE step printed in a .dat file ("B U C K L I N G   F A C T O R
/// O U T P U T" table: mode number, factor in E14.7, i.e. 7 significant digits), in mode order.
/// Throws InputError if the table is missing or malformed.
std::vector<double> read_ccx_dat_buckling_factors(const std::string& dat_path);

/// Result of a ccx run.
struct CcxRun {
  double wall_seconds = 0;  ///< wall time of the ccx process [s]
  std::string dat_path;     ///< the .dat file with the NODE PRINT output
  std::string log_path;     ///< ccx's stdout/stderr
};

/// Runs `ccx -i <job>` in the deck's directory with `n_threads` solver threads. Throws
/// SolverError if ccx is missing, exits non-zero (e.g. 201 on input errors), prints *ERROR, or
/// leaves no .dat; the message quotes the *ERROR lines.
CcxRun run_ccx(const std::string& inp_path, int n_threads = 1);

/// Displacements printed in a .dat file, one map (ccx node id → (vx, vy, vz)) per NODE PRINT
/// block, i.e. per step. Throws InputError on malformed content.
std::vector<std::map<int, Vec3>> read_ccx_dat_displacements(const std::string& dat_path);

/// The 6×6 compliance printed for a reference node: column k = (translations of `node`; those of
/// its rotation companion) in step k, for the six unit-wrench steps (unit_wrench_load_cases).
/// Needs exactly six steps that print both nodes (CcxDeckOptions::print_node, or every node).
/// Throws InputError naming the step and node otherwise.
Mat6 ccx_reference_compliance(const CcxDeckInfo& info, int node,
                              const std::vector<std::map<int, Vec3>>& steps);

/// The same from the ccx node ids alone (a deck written earlier, whose ids its sidecar records).
Mat6 ccx_reference_compliance(int ccx_node, int ccx_rot_node,
                              const std::vector<std::map<int, Vec3>>& steps);

/// Full dof vectors (n_full × n_steps, stiffx dof order) from ccx's step displacements: node
/// translations from the node, rotations of 6-DOF nodes from their rotation node.
MatX ccx_full_displacements(const DofMap& dofs, const CcxDeckInfo& info,
                            const std::vector<std::map<int, Vec3>>& steps);

}  // namespace stiffx::fem
