// stiffx_bench_sweep — poses per second of a stiffness map, in one run (docs/outputs.md, "Sweeps").
//
// Description: the Zhang 2018 2RPU-2SPR case over an N × N grid of alpha, beta in [-40, 40] deg
// at z = 853 mm (41 × 41, the grid the condensed solid model was made for: docs/architecture.md,
// "Superelements"), evaluated by stiffx's sweep stage with
//   1. the analytic models (exact screw model + the paper's method), 1 thread;
//   2. the beam FE alone, 1 thread, a fresh solver workspace per pose (symbolic analysis every
//      pose) against one workspace kept across poses (symbolic analysis once, numeric refactor);
//   3. the beam FE alone with the workspace kept, on 2 threads;
//   4. the condensed solid (superelements condensed once per sweep, in the run: the cache starts
//      empty) on 1 and 2 threads, against full solid solves (one mesh and factorization per
//      pose) over an M × M grid spanning the same range, at the same mesh level, in the same
//      run; with the largest deviation of the condensed K from the full solid K on that grid;
// and checks that the 2-thread maps equal the 1-thread maps bit for bit.
// Sample run:   stiffx_bench_sweep [N=41] [REPEATS=3] [MESH=quick] [M=3]
//               STIFFX_BENCH_BEAM_ONLY=1 stiffx_bench_sweep 41   (stages 2, 3 and the breakdown)
// Expected result: a table of poses/s and the ratios; the best of REPEATS runs of each is taken.
// Take figures only on a quiet machine: the load average is printed before and after.
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "crossval/beam_builder.hpp"
#include "crossval/case.hpp"
#include "crossval/condensed_builder.hpp"
#include "crossval/mesh_level.hpp"
#include "crossval/stages/models.hpp"
#include "crossval/stages/sweep.hpp"

using namespace stiffx;
using namespace stiffx::crossval;

namespace {

std::string loadavg() {
  std::ifstream in("/proc/loadavg");
  std::string a, b, c;
  in >> a >> b >> c;
  return a + " " + b + " " + c;
}

SweepOptions only(std::initializer_list<ModelKind> ms, int threads, bool reuse,
                  MeshLevel level = MeshLevel::standard) {
  SweepOptions o;
  o.mesh_level = level;
  o.models = {};
  for (ModelKind m : ms) o.models[index_of(m)] = true;
  o.n_threads = threads;
  o.reuse_workspace = reuse;
  return o;
}

// Best poses/s of `repeats` runs; the last run's map in `last`.
double rate(const Case& c, const SweepOptions& o, int repeats, SweepRun* last = nullptr) {
  double best = 0;
  for (int k = 0; k < repeats; ++k) {
    SweepRun r = run_sweep(c, c.sweeps[0], o);
    for (const auto& p : r.points)
      for (ModelKind m : kModelKinds)
        if (o.models[index_of(m)] && !p.model(m).available()) {
          std::fprintf(stderr, "point %d: %s unavailable: %s\n", p.index, to_string(m),
                       p.model(m).status.text().c_str());
          std::exit(1);
        }
    best = std::max(best, static_cast<double>(r.points.size()) / r.seconds);
    if (last) *last = std::move(r);
  }
  return best;
}

// The Zhang case with an n × n grid over alpha, beta in [-40, 40] deg.
Case zhang_grid(const std::string& file, int n) {
  std::ifstream in(file);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  text = text.substr(0, text.find("\nsweep:"));
  text += "\nsweep:\n  - name: bench\n    grid:\n      alpha: [-40, 40, " + std::to_string(n) +
          "]\n      beta: [-40, 40, " + std::to_string(n) + "]\n";
  return load_case_from_string(text, file);
}

bool same_maps(const SweepRun& a, const SweepRun& b, ModelKind m) {
  bool identical = a.points.size() == b.points.size();
  for (std::size_t i = 0; identical && i < a.points.size(); ++i)
    identical = (a.points[i].model(m).K.array() == b.points[i].model(m).K.array()).all();
  return identical;
}

// Stage 4: condensed solid against full solid solves. Returns false if the maps of 1 and 2
// threads differ.
bool bench_condensed(const Case& c, const Case& small, MeshLevel level) {
  SweepRun serial, parallel, warm1, warm2, both, cond_small;
  SuperElementCache cache;  // filled by the first run, then kept (warm runs)
  SweepOptions o1 = only({ModelKind::solid_condensed}, 1, true, level);
  o1.condensed_cache = &cache;
  SweepOptions o2 = o1;
  o2.n_threads = 2;
  const double t0 = wall_seconds();
  const double cold = rate(c, o1, 1, &serial);
  const double t1 = wall_seconds();
  const double n_built = cache.n_built(), build_s = cache.seconds_building();
  const double hot1 = rate(c, o1, 1, &warm1);
  const double hot2 = rate(c, o2, 1, &warm2);
  // 2 threads from an empty cache (the entries are built under the cache's lock).
  const double cold2 = rate(c, only({ModelKind::solid_condensed}, 2, true, level), 1, &parallel);
  // The full solid and the condensed solid on the small grid, one thread, same run.
  const double t_full0 = wall_seconds();
  rate(small, only({ModelKind::solid}, 1, true, level), 1, &both);
  const double full = static_cast<double>(both.points.size()) / (wall_seconds() - t_full0);
  rate(small, only({ModelKind::solid_condensed}, 1, true, level), 1, &cond_small);
  double dev = 0;
  for (std::size_t i = 0; i < both.points.size(); ++i) {
    const Mat6& Ks = both.points[i].model(ModelKind::solid).K;
    const Mat6& Kc = cond_small.points[i].model(ModelKind::solid_condensed).K;
    dev = std::max(dev, (Kc - Ks).cwiseAbs().maxCoeff() / Ks.cwiseAbs().maxCoeff());
  }
  const bool identical = same_maps(serial, parallel, ModelKind::solid_condensed) &&
                         same_maps(serial, warm2, ModelKind::solid_condensed) &&
                         same_maps(serial, warm1, ModelKind::solid_condensed);
  std::printf("%-58s %12.1f   (%.1f s, of which %.0f links meshed and condensed: %.1f s)\n",
              "condensed solid, empty cache, 1 thread", cold, t1 - t0, n_built, build_s);
  std::printf("%-58s %12.1f\n", "condensed solid, empty cache, 2 threads", cold2);
  std::printf("%-58s %12.1f\n", "condensed solid, cache kept, 1 thread", hot1);
  std::printf("%-58s %12.1f\n", "condensed solid, cache kept, 2 threads", hot2);
  std::printf("%-58s %12.3f   (%zu poses, %s mesh)\n", "full solid, 1 thread", full,
              both.points.size(), to_string(level));
  std::printf("ratio condensed (empty cache, 1 thread) / full solid: %.0f\n", cold / full);
  std::printf("condensed vs full solid on the %zu-pose grid: max |dK| / max |K| = %.3g\n",
              both.points.size(), dev);
  std::printf("condensed maps (empty/kept cache, 1/2 threads) equal bit for bit: %s\n",
              identical ? "yes" : "NO");
  return identical;
}

}  // namespace

// Where a beam pose's time goes (the home pose, one workspace, 200 solves), printed per stage.
void print_beam_breakdown(const Case& c) {
  fem::PlatformStiffnessData d;
  {
    // As a sweep's workspace: OpenBLAS left on one thread between the small factorizations
    // (STIFFX_BENCH_NO_BLAS_SWITCH: the BLAS default for every call instead).
    fem::CholmodSolver::Options so;
    so.leave_blas_single_threaded = true;
    if (std::getenv("STIFFX_BENCH_NO_BLAS_SWITCH")) so.single_thread_below_flops = 0;
    d.solver.set_options(so);
    d.solver_inner.set_options(so);
  }
  fem::PlatformStiffnessTimings acc;
  double build = 0, place = 0;
  int n_certified = 0, n_pattern_kept = 0;
  const int reps = 200;
  for (int i = 0; i < reps; ++i) {
    const double t0 = wall_seconds();
    const Placement p2 = solve_pose(c, c.poses[0]);
    const double t1 = wall_seconds();
    const BeamModel bm = build_beam_model(c, p2);
    const double t2 = wall_seconds();
    solve_beam(bm, d);
    place += t1 - t0;
    build += t2 - t1;
    const auto& t = d.seconds;
    acc.diagnose += t.diagnose;
    acc.constraints += t.constraints;
    acc.pattern += t.pattern;
    acc.assemble += t.assemble;
    acc.analyze += t.analyze;
    acc.factorize += t.factorize;
    acc.solve += t.solve;
    acc.twist_path += t.twist_path;
    acc.total += t.total;
    n_certified += d.mechanisms.certified ? 1 : 0;
    n_pattern_kept += d.assembly.reused ? 1 : 0;
  }
  const double k = 1e3 / reps;
  std::printf(
      "beam pose breakdown [ms] (%d full, %d reduced dofs): pose solve %.3f, build "
      "%.3f, mechanism diagnosis %.3f, constraints %.3f, pattern %.3f, assemble %.3f, "
      "analyze %.3f, factorize %.3f, solve %.3f, twist path %.3f, platform total %.3f\n",
      d.n_full_dofs, d.n_reduced_dofs, place * k, build * k, acc.diagnose * k, acc.constraints * k,
      acc.pattern * k, acc.assemble * k, acc.analyze * k, acc.factorize * k, acc.solve * k,
      acc.twist_path * k, acc.total * k);
  std::printf("of %d solves: %d diagnosed by the rank certificate (no SVD), %d kept the pattern\n",
              reps, n_certified, n_pattern_kept);
  fem::restore_blas_threads();
}

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::atoi(argv[1]) : 41;
  const int repeats = argc > 2 ? std::atoi(argv[2]) : 3;
  const auto level = parse_mesh_level(argc > 3 ? argv[3] : "quick");
  const int m_small = argc > 4 ? std::atoi(argv[4]) : 3;
  if (!level || n < 1 || repeats < 1 || m_small < 1) {
    std::fprintf(stderr, "usage: stiffx_bench_sweep [N] [REPEATS] [quick|default|fine] [M]\n");
    return 2;
  }
  const std::string file = std::string(STIFFX_SOURCE_DIR) + "/cases/zhang2018_2rpu2spr_home.yaml";
  const Case c = zhang_grid(file, n);
  const Case small = zhang_grid(file, m_small);
  std::printf("stiffx_bench_sweep: Zhang 2018 2RPU-2SPR, %d x %d grid (%zu poses), best of %d\n", n,
              n, c.sweeps[0].points.size(), repeats);
  std::printf("load average before: %s\n", loadavg().c_str());
  const bool beam_only = std::getenv("STIFFX_BENCH_BEAM_ONLY") != nullptr;
  const double analytic =
      beam_only ? 0.0
                : rate(c, only({ModelKind::analytic, ModelKind::paper_method}, 1, true), repeats);
  const double fresh = rate(c, only({ModelKind::beam}, 1, false), repeats);
  SweepRun serial, parallel;
  const double reuse = rate(c, only({ModelKind::beam}, 1, true), repeats, &serial);
  const double two = rate(c, only({ModelKind::beam}, 2, true), repeats, &parallel);
  bool identical = same_maps(serial, parallel, ModelKind::beam);
  std::printf("%-58s %12s\n", "stage", "poses/s");
  std::printf("%-58s %12.1f\n", "analytic (exact screw model + paper's method), 1 thread",
              analytic);
  std::printf("%-58s %12.1f\n", "beam FE, fresh analysis per pose, 1 thread", fresh);
  std::printf("%-58s %12.1f\n", "beam FE, symbolic analysis reused, 1 thread", reuse);
  std::printf("%-58s %12.1f\n", "beam FE, symbolic analysis reused, 2 threads", two);
  std::printf("ratio reuse / fresh (1 thread): %.3f\n", reuse / fresh);
  std::printf("ratio 2 threads / 1 thread (reuse): %.3f\n", two / reuse);
  std::printf("2-thread map equals 1-thread map bit for bit: %s\n", identical ? "yes" : "NO");
  if (!beam_only) identical = bench_condensed(c, small, *level) && identical;
  print_beam_breakdown(c);
  std::printf("load average after: %s\n", loadavg().c_str());
  return identical ? 0 : 1;
}
