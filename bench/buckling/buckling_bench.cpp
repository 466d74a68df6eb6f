// The n lowest buckling factors of a clamped-free tet10 column (structured mesh,
// tests/fem/structured_column.hpp) with stiffx's compute_buckling, against the time of one
// CHOLMOD factorization of its K and against CalculiX *BUCKLE on the same mesh.
//
//   buckling_bench [--nx 8 --ny 12 --nz 120] [--modes 10] [--workdir D] [--no-ccx]
//
// Default: a 50 × 75 × 1000 mm column, 8 × 12 × 120 hexes → 69120 tet10, 3.07e5 dofs. ccx gets
// the load scaled to λ ≈ 50 (its fixed initial shift σ = 1 is inaccurate for large factors,
// tests/fem/solid_buckling_test.cpp). Prints one line per figure.
#include <sys/stat.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

#include "bench/bench_support.hpp"
#include "core/constants.hpp"
#include "fem/buckling.hpp"
#include "fem/io/ccx.hpp"
#include "fem/reduced_assembly.hpp"
#include "structured_column.hpp"

using namespace stiffx;
using stiffx::bench::arg;
using stiffx::bench::Clock;
using stiffx::bench::flag;
using stiffx::bench::since;


int main(int argc, char** argv) try {
  const int nx = std::stoi(arg(argc, argv, "--nx", "8"));
  const int ny = std::stoi(arg(argc, argv, "--ny", "12"));
  const int nz = std::stoi(arg(argc, argv, "--nz", "120"));
  const int n_modes = std::stoi(arg(argc, argv, "--modes", "10"));
  const std::string dir = arg(argc, argv, "--workdir", "/tmp/stiffx_buckling_bench");
  const double b = 0.05, h = 0.075, L = 1.0;
  const fem::Material steel = fem::Material::from_E_nu("steel", 210e9, 0.3, 7850);
  auto t0 = Clock::now();
  const fem::testing::StructuredColumn c =
      fem::testing::structured_column(b, h, L, nx, ny, nz, steel);
  std::printf("mesh: %d x %d x %d hexes, %d tet10, %zu nodes (%.2f s)\n", nx, ny, nz, c.n_tets,
              c.model.nodes.size(), since(t0));

  fem::BucklingLoad load;
  load.nodal = c.load;
  fem::BucklingOptions o;
  o.n_modes = n_modes;
  o.platform_tangent = false;
  fem::BucklingData d;
  t0 = Clock::now();
  fem::compute_buckling(c.model, load, o, d);
  const double t_buckling = since(t0);

  // One factorization of the same reduced K (symbolic analysis + numeric), the unit of cost.
  fem::CholmodSolver solver;
  const fem::UpperMatrix K_upper = fem::upper_of(d.K);
  t0 = Clock::now();
  solver.analyze(K_upper);
  solver.factorize(K_upper);
  const double t_factor = since(t0);
  std::printf(
      "stiffx: %d reduced dofs; compute_buckling (%d modes, incl. assembly, static "
      "solve, K_G) %.2f s; one factorization of K %.2f s; ratio %.2f\n",
      d.statics.n_reduced_dofs, n_modes, t_buckling, t_factor, t_buckling / t_factor);
  for (std::size_t i = 0; i < d.load_factors.size(); ++i)
    std::printf("  lambda_%zu = %.10g N (residual %.1e)\n", i + 1, d.load_factors[i],
                d.residual[i]);
  if (flag(argc, argv, "--no-ccx")) return 0;

  ::mkdir(dir.c_str(), 0755);
  const std::string inp = dir + "/column_buckle.inp";
  const double scale = d.load_factors[0] / 50;  // λ_ccx ≈ 50: a unit choice for ccx's shift
  fem::CcxDeckOptions deck;
  deck.buckle_modes = n_modes;
  std::vector<std::pair<int, Wrench>> loads = c.tip_loads;
  for (auto& l : loads) l.second *= scale;
  fem::write_ccx_deck(c.model, {{"tip", loads}}, inp, deck);
  const fem::CcxRun run = fem::run_ccx(inp, 1);
  const std::vector<double> ccx = fem::read_ccx_dat_buckling_factors(run.dat_path);
  double dev = 0;
  for (std::size_t i = 0; i < std::min(ccx.size(), d.load_factors.size()); ++i)
    dev = std::max(dev, std::abs(d.load_factors[i] - scale * ccx[i]) / (scale * ccx[i]));
  std::printf(
      "ccx *BUCKLE (1 thread, SPOOLES): %.2f s wall; ratio to stiffx %.2f; max |lambda - "
      "lambda_ccx| / lambda_ccx = %.2e over %zu modes\n",
      run.wall_seconds, run.wall_seconds / t_buckling, dev, ccx.size());
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "buckling_bench: %s\n", e.what());
  return 1;
}
