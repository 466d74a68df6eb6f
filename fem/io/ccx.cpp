#include "fem/io/ccx.hpp"

#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>

#include "core/dof_names.hpp"
#include "core/errors.hpp"
#include "fem/constraints.hpp"
#include "fem/element/connector_spring.hpp"
#include "fem/mechanism.hpp"
#include "fem/solid_assembly.hpp"

namespace stiffx::fem {
namespace {

struct CcxDof {
  int node;
  int dof;  // 1..3
};

CcxDof ccx_dof(const DofMap& dofs, const CcxDeckInfo& info, int full_dof) {
  // Full dofs are numbered node by node; find the owning node by binary search.
  const auto it = std::upper_bound(dofs.first_dof.begin(), dofs.first_dof.end(), full_dof);
  const int n = static_cast<int>(it - dofs.first_dof.begin()) - 1;
  const int i = full_dof - dofs.first_dof[n];
  if (i < 3) return {info.ccx_node[n], i + 1};
  return {info.ccx_rot_node[n], i - 2};
}

std::string split_dir(const std::string& path, std::string* base) {
  const auto slash = path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "." : path.substr(0, slash);
  std::string file = slash == std::string::npos ? path : path.substr(slash + 1);
  if (file.size() > 4 && file.substr(file.size() - 4) == ".inp") file.resize(file.size() - 4);
  *base = file;
  return dir;
}

// Writes up to 16 integers per line (ccx's limit for *NSET data lines).
void write_id_list(std::ostream& os, const std::vector<int>& ids) {
  for (std::size_t i = 0; i < ids.size(); ++i) {
    os << ids[i];
    os << ((i + 1) % 16 == 0 || i + 1 == ids.size() ? "\n" : ", ");
  }
}

}  // namespace

std::vector<CcxLoadCase> unit_wrench_load_cases(int node) {
  std::vector<CcxLoadCase> cases;
  for (int i = 0; i < 6; ++i) cases.push_back({kLoadNames[i], {{node, Wrench::Unit(i)}}});
  return cases;
}

namespace {

/// A constraint of the deck: a dependent dof and its combination of independent dofs.
using CcxEquation = std::pair<CcxDof, std::vector<std::pair<CcxDof, double>>>;

/// The state shared by the sections of one deck (nodes, elements, springs, constraints, steps),
/// each written by one member function in deck order.
struct DeckWriter {
  const Model& model;
  const CcxDeckOptions& options;
  const DofMap& dofs;
  const ConstraintSet& set;
  CcxDeckInfo& info;
  std::ostream& os;
  int next_node = 0;   ///< next free ccx node id (rotation and auxiliary nodes)
  int element_id = 1;  ///< next ccx element id
  std::vector<CcxEquation> spring_equations;  ///< ties of the auxiliary spring nodes
  std::vector<CcxDof> spring_held;            ///< held dofs of the auxiliary spring nodes

  /// Independent-dof terms of a combination (full dof → coefficient), dropping round-off terms.
  std::vector<std::pair<CcxDof, double>> independent_terms(
      const std::map<int, double>& comb) const {
    double cmax = 0;
    for (const auto& [d, v] : comb) cmax = std::max(cmax, std::abs(v));
    std::vector<std::pair<CcxDof, double>> rhs;
    for (const auto& [d, v] : comb)
      if (std::abs(v) > 1e-15 * cmax) rhs.push_back({ccx_dof(dofs, info, d), v});
    return rhs;
  }

  /// The named sets of the printed reference node (CcxDeckOptions::print_node).
  void reference_sets() {
    const int n = options.print_node;
    if (n < 0) return;
    STIFFX_CHECK(n < static_cast<int>(model.nodes.size()) && info.ccx_rot_node[n] > 0, InputError,
                 "CalculiX export: the printed node " << n << " is not a 6-DOF model node");
    os << "** the reference node (its translations) and its rotation companion (translations =\n"
       << "** rotations thx thy thz [rad]); the static steps print both\n"
       << "*NSET, NSET=NREF\n"
       << info.ccx_node[n] << "\n*NSET, NSET=NREFROT\n"
       << info.ccx_rot_node[n] << "\n*NSET, NSET=NREFALL\nNREF, NREFROT\n";
  }

  void nodes() {
    const int n_nodes = static_cast<int>(model.nodes.size());
    os << "** nodes [m], base frame: model node n is ccx node n + 1; each 6-DOF node has a "
          "rotation\n"
       << "** companion node (numbered after the model nodes) whose translations are its "
          "rotations\n";
    os << "*NODE, NSET=NALLMODEL\n";
    for (int n = 0; n < n_nodes; ++n) {
      const Vec3& x = model.nodes[n].x;
      os << info.ccx_node[n] << ", " << x.x() << ", " << x.y() << ", " << x.z() << "\n";
    }
    for (int n = 0; n < n_nodes; ++n)
      if (info.ccx_rot_node[n] > 0) {
        const Vec3& x = model.nodes[n].x;
        os << info.ccx_rot_node[n] << ", " << x.x() << ", " << x.y() << ", " << x.z() << "\n";
      }
  }

  /// Elements grouped by (type, material), each group with its material and section.
  void solids() {
    for (std::size_t m = 0; m < model.materials.size(); ++m) {
      for (SolidType type : {SolidType::tet10, SolidType::tet4}) {
        bool header = false;
        const std::string elset =
            std::string(type == SolidType::tet10 ? "ET10M" : "ET4M") + std::to_string(m);
        for (const SolidElement& s : model.solids) {
          if (s.type != type || s.material != static_cast<int>(m)) continue;
          if (!header) {
            os << "*ELEMENT, TYPE=" << (type == SolidType::tet10 ? "C3D10" : "C3D4")
               << ", ELSET=" << elset << "\n";
            header = true;
          }
          // VTK order = C3D10 order: written as is. ccx accepts at most 16 entries per line.
          os << element_id++;
          for (int a = 0; a < n_solid_nodes(type); ++a) os << ", " << info.ccx_node[s.nodes[a]];
          os << "\n";
        }
        if (header) {
          const Material& mat = model.materials[m];
          os << "*MATERIAL, NAME=MAT" << m << "\n*ELASTIC\n" << mat.E << ", " << mat.nu << "\n";
          if (options.frequency_modes > 0) os << "*DENSITY\n" << mat.rho << "\n";
          os << "*SOLID SECTION, ELSET=" << elset << ", MATERIAL=MAT" << m << "\n";
        }
      }
    }
  }

  /// n·(u_b − u_a) (or of the rotations) of connector c in terms of independent dofs.
  std::map<int, double> relative_motion(const Connector& c, const Vec3& n, bool rot) const {
    std::map<int, double> comb;  // full dof → coefficient
    for (int k = 0; k < 3; ++k) {
      if (std::abs(n(k)) < 1e-15) continue;
      for (int side = 0; side < 2; ++side) {
        const int node = side == 0 ? c.node_a : c.node_b;
        const double sgn = side == 0 ? -1.0 : 1.0;
        STIFFX_CHECK(
            dofs.n_node_dofs[node] == 6 || !rot, InputError,
            "CalculiX export: rotational spring of joint '" << c.name << "' on a 3-DOF node");
        for (const MpcTerm& t : set.resolve(dofs.first_dof[node] + (rot ? 3 : 0) + k))
          comb[t.dof] += sgn * n(k) * t.coef;
      }
    }
    return comb;
  }

  /// Connector springs. A component along a base axis is a SPRING2 between the corresponding
  /// dofs of the two (rotation) nodes. Any other direction n (a rotated joint frame) gets an
  /// auxiliary node X whose dof 1 is tied by *EQUATION to the relative motion,
  /// u_X1 = n·(u_b − u_a) (translations) or n·(θ_b − θ_a) (rotations), with a SPRING1 of the
  /// component's stiffness on it: energy ½ k (n·Δu)², the same as stiffx's connector spring.
  /// X's dofs 2 and 3 are held. The equation is written in independent dofs only (no chains).
  void springs() {
    std::vector<std::pair<int, Vec3>> aux_nodes;  // (ccx id, position)
    // Written after the auxiliary nodes, which are only known once every spring is seen.
    std::ostringstream sp;
    sp << std::scientific << std::setprecision(12);
    int spring_id = 0;
    for (const Connector& c : model.connectors) {
      for (int i = 0; i < 6; ++i) {
        if (c.components[i].kind != JointComponent::Kind::spring) continue;
        const Vec3 n = c.R_base_joint.col(i % 3);
        int axis = -1;
        for (int k = 0; k < 3; ++k)
          if (std::abs(std::abs(n(k)) - 1.0) < 1e-12) axis = k;
        const bool rot = i >= 3;
        const std::string elset = "SPR" + std::to_string(spring_id++);
        if (axis >= 0) {
          const int na = rot ? info.ccx_rot_node[c.node_a] : info.ccx_node[c.node_a];
          const int nb = rot ? info.ccx_rot_node[c.node_b] : info.ccx_node[c.node_b];
          sp << "*ELEMENT, TYPE=SPRING2, ELSET=" << elset << "\n"
             << element_id++ << ", " << na << ", " << nb << "\n";
          sp << "*SPRING, ELSET=" << elset << "\n"
             << axis + 1 << ", " << axis + 1 << "\n"
             << c.components[i].stiffness << "\n";
          continue;
        }
        const std::vector<std::pair<CcxDof, double>> rhs =
            independent_terms(relative_motion(c, n, rot));
        const int x = next_node++;
        aux_nodes.push_back({x, model.nodes[c.node_a].x});
        sp << "*ELEMENT, TYPE=SPRING1, ELSET=" << elset << "\n"
           << element_id++ << ", " << x << "\n";
        sp << "*SPRING, ELSET=" << elset << "\n1\n" << c.components[i].stiffness << "\n";
        spring_held.push_back({x, 2});
        spring_held.push_back({x, 3});
        // With every dof of both ends held (rhs empty) the spring carries nothing: hold X too.
        if (rhs.empty())
          spring_held.push_back({x, 1});
        else
          spring_equations.push_back({{x, 1}, rhs});
      }
    }
    if (!aux_nodes.empty()) {
      os << "*NODE, NSET=NSPRINGAUX\n";
      for (const auto& [id, p] : aux_nodes)
        os << id << ", " << p.x() << ", " << p.y() << ", " << p.z() << "\n";
    }
    os << sp.str();
    info.n_spring_aux_nodes = static_cast<int>(aux_nodes.size());
  }

  /// RBE2 as ccx rigid bodies (CcxRigidStyle::rigid_body).
  void rigid_bodies() {
    for (std::size_t k = 0; k < model.rigid_couplings.size(); ++k) {
      const RigidCoupling& rc = model.rigid_couplings[k];
      STIFFX_CHECK(info.ccx_rot_node[rc.reference_node] > 0, InputError,
                   "rigid coupling '" << rc.name << "': reference node must have 6 dofs");
      std::vector<int> ids;
      for (int n : rc.nodes) {
        STIFFX_CHECK(dofs.n_node_dofs[n] == 3, InputError,
                     "CalculiX *RIGID BODY export: rigid coupling '"
                         << rc.name << "' has a 6-DOF slave; use CcxRigidStyle::equation");
        ids.push_back(info.ccx_node[n]);
      }
      const std::string nset = "RB" + std::to_string(k);
      os << "*NSET, NSET=" << nset << "\n";
      write_id_list(os, ids);
      os << "*RIGID BODY, NSET=" << nset << ", REF NODE=" << info.ccx_node[rc.reference_node]
         << ", ROT NODE=" << info.ccx_rot_node[rc.reference_node] << "\n";
    }
  }

  /// The remaining constraints: dofs held at zero → *BOUNDARY; the rest → *EQUATION in terms of
  /// independent dofs only (with the springs' auxiliary ties and holds).
  void constraints() {
    std::vector<CcxEquation> equations;
    std::vector<CcxDof> held;
    for (const LinearConstraint& c : set.constraints()) {
      const std::vector<MpcTerm> terms = set.resolve(c.slave_dof);
      double cmax = 0;
      for (const MpcTerm& t : terms) cmax = std::max(cmax, std::abs(t.coef));
      std::vector<std::pair<CcxDof, double>> rhs;
      for (const MpcTerm& t : terms)
        if (std::abs(t.coef) > 1e-15 * cmax) rhs.push_back({ccx_dof(dofs, info, t.dof), t.coef});
      if (rhs.empty())
        held.push_back(ccx_dof(dofs, info, c.slave_dof));
      else
        equations.push_back({ccx_dof(dofs, info, c.slave_dof), rhs});
    }
    held.insert(held.end(), spring_held.begin(), spring_held.end());
    equations.insert(equations.end(), spring_equations.begin(), spring_equations.end());
    if (!held.empty()) {
      os << "*BOUNDARY\n";
      for (const CcxDof& d : held) os << d.node << ", " << d.dof << ", " << d.dof << "\n";
    }
    info.n_boundary_dofs = static_cast<int>(held.size());
    for (const auto& [slave, rhs] : equations) {
      os << "*EQUATION\n" << rhs.size() + 1 << "\n";
      // Dependent term first; at most 4 terms (12 entries) per line.
      os << slave.node << ", " << slave.dof << ", 1.";
      int on_line = 1;
      for (const auto& [d, coef] : rhs) {
        os << (on_line == 4 ? "\n" : ", ");
        if (on_line == 4) on_line = 0;
        os << d.node << ", " << d.dof << ", " << -coef;
        ++on_line;
      }
      os << "\n";
    }
    info.n_equations = static_cast<int>(equations.size());
  }

  /// The *CLOAD data lines of a load case.
  void cloads(const CcxLoadCase& lc) {
    const int n_nodes = static_cast<int>(model.nodes.size());
    for (const auto& [node, w] : lc.loads) {
      STIFFX_CHECK(node >= 0 && node < n_nodes, InputError,
                   "load case '" << lc.name << "': node " << node << " out of range");
      for (int i = 0; i < 6; ++i) {
        if (w(i) == 0.0) continue;
        STIFFX_CHECK(i < 3 || info.ccx_rot_node[node] > 0, InputError,
                     "load case '" << lc.name << "': moment on 3-DOF node " << node);
        const int id = i < 3 ? info.ccx_node[node] : info.ccx_rot_node[node];
        os << id << ", " << (i % 3) + 1 << ", " << w(i) << "\n";
      }
    }
  }

  /// One static step per load case, or the *FREQUENCY step, or the *BUCKLE step.
  void steps(const std::vector<CcxLoadCase>& load_cases) {
    if (options.buckle_modes > 0) {
      // No *STATIC step before: no preload; the step's load is the one scaled to buckling.
      os << "*STEP\n*BUCKLE\n"
         << options.buckle_modes << ", " << options.buckle_accuracy << "\n*CLOAD\n";
      cloads(load_cases.front());
      os << "*END STEP\n";
      info.n_steps = 1;
      return;
    }
    const std::string print_set = options.print_node >= 0 ? "NREFALL" : "NALLMODEL";
    int k = 0;
    for (const CcxLoadCase& lc : load_cases) {
      os << "** step " << ++k << ": load case '" << lc.name << "'\n";
      os << "*STEP\n*STATIC\n*CLOAD, OP=NEW\n";  // OP=NEW: earlier steps' loads do not carry over
      cloads(lc);
      os << "*NODE PRINT, NSET=" << print_set << "\nU\n";
      if (options.result_files) os << "*NODE FILE\nU\n*EL FILE\nS\n";
      os << "*END STEP\n";
    }
    info.n_steps = static_cast<int>(load_cases.size());
    if (options.frequency_modes > 0) {
      // ccx's default shift-invert Lanczos (ARPACK) for the lowest modes; eigenvalues to .dat.
      os << "*STEP\n*FREQUENCY\n" << options.frequency_modes << "\n*END STEP\n";
      info.n_steps = 1;
    }
  }
};

}  // namespace

CcxDeckInfo write_ccx_deck(const Model& model, const std::vector<CcxLoadCase>& load_cases,
                           const std::string& path, const CcxDeckOptions& options) {
  STIFFX_CHECK(model.beams.empty(), InputError,
               "CalculiX export covers solid models; the model has " << model.beams.size()
                                                                     << " beam elements");
  STIFFX_CHECK(!model.solids.empty(), InputError, "CalculiX export: the model has no solids");
  STIFFX_CHECK(options.frequency_modes <= 0 || load_cases.empty(), InputError,
               "CalculiX export: a modal deck (*FREQUENCY) takes no static load cases");
  STIFFX_CHECK(
      options.buckle_modes <= 0 || (load_cases.size() == 1 && options.frequency_modes <= 0),
      InputError, "CalculiX export: a buckling deck (*BUCKLE) takes exactly one load case");
  STIFFX_CHECK(options.frequency_modes <= 0 || model.masses.empty(), InputError,
               "CalculiX export: nodal masses are not exported (ccx 2.20 has no rotary inertia)");
  validate_model(model);
  // ccx solves unsupported models without a word (docs/architecture.md, "Measured facts"): check
  // first.
  const MechanismReport mech = diagnose_mechanisms(model);
  const DofMap dofs = build_dof_map(model);

  CcxDeckInfo info;
  const int n_nodes = static_cast<int>(model.nodes.size());
  info.ccx_node.resize(n_nodes);
  info.ccx_rot_node.assign(n_nodes, -1);
  int next = n_nodes + 1;
  for (int n = 0; n < n_nodes; ++n) {
    info.ccx_node[n] = n + 1;
    if (dofs.n_node_dofs[n] == 6) info.ccx_rot_node[n] = next++;
  }

  // Constraints of stiffx's elimination, without RBE2 when ccx's *RIGID BODY replaces it.
  ConstraintSet set(dofs.n_dofs);
  add_support_constraints(model, dofs, set);
  if (options.rigid_style == CcxRigidStyle::equation)
    add_rigid_coupling_constraints(model, dofs, set);
  add_distributing_coupling_constraints(model, dofs, set);
  add_connector_constraints(model, dofs, mech.idle, set);

  std::ofstream os(path);
  STIFFX_CHECK(os.good(), InputError, "cannot write CalculiX deck '" << path << "'");
  // ccx reads numeric fields of at most 20 characters: 13 significant digits in scientific
  // notation (≤ 19 characters) keep the geometry to 1e-13 relative.
  os << std::scientific << std::setprecision(12);
  os << "*HEADING\n" << options.heading << "\n";
  os << "** written by stiffx (fem/io/ccx.cpp) for CalculiX 2.20; units SI: m, N, Pa, rad\n";
  DeckWriter w{model, options, dofs, set, info, os, next, 1, {}, {}};
  w.nodes();
  w.reference_sets();
  os << "** elements, materials and sections\n";
  w.solids();
  w.springs();
  os << "** constraints: supports, rigid and distributing couplings, joint components\n";
  if (options.rigid_style == CcxRigidStyle::rigid_body) w.rigid_bodies();
  w.constraints();
  w.steps(load_cases);
  os.close();  // flushes the last buffer: a full disk shows here, not silently after return
  STIFFX_CHECK(!os.fail(), InputError, "error while writing CalculiX deck '" << path << "'");
  return info;
}

namespace {

// The second column of a numbered table of a ccx .dat ("<n> <value>" rows, n = 1, 2, …) after the
// line holding `header`, until a line holding one of `stops`, or (with stop_at_text) the first
// other non-blank line after a row; headings and blank lines are skipped. `what` names the table
// in errors.
std::vector<double> read_dat_table(const std::string& dat_path, const std::string& header,
                                   const std::vector<std::string>& stops, bool stop_at_text,
                                   const std::string& what) {
  std::ifstream in(dat_path);
  STIFFX_CHECK(in.good(), InputError, "cannot read ccx output '" << dat_path << "'");
  std::string line;
  bool in_table = false;
  std::vector<double> out;
  while (std::getline(in, line)) {
    if (line.find(header) != std::string::npos) {
      in_table = true;
      continue;
    }
    if (!in_table) continue;
    bool stop = false;
    for (const std::string& s : stops) stop = stop || line.find(s) != std::string::npos;
    if (stop) break;
    std::istringstream ls(line);
    int mode = 0;
    double value = 0;
    if (!(ls >> mode >> value)) {
      if (stop_at_text && !out.empty() && line.find_first_not_of(" \t\r") != std::string::npos)
        break;
      continue;  // headings and blank lines
    }
    STIFFX_CHECK(
        mode == static_cast<int>(out.size()) + 1, InputError,
        "ccx output '" << dat_path << "': " << what << " table out of order at mode " << mode);
    out.push_back(value);
  }
  STIFFX_CHECK(!out.empty(), InputError,
               "ccx output '" << dat_path << "' has no " << what << " table");
  return out;
}

}  // namespace

std::vector<double> read_ccx_dat_eigenvalues(const std::string& dat_path) {
  return read_dat_table(dat_path, "E I G E N V A L U E   O U T P U T",
                        {"P A R T I C I P A T I O N", "E I G E N V A L U E   N U M B E R"}, false,
                        "eigenvalue");
}

std::vector<double> read_ccx_dat_buckling_factors(const std::string& dat_path) {
  // After the factors, the first line of text ends the table (headings come before).
  return read_dat_table(dat_path, "B U C K L I N G   F A C T O R   O U T P U T", {}, true,
                        "buckling factor");
}

CcxRun run_ccx(const std::string& inp_path, int n_threads) {
  std::string job;
  const std::string dir = split_dir(inp_path, &job);
  CcxRun r;
  r.log_path = dir + "/" + job + ".ccx.log";
  r.dat_path = dir + "/" + job + ".dat";
  std::remove(r.dat_path.c_str());
  std::ostringstream cmd;
  cmd << "cd '" << dir << "' && OMP_NUM_THREADS=" << n_threads
      << " CCX_NPROC_EQUATION_SOLVER=" << n_threads << " ccx -i '" << job << "' > '" << job
      << ".ccx.log' 2>&1";
  const auto t0 = std::chrono::steady_clock::now();
  const int status = std::system(cmd.str().c_str());
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::ifstream log(r.log_path);
  std::string line, errors;
  while (std::getline(log, line))
    if (line.find("*ERROR") != std::string::npos) errors += line + "\n";
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  STIFFX_CHECK(code != 127, SolverError,
               "ccx not found on PATH (install calculix-ccx; scripts/setup.sh does)");
  STIFFX_CHECK(code == 0 && errors.empty(), SolverError,
               "ccx failed on '" << inp_path << "' (exit status " << code << ", log " << r.log_path
                                 << ")\n"
                                 << errors);
  STIFFX_CHECK(std::ifstream(r.dat_path).good(), SolverError,
               "ccx wrote no .dat file for '" << inp_path << "'");
  return r;
}

std::vector<std::map<int, Vec3>> read_ccx_dat_displacements(const std::string& dat_path) {
  std::ifstream in(dat_path);
  STIFFX_CHECK(in.good(), InputError, "cannot open ccx .dat file '" << dat_path << "'");
  std::vector<std::map<int, Vec3>> steps;
  std::string line;
  int line_no = 0;
  bool in_block = false;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.find("displacements (vx,vy,vz)") != std::string::npos) {
      steps.emplace_back();
      in_block = true;
      continue;
    }
    if (!in_block) continue;
    std::istringstream ls(line);
    int id;
    Vec3 u;
    if (!(ls >> id)) {
      // Blank line right after the header, or the end of the block.
      if (!steps.back().empty()) in_block = false;
      continue;
    }
    if (!(ls >> u.x() >> u.y() >> u.z()))
      throw InputError("malformed displacement line in ccx output", dat_path, line_no);
    steps.back()[id] = u;
  }
  return steps;
}

Mat6 ccx_reference_compliance(int ccx_node, int ccx_rot_node,
                              const std::vector<std::map<int, Vec3>>& steps) {
  STIFFX_CHECK(steps.size() == 6, InputError,
               "ccx output has " << steps.size() << " displacement blocks; expected 6 (one per "
                                 << "unit wrench Fx Fy Fz Mx My Mz)");
  Mat6 C;
  for (int k = 0; k < 6; ++k) {
    for (const auto& [id, rows] : {std::pair{ccx_node, 0}, std::pair{ccx_rot_node, 3}}) {
      const auto it = steps[k].find(id);
      STIFFX_CHECK(it != steps[k].end(), InputError,
                   "ccx output lacks node " << id << " in step " << k + 1);
      C.block<3, 1>(rows, k) = it->second;
    }
  }
  return C;
}

Mat6 ccx_reference_compliance(const CcxDeckInfo& info, int node,
                              const std::vector<std::map<int, Vec3>>& steps) {
  STIFFX_CHECK(
      node >= 0 && node < static_cast<int>(info.ccx_node.size()) && info.ccx_rot_node[node] > 0,
      InputError, "node " << node << " is not a 6-DOF node of the deck");
  return ccx_reference_compliance(info.ccx_node[node], info.ccx_rot_node[node], steps);
}

MatX ccx_full_displacements(const DofMap& dofs, const CcxDeckInfo& info,
                            const std::vector<std::map<int, Vec3>>& steps) {
  MatX U = MatX::Zero(dofs.n_dofs, static_cast<int>(steps.size()));
  const int n_nodes = static_cast<int>(dofs.first_dof.size());
  for (std::size_t s = 0; s < steps.size(); ++s) {
    for (int n = 0; n < n_nodes; ++n) {
      const auto it = steps[s].find(info.ccx_node[n]);
      STIFFX_CHECK(it != steps[s].end(), InputError,
                   "ccx output lacks node " << info.ccx_node[n] << " in step " << s + 1);
      U.block<3, 1>(dofs.first_dof[n], s) = it->second;
      if (info.ccx_rot_node[n] > 0) {
        const auto jt = steps[s].find(info.ccx_rot_node[n]);
        STIFFX_CHECK(
            jt != steps[s].end(), InputError,
            "ccx output lacks rotation node " << info.ccx_rot_node[n] << " in step " << s + 1);
        U.block<3, 1>(dofs.first_dof[n] + 3, s) = jt->second;
      }
    }
  }
  return U;
}

}  // namespace stiffx::fem
