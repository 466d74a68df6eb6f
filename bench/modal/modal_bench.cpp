// The n lowest natural modes of a clamped tet10 rod (RBE2 tip) with stiffx (one CHOLMOD
// factorization of K, shift-invert Lanczos) against CalculiX *FREQUENCY on the same mesh, and
// against stiffx's own single factorization of K, in one run (results: bench/modal/RESULTS.md).
//
//   modal_bench rod.msh [--modes 20] [--threads 2] [--workdir D] [--no-ccx] [--curved]
//
// rod.msh: from `solid_bench mesh --size H --out rod.msh` (D = 50 mm, L = 500 mm; H = 0.0042
// gives ~2.9e5 dofs). Midside nodes are moved to their edge midpoints unless --curved (ccx
// integrates a modal step's stiffness with 15 points, stiffx with 4: identical for straight
// edges only). Prints one JSON object.
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "bench/bench_support.hpp"
#include "core/errors.hpp"
#include "fem/face_coupling.hpp"
#include "fem/io/ccx.hpp"
#include "fem/io/msh.hpp"
#include "fem/modal.hpp"
#include "fem/solid_assembly.hpp"

#include <nlohmann/json.hpp>

using namespace stiffx;
using stiffx::bench::arg;
using stiffx::bench::Clock;
using stiffx::bench::flag;
using stiffx::bench::since;
using stiffx::bench::vm_hwm_mib;


int main(int argc, char** argv) try {
  if (argc < 2) {
    std::fprintf(stderr,
                 "usage: modal_bench rod.msh [--modes N] [--threads T] [--workdir D] "
                 "[--no-ccx] [--curved]\n");
    return 2;
  }
  const int n_modes = std::stoi(arg(argc, argv, "--modes", "20"));
  const int threads = std::stoi(arg(argc, argv, "--threads", "2"));
  const std::string workdir = arg(argc, argv, "--workdir", "/tmp");
  const auto t_all = Clock::now();
  const fem::MshSolidMesh m = fem::extract_solid_mesh(fem::read_msh(argv[1]));
  fem::Model model;
  const int mat = model.add_material(fem::Material::from_E_nu("steel", 210e9, 0.3, 7850));
  const int first = fem::add_solid_mesh(model, m.nodes, m.tets, m.type, mat);
  for (int n : m.face_nodes.at("end_a")) {
    fem::Support s;
    s.name = "clamp";
    s.node = first + n;
    model.add_support(s);
  }
  const std::vector<int>& tip_face = m.face_nodes.at("end_b");
  const int tip = model.add_node(Vec3(0, 0, m.nodes[tip_face.back()].z()), 6);
  fem::tie_face(model, first, tip_face, tip, FaceCoupling::rigid, "tip");
  if (!flag(argc, argv, "--curved")) {
    const int edges[6][2] = {{0, 1}, {1, 2}, {2, 0}, {0, 3}, {1, 3}, {2, 3}};
    for (const fem::SolidElement& s : model.solids)
      for (int k = 0; k < 6; ++k)
        model.nodes[s.nodes[4 + k]].x =
            0.5 * (model.nodes[s.nodes[edges[k][0]]].x + model.nodes[s.nodes[edges[k][1]]].x);
  }
  const double read_seconds = since(t_all);

  fem::ModalOptions o;
  o.n_modes = n_modes;
  // ccx 2.20's C3D10 mass rule (4 points), so both codes solve the same matrices.
  o.mass.tet10_mass_points = flag(argc, argv, "--exact-mass") ? 15 : 4;
  o.n_threads = threads;
  fem::ModalData d;
  const auto t0 = Clock::now();
  fem::compute_modes(model, o, d);
  const double stiffx_seconds = since(t0);
  nlohmann::json out;
  out["n_reduced_dofs"] = d.n_reduced_dofs;
  out["n_tets"] = model.solids.size();
  out["n_modes"] = n_modes;
  out["stiffx"] = {{"total", stiffx_seconds},
                   {"diagnose", d.seconds.diagnose},
                   {"constraints", d.seconds.constraints},
                   {"assemble_K", d.seconds.assemble_K},
                   {"assemble_M", d.seconds.assemble_M},
                   {"reduce_M", d.seconds.reduce_M},
                   {"analyze", d.seconds.analyze},
                   {"factorize_K", d.seconds.factorize},
                   {"lanczos", d.seconds.eigen},
                   {"solves", d.n_operations},
                   {"restarts", d.n_iterations},
                   {"max_residual", *std::max_element(d.residual.begin(), d.residual.end())},
                   {"peak_mib", vm_hwm_mib()},
                   {"frequencies_hz", d.frequency_hz}};
  out["read_seconds"] = read_seconds;
  out["ratio_modal_to_one_factorization"] = stiffx_seconds / d.seconds.factorize;
  if (!flag(argc, argv, "--no-ccx")) {
    const std::string inp = workdir + "/modal_bench.inp";
    fem::CcxDeckOptions deck;
    deck.rigid_style = fem::CcxRigidStyle::equation;
    deck.frequency_modes = n_modes;
    fem::write_ccx_deck(model, {}, inp, deck);
    const fem::CcxRun run = fem::run_ccx(inp, threads);
    const std::vector<double> eig = fem::read_ccx_dat_eigenvalues(run.dat_path);
    double dev = 0;
    for (int i = 0; i < n_modes && i < static_cast<int>(eig.size()); ++i)
      dev = std::max(dev, std::abs(std::sqrt(d.omega2[i]) - std::sqrt(eig[i])) / std::sqrt(eig[i]));
    rusage ru;
    getrusage(RUSAGE_CHILDREN, &ru);
    out["ccx"] = {{"wall", run.wall_seconds},
                  {"peak_mib", ru.ru_maxrss / 1024.0},
                  {"max_rel_frequency_deviation", dev}};
    out["ratio_ccx_to_stiffx"] = run.wall_seconds / stiffx_seconds;
  }
  std::printf("%s\n", out.dump(2).c_str());
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "error: %s\n", e.what());
  return 1;
}
