// stiffx — cross-validate the 6×6 platform stiffness of parallel manipulators.
//
//   stiffx                               run every case in cases/ into out/, print a summary
//   stiffx run CASE... [--out DIR] [--models analytic,beam,solid] [--mesh quick|default|fine]
//              [--convergence N] [--convergence-ratio R]
//   stiffx check CASE... [--mesh LEVEL] [--junit FILE] [--out DIR]   exit 1 if a check fails
//   stiffx export CASE --format vtu|inp|msh [--out DIR] [--mesh LEVEL]
//
// Exit status: 0 success, 1 a check failed or a case could not be run, 2 bad command line.
#include <unistd.h>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>

#include "core/errors.hpp"
#include "crossval/case.hpp"
#include "crossval/report.hpp"
#include "crossval/run.hpp"
#include "crossval/solid_export.hpp"
#include "crossval/vtk_output.hpp"

namespace fs = std::filesystem;
using namespace stiffx;
using namespace stiffx::crossval;

namespace {

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, sep))
    if (!item.empty()) out.push_back(item);
  return out;
}

std::vector<std::string> default_cases() {
  fs::path dir = "cases";
  if (!fs::is_directory(dir)) dir = fs::path(STIFFX_SOURCE_DIR) / "cases";
  std::vector<std::string> out;
  if (fs::is_directory(dir))
    for (const auto& e : fs::directory_iterator(dir))
      if (e.path().extension() == ".yaml") out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

struct Outcome {
  std::string file;
  std::string name;
  std::unique_ptr<Case> c;
  std::unique_ptr<CaseRun> run;
  std::string error;
  std::string out_dir;
  double seconds = 0;
};

Outcome run_one(const std::string& file, const RunOptions& base, int idx, int n, bool write,
                const std::string& out_dir) {
  Outcome o;
  o.file = file;
  o.name = fs::path(file).stem().string();
  const auto t0 = std::chrono::steady_clock::now();
  try {
    o.c = std::make_unique<Case>(load_case(file));
    o.name = o.c->name;
    RunOptions opt = base;
    const std::string tag = "[" + std::to_string(idx) + "/" + std::to_string(n) + "] " + o.name;
    opt.progress = [tag](const std::string& s) { std::cerr << tag << ": " << s << "\n"; };
    o.run = std::make_unique<CaseRun>(run_case(*o.c, opt));
    if (write) {
      std::cerr << tag << ": writing outputs\n";
      o.out_dir = write_case_outputs(*o.run, out_dir);
    }
  } catch (const stiffx::Error& e) {
    o.error = e.what();
    o.run.reset();
  } catch (const std::exception& e) {
    o.error = std::string("internal error: ") + e.what();
    o.run.reset();
  }
  o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!o.error.empty()) std::cerr << "error: " << o.error << "\n";
  return o;
}

void print_summary(const std::vector<Outcome>& outs) {
  std::cout << std::left << std::setw(34) << "case" << std::setw(10) << "analytic" << std::setw(10)
            << "beam" << std::setw(10) << "solid" << std::setw(9) << "checks" << std::setw(9)
            << "seconds"
            << "report\n";
  for (const auto& o : outs) {
    std::cout << std::left << std::setw(34) << o.name;
    if (!o.run) {
      std::cout << "ERROR: " << o.error << "\n";
      continue;
    }
    for (const char* m : {"analytic", "beam", "solid"})
      std::cout << std::setw(10) << (o.run->models.at(m).available ? "ok" : "-");
    int pass = 0;
    for (const auto& r : o.run->checks) pass += r.passed ? 1 : 0;
    std::cout << std::setw(9) << (std::to_string(pass) + "/" + std::to_string(o.run->checks.size()))
              << std::setw(9) << fmt(o.seconds, 3)
              << (o.out_dir.empty() ? "" : o.out_dir + "/report.html") << "\n";
  }
  // The headline comparison per case: the paper table rows, beam vs paper FEA.
  for (const auto& o : outs) {
    if (!o.run || o.c->paper.empty()) continue;
    std::cout << "\n" << o.name << " (" << o.run->placement.pose_name << ")\n";
    std::cout << "  " << std::left << std::setw(10) << "quantity" << std::right << std::setw(12)
              << "paper anal." << std::setw(12) << "paper FEA" << std::setw(12) << "stx anal."
              << std::setw(9) << "Δ p.an." << std::setw(12) << "stx beam" << std::setw(9)
              << "Δ p.FEA" << std::setw(12) << "stx solid" << std::setw(9) << "Δ p.FEA"
              << std::setw(9) << "Δ beam"
              << "  unit\n";
    for (const auto& pv : o.c->paper) {
      const Quantity q = parse_quantity(pv.quantity);
      auto val = [&](const char* m) {
        const auto& mr = o.run->models.at(m);
        return mr.available ? evaluate(q, mr, o.run->load) : NAN;
      };
      auto dev = [](double v, const std::optional<double>& r) {
        if (!r || !std::isfinite(v) || std::abs(*r) < 1e-300) return std::string("-");
        std::ostringstream os;
        os << std::showpos << std::fixed << std::setprecision(1) << 100 * (v - *r) / std::abs(*r)
           << "%";
        return os.str();
      };
      const double a = val("analytic"), b = val("beam"), so = val("solid");
      std::cout << "  " << std::left << std::setw(10) << pv.name << std::right << std::setw(12)
                << (pv.analytic ? fmt(*pv.analytic) : "-") << std::setw(12)
                << (pv.fea ? fmt(*pv.fea) : "-") << std::setw(12) << fmt(a) << std::setw(9)
                << dev(a, pv.analytic) << std::setw(12) << fmt(b) << std::setw(9) << dev(b, pv.fea)
                << std::setw(12) << fmt(so) << std::setw(9) << dev(so, pv.fea) << std::setw(9)
                << dev(so, std::isfinite(b) ? std::optional<double>(b) : std::nullopt) << "  "
                << unit_of(q) << "\n";
    }
  }
}

/// Gu 2020's comparison: type I against type II by the beam and solid FE at the same pose and
/// unit wrench,
/// against the paper's analytic conclusion ("type I deforms less in every direction except y,
/// where they are close"). Printed and written to <out>/gu2020_type1_vs_type2.md.
void gu2020_comparison(const std::vector<Outcome>& outs, const std::string& out_dir) {
  const Outcome *a = nullptr, *b = nullptr;
  for (const auto& o : outs) {
    if (!o.run) continue;
    if (o.name.rfind("gu2020_type1", 0) == 0) a = &o;
    if (o.name.rfind("gu2020_type2", 0) == 0) b = &o;
  }
  if (!a || !b) return;
  std::ostringstream os;
  os << "# Gu 2020: type I 4-(2PRR) against type II 4-(2RPR)\n\n"
     << "Deflection of P under the unit wrench [1 1 1 1 1 1] (N, N*m) at the pose of " << a->name
     << " / " << b->name << " (" << a->run->placement.pose_name
     << "). Paper conclusion: type I deforms less in every direction except y, where they are "
        "close.\n\n"
     << "| dof | model | type I | type II | I/II | paper's claim | agrees "
        "|\n|---|---|---:|---:|---:|---|---|\n";
  const char* dof[6] = {"x", "y", "z", "θx", "θy", "θz"};
  for (const char* m : {"analytic", "beam", "solid"}) {
    const auto& ma = a->run->models.at(m);
    const auto& mb = b->run->models.at(m);
    if (!ma.available || !mb.available) continue;
    const Twist da = ma.C * a->run->load, db = mb.C * b->run->load;
    for (int i = 0; i < 6; ++i) {
      const double r = std::abs(da[i]) / std::abs(db[i]);
      const bool close = r > 0.8 && r < 1.25;
      const std::string claim = i == 1 ? "close (ratio 0.8-1.25)" : "type I smaller";
      const bool ok = i == 1 ? close : r < 1;
      os << "| " << dof[i] << " | " << m << " | " << fmt(da[i]) << " | " << fmt(db[i]) << " | "
         << fmt(r, 3) << " | " << claim << " | " << (ok ? "yes" : "NO") << " |\n";
    }
  }
  const std::string text = os.str();
  std::cout << "\n" << text;
  try {
    fs::create_directories(out_dir);
    write_file_atomic((fs::path(out_dir) / "gu2020_type1_vs_type2.md").string(), text);
  } catch (const stiffx::Error& e) {
    std::cerr << "error: " << e.what() << "\n";
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "stiffx: analytic vs beam FE vs solid FE platform stiffness of parallel manipulators"};
  app.require_subcommand(0, 1);
  std::vector<std::string> run_cases, check_cases;
  std::string out_dir = "out", models = "analytic,beam,solid", mesh = "default";
  std::string check_mesh = "quick", junit, check_out;
  auto* run = app.add_subcommand("run", "build and solve cases, write reports");
  run->add_option("cases", run_cases, "case files (.yaml)")->required()->check(CLI::ExistingFile);
  run->add_option("--out", out_dir, "output directory (one folder per case)");
  run->add_option("--models", models, "comma-separated subset of analytic,beam,solid");
  run->add_option("--mesh", mesh, "mesh level")->check(CLI::IsMember({"quick", "default", "fine"}));
  int convergence_levels = 3;
  run->add_option("--convergence", convergence_levels,
                  "solid mesh convergence levels (0 = none, else >= 3; the finest is --mesh)")
      ->check(CLI::Range(0, 6));
  double convergence_ratio = RunOptions{}.convergence_ratio;
  run->add_option("--convergence-ratio", convergence_ratio,
                  "ratio of the target element sizes of successive convergence levels")
      ->check(CLI::Range(1.05, 3.0));
  auto* check = app.add_subcommand("check", "evaluate the checks of cases; exit 1 on failure");
  check->add_option("cases", check_cases, "case files (.yaml)")
      ->required()
      ->check(CLI::ExistingFile);
  check->add_option("--mesh", check_mesh, "mesh level")
      ->check(CLI::IsMember({"quick", "default", "fine"}));
  check->add_option("--junit", junit, "write JUnit XML to this file");
  check->add_option("--out", check_out, "also write the reports to this directory");
  std::string export_case, format, export_out = "out", export_mesh = "default";
  auto* exp = app.add_subcommand("export", "export a case's FE model");
  exp->add_option("case", export_case, "case file (.yaml)")->required()->check(CLI::ExistingFile);
  exp->add_option("--format", format, "vtu | inp | msh")
      ->required()
      ->check(CLI::IsMember({"vtu", "inp", "msh"}));
  exp->add_option("--out", export_out, "output directory (writes <out>/<case>_export/)");
  exp->add_option("--mesh", export_mesh, "solid mesh level")
      ->check(CLI::IsMember({"quick", "default", "fine"}));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  }

  if (*check) {
    RunOptions opt;
    opt.mesh_level = check_mesh;
    // A gate: no convergence study and no RBE3 re-solve (reports written with --out say so).
    opt.convergence_levels = 0;
    opt.coupling_attribution = false;
    opt.keep_solid_model = !check_out.empty();
    std::vector<Outcome> outs;
    int i = 0;
    for (const auto& f : check_cases)
      outs.push_back(run_one(f, opt, ++i, static_cast<int>(check_cases.size()), !check_out.empty(),
                             check_out));
    bool ok = true;
    std::vector<CaseOutcome> co;
    for (const auto& o : outs) {
      co.push_back({o.name, o.file, o.run.get(), o.error, o.seconds});
      if (!o.run) {
        ok = false;
        continue;
      }
      for (const auto& r : o.run->checks) {
        std::cout << (r.passed ? "PASS " : "FAIL ") << o.name << " " << r.spec->name;
        if (r.evaluated)
          std::cout << ": " << r.spec->model << " " << r.spec->quantity << " = " << fmt(r.value, 6)
                    << " vs " << fmt(r.reference, 6) << ", deviation " << fmt(100 * r.deviation, 3)
                    << "% (tolerance " << fmt(100 * r.spec->tolerance, 3) << "%)";
        else
          std::cout << ": " << r.message;
        std::cout << "\n";
        ok = ok && r.passed;
      }
    }
    if (!junit.empty()) {
      try {
        write_file_atomic(junit, junit_xml(co));
      } catch (const stiffx::Error& e) {
        std::cerr << "error: " << e.what() << "\n";
        return 1;
      }
    }
    return ok ? 0 : 1;
  }

  if (*exp) {
    fs::path tmp;
    try {
      const Case c = load_case(export_case);
      RunOptions opt;
      opt.models = format == "vtu" ? std::vector<std::string>{"beam", "solid"}
                                   : std::vector<std::string>{"solid"};
      opt.mesh_level = export_mesh;
      opt.attribution = false;
      opt.progress = [&](const std::string& st) { std::cerr << c.name << ": " << st << "\n"; };
      const CaseRun r = run_case(c, opt);
      const auto& solid = r.models.at("solid");
      if (format != "vtu" && !solid.available)
        throw stiffx::Error("--format " + format +
                            " exports the solid model, which failed: " + solid.status);
      const fs::path dir = fs::path(export_out) / (c.name + "_export");
      tmp = fs::path(export_out) / ("." + c.name + "_export.tmp." + std::to_string(::getpid()));
      fs::remove_all(tmp);
      fs::create_directories(tmp);
      int n = 0;
      if (format == "vtu") {
        n = write_vtk_outputs(r, tmp.string());
      } else if (format == "inp") {
        write_solid_ccx_deck(*r.solid_model, (tmp / "model.inp").string(),
                             "stiffx solid model of " + c.name + ", six unit wrenches");
        n = 1;
      } else {
        std::vector<std::string> limbs;
        for (const auto& l : c.limbs) limbs.push_back(l.name);
        write_solid_msh(*r.solid_model, limbs, (tmp / "model.msh").string());
        n = 1;
      }
      // Swap the finished directory into place; the old one goes only after that succeeded.
      const fs::path old =
          fs::path(export_out) / ("." + c.name + "_export.old." + std::to_string(::getpid()));
      if (fs::exists(dir)) fs::rename(dir, old);
      fs::rename(tmp, dir);
      fs::remove_all(old);
      std::cout << "wrote " << n << " file" << (n == 1 ? "" : "s") << " (" << format << ") to "
                << dir.string() << "\n";
      return 0;
    } catch (const std::exception& e) {
      std::error_code ec;
      if (!tmp.empty()) fs::remove_all(tmp, ec);
      std::cerr << "error: " << e.what() << "\n";
      return 1;
    }
  }

  // `stiffx run ...` or `stiffx` alone (every case into out/).
  RunOptions opt;
  opt.models = split(models, ',');
  for (const auto& m : opt.models)
    if (m != "analytic" && m != "beam" && m != "solid") {
      std::cerr << "error: --models: unknown model '" << m
                << "' (expected analytic, beam, solid)\n";
      return 2;
    }
  opt.mesh_level = mesh;
  if (convergence_levels == 1 || convergence_levels == 2) {
    std::cerr << "error: --convergence: need 0 or at least 3 levels, got " << convergence_levels
              << "\n";
    return 2;
  }
  opt.convergence_levels = convergence_levels;
  opt.convergence_ratio = convergence_ratio;
  std::vector<std::string> files = *run ? run_cases : default_cases();
  if (files.empty()) {
    std::cerr << "error: no case files found in cases/\n";
    return 1;
  }
  std::vector<Outcome> outs;
  int i = 0;
  bool ok = true;
  for (const auto& f : files) {
    outs.push_back(run_one(f, opt, ++i, static_cast<int>(files.size()), true, out_dir));
    ok = ok && outs.back().run != nullptr;
  }
  print_summary(outs);
  gu2020_comparison(outs, out_dir);
  return ok ? 0 : 1;
}
