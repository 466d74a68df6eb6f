// Summarises bench/solid/run_bench.sh output (results.jsonl) as a Markdown table with the fitted
// scaling exponents t ∝ n_dofs^a and memory ∝ n_dofs^b (least squares in log-log).
//   solid_bench_summary results.jsonl > summary.md
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace {

double slope(const std::vector<double>& x, const std::vector<double>& y) {
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!(x[i] > 0 && y[i] > 0)) continue;
    const double lx = std::log(x[i]), ly = std::log(y[i]);
    n += 1;
    sx += lx;
    sy += ly;
    sxx += lx * lx;
    sxy += lx * ly;
  }
  if (n < 2) return NAN;
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: solid_bench_summary results.jsonl\n");
    return 2;
  }
  std::ifstream in(argv[1]);
  std::string line;
  std::vector<nlohmann::json> rows;
  while (std::getline(in, line))
    if (!line.empty()) rows.push_back(nlohmann::json::parse(line));
  std::printf(
      "| dofs | tet10 | asm el/s (wall) | asm el/s (cpu) | analyze s | factor s | solve6 s | "
      "nnz(L) | GFLOP | GFLOP/s | stiffx peak MiB | stiffx 6×6 s | stiffx 1 LC s | ccx 6 steps "
      "s | ratio 6×6 | ccx 1 step s | ratio 1 LC | ccx peak MiB | max rel diff |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  std::vector<double> dofs, t6, t1, tf, mem, c6, c1, cmem, fl;
  for (const auto& r : rows) {
    const auto& s = r["stiffx"];
    const double n = r["n_dofs"];
    const double ccx6 = r.contains("ccx_six") ? r["ccx_six"]["wall"].get<double>() : NAN;
    double ccx1 = NAN, cpeak = NAN, diff = NAN;
    if (r.contains("ccx_single")) {
      ccx1 = r["ccx_single"]["wall"];
      cpeak = r["ccx_single"]["peak_mib_children"];
      diff = r["ccx_single"]["max_rel_diff"];
    } else if (r.contains("ccx_steps")) {
      ccx1 = r["ccx_steps"]["wall"];
      cpeak = r["ccx_steps"]["peak_mib_children"];
      diff = r["ccx_steps"]["max_rel_diff"];
    }
    if (r.contains("ccx_six")) {
      cpeak = std::fmax(cpeak, r["ccx_six"]["peak_mib_children"].get<double>());
      diff = std::fmax(diff, r["ccx_six"]["max_rel_diff"].get<double>());
    }
    const double ntet = r["n_tets"];
    std::printf(
        "| %.0f | %.0f | %.0f | %.0f | %.2f | %.2f | %.2f | %.3g | %.1f | %.1f | %.0f | "
        "%.2f | %.2f | %.1f | %.1f | %.1f | %.1f | %.0f | %.1e |\n",
        n, ntet, s["elements_per_s"].get<double>(),
        ntet / std::fmax(1e-9, s["triplet_cpu_seconds"].get<double>()), s["analyze"].get<double>(),
        s["factorize"].get<double>(), s["solve6"].get<double>(), s["nnz_L"].get<double>(),
        s["factor_gflop"].get<double>(), s["factor_gflops"].get<double>(),
        s["peak_mib"].get<double>(), s["total6"].get<double>(), s["total1"].get<double>(), ccx6,
        ccx6 / s["total6"].get<double>(), ccx1, ccx1 / s["total1"].get<double>(), cpeak, diff);
    dofs.push_back(n);
    t6.push_back(s["total6"]);
    t1.push_back(s["total1"]);
    tf.push_back(s["factorize"]);
    mem.push_back(s["peak_mib"]);
    c6.push_back(ccx6);
    c1.push_back(ccx1);
    cmem.push_back(cpeak);
    fl.push_back(s["factor_gflop"]);
  }
  std::printf("\nScaling exponents (least squares of log y on log n_dofs):\n\n");
  std::printf(
      "- stiffx 6×6 end to end: %.2f; single load case: %.2f; factorization: %.2f; "
      "factor flops: %.2f\n",
      slope(dofs, t6), slope(dofs, t1), slope(dofs, tf), slope(dofs, fl));
  std::printf("- stiffx peak memory: %.2f\n", slope(dofs, mem));
  std::printf("- ccx 6 steps: %.2f; ccx 1 step: %.2f; ccx peak memory: %.2f\n", slope(dofs, c6),
              slope(dofs, c1), slope(dofs, cmem));
  return 0;
}
