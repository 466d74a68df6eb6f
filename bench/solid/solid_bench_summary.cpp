// Summarises bench/solid/run_bench.sh output (results.jsonl: per mesh one "single" and one "six"
// object) as Markdown tables with the fitted scaling exponents t ∝ n_dofs^a and
// memory ∝ n_dofs^b (least squares in log-log).
//   solid_bench_summary results.jsonl > summary.md
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace {

using json = nlohmann::json;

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

double num(const json& j, const char* a, const char* b) {
  if (!j.contains(a) || !j[a].contains(b)) return NAN;
  return j[a][b].get<double>();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: solid_bench_summary results.jsonl\n");
    return 2;
  }
  std::ifstream in(argv[1]);
  std::string line;
  std::vector<std::string> order;
  std::map<std::string, std::map<std::string, json>> by_mesh;  // mesh → mode → object
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    json j = json::parse(line);
    const std::string mesh = j["mesh"];
    if (!by_mesh.count(mesh)) order.push_back(mesh);
    by_mesh[mesh][j["mode"].get<std::string>()] = j;
  }
  std::printf(
      "stiffx 6×6 = read .msh + model + constraints + pattern + assembly + analyze + factorize + "
      "6-RHS solve (+ refinement); stiffx 1 LC = the same, one RHS, in its own process. "
      "ccx 6 steps = the 6×6 (ccx refactors per step); ccx 1 step = one load case.\n\n");
  std::printf(
      "| dofs | tet10 | pattern s | assembly s | asm el/s | analyze s | factor s | solve6 s | "
      "nnz(L) | GFLOP | GFLOP/s | stiffx 6×6 s | stiffx peak MiB | stiffx 1 LC s | 1 LC peak "
      "MiB | ccx 6 steps s | ratio 6×6 | ccx 1 step s | ratio 1 LC | ccx peak MiB | max rel "
      "diff |\n");
  std::printf(
      "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  std::vector<double> dofs, t6, t1, tf, mem, mem1, c6, c1, cmem, fl;
  for (const auto& mesh : order) {
    auto& m = by_mesh[mesh];
    if (!m.count("six")) continue;
    const json& r = m["six"];
    const json s1 = m.count("single") ? m["single"] : json::object();
    const double n = r["n_dofs"];
    const double ccx6 = num(r, "ccx_six", "wall");
    double ccx1 = num(r, "ccx_single", "wall");
    if (std::isnan(ccx1)) ccx1 = num(r, "ccx_steps", "wall");
    double cpeak = std::fmax(num(r, "ccx_six", "peak_mib_children"),
                             std::fmax(num(r, "ccx_single", "peak_mib_children"),
                                       num(r, "ccx_steps", "peak_mib_children")));
    double diff = std::fmax(
        num(r, "ccx_six", "max_rel_diff"),
        std::fmax(num(r, "ccx_single", "max_rel_diff"), num(r, "ccx_steps", "max_rel_diff")));
    const double total6 = num(r, "stiffx", "total"), total1 = num(s1, "stiffx", "total");
    std::printf(
        "| %.0f | %.0f | %.2f | %.2f | %.0f | %.2f | %.2f | %.2f | %.3g | %.0f | %.1f | %.2f | "
        "%.0f | %.2f | %.0f | %.1f | %.1f | %.1f | %.1f | %.0f | %.1e |\n",
        n, r["n_tets"].get<double>(), num(r, "stiffx", "pattern"), num(r, "stiffx", "assemble"),
        num(r, "stiffx", "elements_per_s"), num(r, "stiffx", "analyze"),
        num(r, "stiffx", "factorize"), num(r, "stiffx", "solve"), num(r, "stiffx", "nnz_L"),
        num(r, "stiffx", "factor_gflop"), num(r, "stiffx", "factor_gflops"), total6,
        num(r, "stiffx", "peak_mib"), total1, num(s1, "stiffx", "peak_mib"), ccx6, ccx6 / total6,
        ccx1, ccx1 / total1, cpeak, diff);
    dofs.push_back(n);
    t6.push_back(total6);
    t1.push_back(total1);
    tf.push_back(num(r, "stiffx", "factorize"));
    mem.push_back(num(r, "stiffx", "peak_mib"));
    mem1.push_back(num(s1, "stiffx", "peak_mib"));
    c6.push_back(ccx6);
    c1.push_back(ccx1);
    cmem.push_back(cpeak);
    fl.push_back(num(r, "stiffx", "factor_gflop"));
  }
  std::printf(
      "\nScaling exponents (least squares of log y on log n_dofs, every row with data):\n\n");
  std::printf(
      "- stiffx 6×6 end to end: %.2f; single load case: %.2f; factorization: %.2f; "
      "factor flops: %.2f\n",
      slope(dofs, t6), slope(dofs, t1), slope(dofs, tf), slope(dofs, fl));
  std::printf("- stiffx peak memory: 6×6 %.2f, single load case %.2f\n", slope(dofs, mem),
              slope(dofs, mem1));
  std::printf("- ccx 6 steps: %.2f; ccx 1 step: %.2f; ccx peak memory: %.2f\n", slope(dofs, c6),
              slope(dofs, c1), slope(dofs, cmem));
  return 0;
}
