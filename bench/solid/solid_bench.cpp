// stiffx vs CalculiX for the 6×6 tip compliance of a clamped tet10 rod (RBE2 tip).
//
//   solid_bench mesh  --size H --out rod.msh [--length L --diameter D]
//       meshes the rod with gmsh (not timed against ccx) and writes .msh 4.1;
//   solid_bench solve rod.msh --mode six [--ccx-steps N] [--ccx-single] [--threads T] [--workdir D]
//       reads the mesh and solves the 6 unit wrenches with stiffx (CHOLMOD), then writes the same
//       model as a CalculiX deck with N steps (0 = skip ccx) and runs ccx; with --ccx-single also
//       a 1-step deck; compares every nodal displacement;
//   solid_bench solve rod.msh --mode single [--threads T] [--ordering nodes|default]
//       the single load case (Fx = 1 N at the tip) with stiffx alone, end to end.
// Prints one JSON object per run on stdout.
//
// Each `solve` runs in its own process, so VmHWM is the peak of that mesh size alone (ccx is a
// child: its peak is getrusage(RUSAGE_CHILDREN).ru_maxrss).
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "bench/bench_support.hpp"
#include "core/errors.hpp"
#include "fem/dof_map.hpp"
#include "fem/face_coupling.hpp"
#include "fem/io/ccx.hpp"
#include "fem/io/msh.hpp"
#include "fem/platform_stiffness.hpp"
#include "fem/reduced_assembly.hpp"
#include "fem/solid_assembly.hpp"
#include "meshes/shapes.hpp"

#include <nlohmann/json.hpp>

using namespace stiffx;
using stiffx::bench::arg;
using stiffx::bench::Clock;
using stiffx::bench::flag;
using stiffx::bench::since;
using stiffx::bench::vm_hwm_mib;
using json = nlohmann::json;

namespace {

double cpu_seconds() {
  rusage ru;
  getrusage(RUSAGE_SELF, &ru);
  return ru.ru_utime.tv_sec + 1e-6 * ru.ru_utime.tv_usec + ru.ru_stime.tv_sec +
         1e-6 * ru.ru_stime.tv_usec;
}

struct RodModel {
  fem::Model model;
  int tip = -1;
  double length = 0;
};

RodModel build_model(const fem::MshSolidMesh& m) {
  RodModel r;
  const int mat = r.model.add_material(fem::Material::from_E_nu("steel", 210e9, 0.3, 7850));
  const int first = fem::add_solid_mesh(r.model, m.nodes, m.tets, m.type, mat);
  for (int n : m.face_nodes.at("end_a")) {
    fem::Support s;
    s.name = "clamp";
    s.node = first + n;
    r.model.add_support(s);
  }
  const std::vector<int>& tip_face = m.face_nodes.at("end_b");
  r.length = tip_face.empty() ? 0.0 : m.nodes[tip_face.back()].z();
  r.tip = r.model.add_node(Vec3(0, 0, r.length), 6);
  fem::tie_face(r.model, first, tip_face, r.tip, FaceCoupling::rigid, "tip");
  return r;
}

int cmd_mesh(int argc, char** argv) {
  meshes::MeshOptions o;
  o.size = std::stod(arg(argc, argv, "--size", "0.01"));
  o.write_msh_path = arg(argc, argv, "--out", "rod.msh");
  const double L = std::stod(arg(argc, argv, "--length", "0.5"));
  const double D = std::stod(arg(argc, argv, "--diameter", "0.05"));
  const auto t0 = Clock::now();
  const meshes::SolidMesh mesh = meshes::mesh_rod(L, D, o);
  std::printf(
      "{\"mesh\": \"%s\", \"size\": %g, \"n_nodes\": %zu, \"n_tets\": %zu, "
      "\"straightened\": %d, \"mesh_seconds\": %.2f}\n",
      o.write_msh_path.c_str(), o.size, mesh.nodes.size(), mesh.tets.size(),
      mesh.n_straightened_elements, since(t0));
  return 0;
}

int cmd_solve(int argc, char** argv) {
  const std::string msh = argv[2];
  const std::string mode = arg(argc, argv, "--mode", "six");
  const int ccx_steps = std::stoi(arg(argc, argv, "--ccx-steps", "0"));
  const bool ccx_single = flag(argc, argv, "--ccx-single");
  const int threads = std::stoi(arg(argc, argv, "--threads", "2"));
  const std::string workdir = arg(argc, argv, "--workdir", "/tmp");
  STIFFX_CHECK(mode == "six" || mode == "single", InputError,
               "--mode must be six or single, got '" << mode << "'");

  // stiffx end to end: read mesh, build model, solve (6 unit wrenches or one load case).
  const auto t_start = Clock::now();
  const double cpu0 = cpu_seconds();
  const fem::MshSolidMesh mesh = fem::extract_solid_mesh(fem::read_msh(msh));
  RodModel rod = build_model(mesh);
  const double t_read = since(t_start);
  fem::PlatformStiffnessOptions opt;
  opt.twist_path = false;
  opt.n_threads = threads;
  // --ordering default: CHOLMOD's own strategy (AMD, then METIS when AMD's fill is poor) instead
  // of METIS on the node graph (the comparison the ordering choice rests on).
  if (arg(argc, argv, "--ordering", "nodes") == "default") opt.node_ordering_min_dofs = 1 << 30;
  fem::PlatformStiffnessData data;
  if (mode == "six") {
    fem::compute_platform_stiffness(rod.model, rod.tip, opt, data);
  } else {
    const fem::DofMap dofs = fem::build_dof_map(rod.model);
    MatX f = MatX::Zero(dofs.n_dofs, 1);
    f(dofs.first_dof[rod.tip], 0) = 1.0;  // Fx = 1 N at the tip
    data.displacements = fem::compute_static_response(rod.model, f, opt, data);
  }
  const double t_total = since(t_start);
  const double cpu_total = cpu_seconds() - cpu0;
  const double hwm_stiffx = vm_hwm_mib();

  const size_t n_el = rod.model.solids.size();
  const auto& sec = data.seconds;
  json out;
  out["mesh"] = msh;
  out["mode"] = mode;
  out["n_tets"] = n_el;
  out["n_dofs"] = data.n_full_dofs;
  out["n_reduced"] = data.n_reduced_dofs;
  out["threads"] = threads;
  out["stiffx"] = {{"read_build", t_read},
                   {"diagnose", sec.diagnose},
                   {"constraints", sec.constraints},
                   {"pattern", sec.pattern},
                   {"assemble", sec.assemble},
                   {"analyze", sec.analyze},
                   {"factorize", sec.factorize},
                   {"solve", sec.solve},
                   {"refinement_steps", data.refinement_steps},
                   {"total", t_total},
                   {"cpu_total", cpu_total},
                   {"elements_per_s", n_el / sec.assemble},
                   {"nnz_A_upper", data.solver_stats.nnz_A},
                   {"nnz_L", data.solver_stats.nnz_L},
                   {"factor_gflop", data.solver_stats.flops * 1e-9},
                   {"factor_gflops", data.solver_stats.flops * 1e-9 / sec.factorize},
                   {"ordering", data.solver_stats.ordering},
                   {"peak_mib", hwm_stiffx},
                   {"residual", data.residual}};
  if (mode == "six") {
    std::vector<double> c(6);
    for (int i = 0; i < 6; ++i) c[i] = data.C(i, i);
    out["C_tip_diagonal"] = c;
  }

  // ccx on the same mesh and boundary conditions; stiffx's factor is freed first so that the
  // two codes never hold their factors at once (ccx is a child: its peak is RUSAGE_CHILDREN).
  data.solver.release();
  data.assembly = fem::ReducedPattern{};
  auto run_ccx = [&](int n_steps, const char* tag) {
    std::vector<fem::CcxLoadCase> cases = fem::unit_wrench_load_cases(rod.tip);
    cases.resize(n_steps);
    const std::string inp = workdir + "/bench_" + tag + ".inp";
    const fem::CcxDeckInfo info = fem::write_ccx_deck(rod.model, cases, inp);
    const fem::CcxRun run = fem::run_ccx(inp, threads);
    rusage ru;
    getrusage(RUSAGE_CHILDREN, &ru);
    const auto steps = fem::read_ccx_dat_displacements(run.dat_path);
    const fem::DofMap dofs = fem::build_dof_map(rod.model);
    const MatX U = fem::ccx_full_displacements(dofs, info, steps);
    double du = 0, umax = 0;
    for (int s = 0; s < std::min<int>(n_steps, data.displacements.cols()); ++s) {
      du = std::max(du, (U.col(s) - data.displacements.col(s)).cwiseAbs().maxCoeff());
      umax = std::max(umax, data.displacements.col(s).cwiseAbs().maxCoeff());
    }
    out[std::string("ccx_") + tag] = {{"steps", n_steps},
                                      {"wall", run.wall_seconds},
                                      {"peak_mib_children", ru.ru_maxrss / 1024.0},
                                      {"max_rel_diff", du / umax}};
    std::remove(run.dat_path.c_str());
    std::remove((workdir + "/bench_" + tag + ".frd").c_str());
  };
  if (ccx_steps > 0) run_ccx(ccx_steps, ccx_steps == 6 ? "six" : "steps");
  if (ccx_single && ccx_steps != 1) run_ccx(1, "single");
  std::printf("%s\n", out.dump().c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    if (argc >= 2 && std::string(argv[1]) == "mesh") return cmd_mesh(argc, argv);
    if (argc >= 3 && std::string(argv[1]) == "solve") return cmd_solve(argc, argv);
    std::fprintf(stderr,
                 "usage: solid_bench mesh --size H --out F.msh | solve F.msh "
                 "[--ccx-steps N] [--ccx-single] [--threads T] [--workdir D]\n");
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "solid_bench: %s\n", e.what());
    return 1;
  }
}
