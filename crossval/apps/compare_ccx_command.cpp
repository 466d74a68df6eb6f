#include "crossval/apps/compare_ccx_command.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/dof_names.hpp"
#include "core/errors.hpp"
#include "crossval/solid_export.hpp"
#include "fem/io/ccx.hpp"

namespace fs = std::filesystem;

namespace stiffx::crossval {
namespace {

// The sidecar of the deck: the ccx ids of the reference node and its companion, and stiffx's C.
struct Sidecar {
  std::string case_name, mesh;
  int reference_node = 0, rotation_node = 0;
  Mat6 C = Mat6::Zero();
};

Sidecar read_sidecar(const fs::path& path) {
  std::ifstream in(path);
  STIFFX_CHECK(in.good(), InputError,
               "cannot read '" << path.string()
                               << "': expected the sidecar stiffx writes beside model.inp "
                                  "(stiffx export CASE --format inp)");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(std::string("not JSON: ") + e.what(), path.string(), 0);
  }
  const auto field = [&](const char* key) -> const nlohmann::json& {
    if (!j.contains(key)) throw InputError(std::string("missing field '") + key + "'", path, 0);
    return j.at(key);
  };
  STIFFX_CHECK(field("format") == kCcxSidecarFormat, InputError,
               path.string() << ": format " << field("format").dump() << "; expected \""
                             << kCcxSidecarFormat << "\"");
  Sidecar s;
  try {
    s.case_name = field("case").get<std::string>();
    s.mesh = field("mesh").get<std::string>();
    s.reference_node = field("reference_node").get<int>();
    s.rotation_node = field("rotation_node").get<int>();
    const nlohmann::json& c = field("C");
    STIFFX_CHECK(c.is_array() && c.size() == 6, InputError,
                 path.string() << ": field 'C': expected 6 rows of 6 numbers");
    for (int i = 0; i < 6; ++i) {
      STIFFX_CHECK(c[i].is_array() && c[i].size() == 6, InputError,
                   path.string() << ": field 'C' row " << i + 1 << ": expected 6 numbers");
      for (int k = 0; k < 6; ++k) s.C(i, k) = c[i][k].get<double>();
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError(std::string("wrong type: ") + e.what(), path.string(), 0);
  }
  return s;
}

// |C_ccx − C| / sqrt(C_ii C_jj), entry by entry.
Mat6 scaled_deviation(const Mat6& ccx, const Mat6& C) {
  Mat6 d;
  for (int i = 0; i < 6; ++i)
    for (int k = 0; k < 6; ++k)
      d(i, k) = std::abs(ccx(i, k) - C(i, k)) / std::sqrt(C(i, i) * C(k, k));
  return d;
}

void print_table(const Sidecar& s, const Mat6& ccx, const Mat6& dev, double worst, double tol) {
  std::cout << "compare-ccx: case " << s.case_name << " (" << s.mesh << ")\n"
            << "C [SI: m/N, rad/(N*m)], base frame, about the reference point; deviation = "
               "|C_ccx - C_stiffx| / sqrt(C_ii C_jj)\n\n"
            << "| dof | C_ii stiffx | C_ii ccx | max deviation in row |\n|---|---|---|---|\n";
  for (int i = 0; i < 6; ++i) {
    std::ostringstream row;
    row << std::setprecision(7) << "| " << kDofNames[i] << " | " << s.C(i, i) << " | " << ccx(i, i)
        << " | " << std::setprecision(2) << dev.row(i).maxCoeff() << " |";
    std::cout << row.str() << "\n";
  }
  std::cout << "\nmax deviation " << std::setprecision(3) << worst << " (tolerance " << tol
            << "): " << (worst <= tol ? "PASS" : "FAIL") << "\n";
}

}  // namespace

CLI::App* add_compare_ccx_subcommand(CLI::App& app, CompareCcxCommand& cmd) {
  auto* sub = app.add_subcommand(
      "compare-ccx",
      "compare CalculiX's compliance on an exported deck with stiffx's (exit 1 if "
      "they differ by more than the tolerance)");
  sub->add_option("dir", cmd.dir, "folder with model.inp and model.stiffx.json")
      ->required()
      ->check(CLI::ExistingDirectory);
  sub->add_flag("--run", cmd.run, "run `ccx model` in the folder first");
  sub->add_option("--tolerance", cmd.tolerance, "largest |C_ccx - C| / sqrt(C_ii C_jj) that passes")
      ->check(CLI::PositiveNumber);
  return sub;
}

int run_compare_ccx(const std::string& dir, bool run, double tolerance) {
  try {
    const fs::path d(dir);
    const fs::path inp = d / "model.inp";
    STIFFX_CHECK(fs::is_regular_file(inp), InputError,
                 "no model.inp in '" << dir
                                     << "': expected a folder written by `stiffx export "
                                        "CASE --format inp` or a run's output folder");
    const Sidecar s = read_sidecar(d / "model.stiffx.json");
    std::string dat = (d / "model.dat").string();
    if (run) dat = fem::run_ccx(inp.string(), 1).dat_path;
    STIFFX_CHECK(fs::is_regular_file(dat), InputError,
                 "no model.dat in '" << dir
                                     << "': run `ccx model` in that folder first, or pass "
                                        "--run");
    const Mat6 ccx = fem::ccx_reference_compliance(s.reference_node, s.rotation_node,
                                                   fem::read_ccx_dat_displacements(dat));
    const Mat6 dev = scaled_deviation(ccx, s.C);
    const double worst = dev.maxCoeff();
    print_table(s, ccx, dev, worst, tolerance);
    return worst <= tolerance ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace stiffx::crossval
