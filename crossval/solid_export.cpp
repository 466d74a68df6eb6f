#include "crossval/solid_export.hpp"

#include <algorithm>
#include <array>
#include <fstream>
#include <iomanip>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/errors.hpp"
#include "core/tet10_reference.hpp"
#include "crossval/output/json_values.hpp"
#include "crossval/sweep_digest.hpp"

namespace stiffx::crossval {

fem::CcxDeckInfo write_solid_ccx_deck(const SolidModel& sm, const std::string& path,
                                      const std::string& heading, bool result_files) {
  fem::CcxDeckOptions o;
  o.print_node = sm.reference_node;
  o.result_files = result_files;
  // The rigid platform ties 6-DOF joint nodes, which *RIGID BODY cannot take; every rigid
  // coupling is written as *EQUATION rows in independent dofs (no chains).
  o.rigid_style = fem::CcxRigidStyle::equation;
  o.heading = heading;
  return fem::write_ccx_deck(sm.model, fem::unit_wrench_load_cases(sm.reference_node), path, o);
}

void write_solid_ccx_export(const std::string& case_name, const PoseRun& pose,
                            const std::string& folder, bool result_files) {
  STIFFX_CHECK(
      pose.solid_model && pose.solid, Error,
      "the CalculiX export needs the solid model of pose '" << pose.placement.pose_name << "'");
  const SolidModel& sm = *pose.solid_model;
  const fem::CcxDeckInfo info = write_solid_ccx_deck(
      sm, folder + "/model.inp", "stiffx solid model of " + case_name + ", six unit wrenches",
      result_files);
  const ModelResult& mr = pose.model(ModelKind::solid);
  nlohmann::json j;
  j["format"] = kCcxSidecarFormat;
  j["stiffx_version"] = stiffx_version();
  j["stiffx_commit"] = stiffx_commit();
  j["case"] = case_name;
  j["pose"] = pose.placement.pose_name;
  j["deck"] = "model.inp";
  j["mesh"] = mr.mesh;
  j["reference_node"] = info.ccx_node[sm.reference_node];
  j["rotation_node"] = info.ccx_rot_node[sm.reference_node];
  j["steps"] = {"Fx", "Fy", "Fz", "Mx", "My", "Mz"};
  j["units"] = "SI: C blocks m/N, m/(N*m), rad/N, rad/(N*m); order [x y z thx thy thz]";
  j["frame"] = "base";
  j["C"] = matrix_json(pose.solid->C);
  std::ofstream f(folder + "/model.stiffx.json", std::ios::binary | std::ios::trunc);
  f << j.dump(2) << "\n";
  f.close();
  STIFFX_CHECK(f.good(), Error, "write failed: '" << folder << "/model.stiffx.json'");
}

void write_solid_msh(const SolidModel& sm, const std::vector<std::string>& limb_names,
                     const std::string& path) {
  const auto& m = sm.model;
  STIFFX_CHECK(
      sm.solid_limb.size() == m.solids.size(), Error,
      "solid model: limb bookkeeping does not match its " << m.solids.size() << " elements");
  // Per limb: its elements and nodes (each segment mesh has its own nodes).
  std::map<int, std::vector<std::size_t>> elems;
  std::map<int, std::set<int>> nodes;
  for (std::size_t e = 0; e < m.solids.size(); ++e) {
    STIFFX_CHECK(m.solids[e].type == fem::SolidType::tet10, Error,
                 ".msh export: element " << e << " is not a tet10");
    const int l = sm.solid_limb[e];
    elems[l].push_back(e);
    for (int a = 0; a < 10; ++a) nodes[l].insert(m.solids[e].nodes[a]);
  }
  std::ostringstream os;
  os << std::setprecision(17);
  os << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";
  os << "$PhysicalNames\n" << elems.size() << "\n";
  for (const auto& [l, v] : elems) {
    const std::string name = l >= 0 && l < static_cast<int>(limb_names.size())
                                 ? limb_names[l]
                                 : "limb" + std::to_string(l);
    os << "3 " << l + 1 << " \"" << name << "\"\n";
  }
  os << "$EndPhysicalNames\n";
  os << "$Entities\n0 0 0 " << elems.size() << "\n";
  for (const auto& [l, ns] : nodes) {
    Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
    for (int n : ns) {
      lo = lo.cwiseMin(m.nodes[n].x);
      hi = hi.cwiseMax(m.nodes[n].x);
    }
    os << l + 1 << " " << lo.x() << " " << lo.y() << " " << lo.z() << " " << hi.x() << " " << hi.y()
       << " " << hi.z() << " 1 " << l + 1 << " 0\n";
  }
  os << "$EndEntities\n";
  std::size_t n_nodes = 0;
  int min_node = std::numeric_limits<int>::max(), max_node = 0;
  for (const auto& [l, ns] : nodes) {
    n_nodes += ns.size();
    min_node = std::min(min_node, *ns.begin());
    max_node = std::max(max_node, *ns.rbegin());
  }
  // Node tag = model node index + 1. The header's tag range is that of the nodes written (the
  // reference nodes of the couplings carry no element and are left out; `gmsh -check` warns on a
  // range that is not the written one).
  os << "$Nodes\n"
     << nodes.size() << " " << n_nodes << " " << min_node + 1 << " " << max_node + 1 << "\n";
  for (const auto& [l, ns] : nodes) {
    os << "3 " << l + 1 << " 0 " << ns.size() << "\n";
    for (int n : ns) os << n + 1 << "\n";
    for (int n : ns) {
      const Vec3& x = m.nodes[n].x;
      os << x.x() << " " << x.y() << " " << x.z() << "\n";
    }
  }
  os << "$EndNodes\n";
  os << "$Elements\n" << elems.size() << " " << m.solids.size() << " 1 " << m.solids.size() << "\n";
  // stiffx keeps VTK order; gmsh's tet10 swaps the last two midside nodes (docs/architecture.md,
  // "Measured facts").
  constexpr std::array<int, 10> vtk_of_gmsh =
      tet10_reference::permutation(NodeOrdering::vtk, NodeOrdering::gmsh);
  for (const auto& [l, es] : elems) {
    os << "3 " << l + 1 << " 11 " << es.size() << "\n";
    for (std::size_t e : es) {
      os << e + 1;
      for (int a = 0; a < 10; ++a) os << " " << m.solids[e].nodes[vtk_of_gmsh[a]] + 1;
      os << "\n";
    }
  }
  os << "$EndElements\n";
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  STIFFX_CHECK(f.good(), Error, "cannot write '" << path << "'");
  f << os.str();
  f.close();
  STIFFX_CHECK(f.good(), Error, "write failed: '" << path << "'");
}

}  // namespace stiffx::crossval
