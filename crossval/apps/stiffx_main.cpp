// stiffx — cross-validate the 6×6 platform stiffness of parallel manipulators.
//
//   stiffx                               run every case in ./cases/ into out/, print a summary
//                                        (outside a folder with cases/: the help, exit 2)
//   stiffx all [--out DIR]               the same over the source tree's cases/, from anywhere
//   stiffx run CASE... [--out DIR] [--models analytic,beam,solid] [--mesh quick|default|fine]
//              [--convergence N] [--convergence-ratio R]
//   stiffx check CASE... [--mesh LEVEL] [--junit FILE] [--out DIR]   exit 1 if a check fails
//   stiffx export CASE --format vtu[,inp][,msh] [--out DIR] [--mesh LEVEL]   (export_command)
//   stiffx sweep CASE [--models ...] [--out DIR] [--shard i/N] [--max-memory GB] [--max-output GB]
//                                        stiffness maps (sweep_command)
//   stiffx sweep --merge PARTS... [--out DIR]
//   stiffx compare-ccx DIR [--run] [--tolerance T]   ccx's C on an exported deck against stiffx's
//   stiffx --version                     version and commit (cli_help)
//
// Every option and output path is checked before any computation (apps/cli_checks).
// Exit status: 0 success, 1 a check failed or a case could not be run, 2 bad command line.
// The CLI is the only place that prints (docs/architecture.md, "crossval layers": app).
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "core/errors.hpp"
#include "crossval/apps/cli_checks.hpp"
#include "crossval/apps/cli_help.hpp"
#include "crossval/apps/compare_ccx_command.hpp"
#include "crossval/apps/export_command.hpp"
#include "crossval/apps/paper_table.hpp"
#include "crossval/apps/run_summary.hpp"
#include "crossval/apps/sweep_command.hpp"
#include "crossval/case.hpp"
#include "crossval/output/case_outputs.hpp"
#include "crossval/output/check_text.hpp"
#include "crossval/output/comparison_report.hpp"
#include "crossval/output/format.hpp"
#include "crossval/output/junit.hpp"
#include "crossval/output/output_dir.hpp"
#include "crossval/run.hpp"
#include "crossval/stages/compare_cases.hpp"

namespace fs = std::filesystem;
using namespace stiffx;
using namespace stiffx::crossval;

namespace {

/// The main job's cases: ./cases/*.yaml, or with `all` the source tree's cases/ (compiled in).
std::vector<std::string> default_cases(bool source_tree) {
  const fs::path dir = source_tree ? fs::path(STIFFX_SOURCE_DIR) / "cases" : fs::path("cases");
  std::vector<std::string> out;
  if (fs::is_directory(dir))
    for (const auto& e : fs::directory_iterator(dir))
      if (e.path().extension() == ".yaml") out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

/// Every requested model that failed (CHOLMOD out of memory, a mesher error, a failed
/// self-check) at a pose or variant of `run`, as "<model> at <where>: <status>"; and the modal
/// analysis of a model that was built but whose modes failed (`--modes 500` ended
/// with "not available" and exit 0). A model that was not requested or does not
/// apply (ModelStatus) is not a failure.
std::vector<std::string> model_failures(const CaseRun& run, const std::string& where = "") {
  std::vector<std::string> out;
  for (const auto& p : run.poses)
    for (ModelKind m : kModelKinds) {
      const ModelResult& r = p.model(m);
      const std::string at = " at pose '" + p.placement.pose_name + "'" + where + ": ";
      if (r.status.state() == ModelStatus::State::failed)
        out.push_back(std::string(to_string(m)) + " model" + at + r.status.text());
      if (r.available() && p.modal && !p.modal->model(m).available &&
          (m == ModelKind::analytic || m == ModelKind::beam || m == ModelKind::solid))
        out.push_back(std::string(to_string(m)) + " modes" + at + p.modal->model(m).status);
    }
  for (const auto& v : run.variants)
    for (const auto& f : model_failures(*v.run, " of variant '" + v.spec->name + "'"))
      out.push_back(f);
  return out;
}

Outcome run_one(const std::string& file, const RunOptions& base, int idx, int n,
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
    // A failed model fails the case: its outputs are not written (the previous ones stay).
    const auto failures = model_failures(*o.run);
    if (!failures.empty()) {
      std::string msg = "case '" + o.name + "': " + std::to_string(failures.size()) +
                        " model(s) failed, outputs not written:";
      for (const auto& f : failures) msg += "\n  " + f;
      throw stiffx::Error(msg);
    }
    if (!out_dir.empty()) {
      std::cerr << tag << ": writing outputs\n";
      o.out_dir = write_case_outputs(*o.run, out_dir);
    }
  } catch (const stiffx::Error& e) {
    // A mechanism, pose or joint refusal names limbs and joints: with their case-file lines.
    o.error = o.c ? with_places(*o.c, e.what()) : e.what();
    o.run.reset();
  } catch (const std::exception& e) {
    o.error = std::string("internal error: ") + e.what();
    o.run.reset();
  }
  o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!o.error.empty()) std::cerr << "error: " << o.error << "\n";
  return o;
}

std::vector<Outcome> run_all(const std::vector<std::string>& files, const RunOptions& opt,
                             const std::string& out_dir) {
  std::vector<Outcome> outs;
  int i = 0;
  for (const auto& f : files)
    outs.push_back(run_one(f, opt, ++i, static_cast<int>(files.size()), out_dir));
  return outs;
}

int cmd_check(const std::vector<std::string>& files, MeshLevel mesh, const std::string& junit,
              const std::string& out, bool allow_no_checks, double max_solid_memory) {
  RunOptions opt;
  opt.max_solid_memory_bytes = max_solid_memory;
  opt.mesh_level = mesh;
  // A gate: no convergence study and no RBE3 re-solve (reports written with --out say so).
  opt.convergence_levels = 0;
  opt.coupling_attribution = false;
  opt.modes = 0;  // the gate checks statics; modal runs under `stiffx run` and its own tests
  opt.keep_solid_model = !out.empty();
  const std::vector<Outcome> outs = run_all(files, opt, out);
  bool ok = true;
  std::vector<CaseOutcome> co;
  CheckTally tally;
  std::size_t n_checks = 0;
  for (const auto& o : outs)
    if (o.run) n_checks += o.run->all_checks().size();
  for (const auto& o : outs) {
    co.push_back({o.name, o.file, o.run.get(), o.error, o.seconds});
    if (!o.run) {
      ok = false;
      continue;
    }
    for (const LabelledCheck& l : o.run->labelled_checks()) {
      const CheckResult& r = *l.result;
      tally.add(r.skipped, r.passed, r.spec->expected_deviation);
      std::cout << (r.skipped                    ? "SKIP "
                    : !r.passed                  ? "FAIL "
                    : r.spec->expected_deviation ? "KNOWN "
                                                 : "PASS ")
                << o.name << " " << r.spec->name;
      std::cout << l.where;
      if (r.evaluated)
        std::cout << ": " << to_string(r.spec->model) << " " << r.spec->quantity << " = "
                  << fmt(r.value, 6) << " vs " << fmt(r.reference, 6) << ", deviation "
                  << check_deviation(r) << " (" << check_criterion(*r.spec) << ")"
                  << (r.passed ? "" : " — " + check_verdict(r));
      else
        std::cout << ": " << r.message;
      std::cout << "\n";
      ok = ok && !r.failed();
    }
  }
  std::cout << tally.line() << "\n";
  if (!junit.empty()) {
    try {
      write_file_atomic(junit, junit_xml(co));
    } catch (const stiffx::Error& e) {
      std::cerr << "error: " << e.what() << "\n";
      return 1;
    }
  }
  if (ok && n_checks == 0 && !allow_no_checks) {
    // A gate that checks nothing must not pass silently (a case whose checks were deleted).
    std::cerr << "error: no checks were evaluated (the case files define none); pass "
                 "--allow-no-checks to accept that\n";
    return 1;
  }
  return ok ? 0 : 1;
}

int cmd_run(const std::vector<std::string>& files, const RunOptions& opt, const std::string& out) {
  if (files.empty()) {
    std::cerr << "error: no case files found in cases/\n";
    return 1;
  }
  const std::vector<Outcome> outs = run_all(files, opt, out);
  bool ok = true;
  for (const auto& o : outs) ok = ok && o.run != nullptr;
  print_status_table(outs);
  print_paper_tables(outs);
  ok = write_comparisons(outs, out) && ok;
  return ok ? 0 : 1;
}

}  // namespace

namespace {

/// Every option of the command line, by subcommand.
struct CliArgs {
  std::vector<std::string> run_cases, check_cases;
  std::string out_dir = "out", models = "analytic,beam,solid,paper_method,paper_matrix",
              mesh = "default";
  int convergence_levels = 3;
  double convergence_ratio = RunOptions{}.convergence_ratio;
  int modes = -1;
  std::string check_mesh = "quick", junit, check_out;
  bool allow_no_checks = false;
  double max_memory_gb = 0;  ///< the solid model's estimated memory ceiling (0 = physical)
  std::string export_case, export_out = "out", export_mesh = "default";
  std::vector<std::string> formats;
  bool export_frd = false;
  SweepCommand sweep;
};

const std::vector<std::string> kLevels{"quick", "default", "fine"};

CLI::App* add_run_subcommand(CLI::App& app, CliArgs& a) {
  auto* run = app.add_subcommand("run", "build and solve cases, write reports");
  run->add_option("cases", a.run_cases, "case files (.yaml)")->required()->check(CLI::ExistingFile);
  run->add_option("--out", a.out_dir, "output directory (one folder per case)");
  std::string all_models;  // every model kind, from the one list (crossval/model_kind.hpp)
  for (ModelKind k : kModelKinds)
    all_models += (all_models.empty() ? "" : ",") + std::string(to_string(k));
  run->add_option("--models", a.models, "comma-separated subset of " + all_models);
  run->add_option("--mesh", a.mesh, "mesh level")->check(CLI::IsMember(kLevels));
  run->add_option("--convergence", a.convergence_levels,
                  "solid mesh convergence levels (0 = none, else >= 3; the finest is --mesh)")
      ->check(CLI::Range(0, 6));
  run->add_option("--convergence-ratio", a.convergence_ratio,
                  "ratio of the target element sizes of successive convergence levels")
      ->check(CLI::Range(1.05, 3.0));
  run->add_option("--modes", a.modes,
                  "natural modes per FE model (0 = none; at most " + std::to_string(kMaxModes) +
                      ") (default: the case's modal.modes)")
      ->check(CLI::NonNegativeNumber);
  return run;
}

CLI::App* add_check_subcommand(CLI::App& app, CliArgs& a) {
  auto* check = app.add_subcommand("check", "evaluate the checks of cases; exit 1 on failure");
  check->add_option("cases", a.check_cases, "case files (.yaml)")
      ->required()
      ->check(CLI::ExistingFile);
  check->add_option("--mesh", a.check_mesh, "mesh level")->check(CLI::IsMember(kLevels));
  check->add_option("--junit", a.junit, "write JUnit XML to this file");
  check->add_option("--out", a.check_out, "also write the reports to this directory");
  check->add_flag("--allow-no-checks", a.allow_no_checks,
                  "exit 0 when the cases define no checks (by default that is an error)");
  return check;
}

CLI::App* add_export_subcommand(CLI::App& app, CliArgs& a) {
  auto* exp = app.add_subcommand("export", "export a case's FE model");
  exp->add_option("case", a.export_case, "case file (.yaml)")->required()->check(CLI::ExistingFile);
  exp->add_option("--format", a.formats,
                  "vtu | inp | msh, or several separated by commas (vtu,inp,msh); the files of a "
                  "format not asked are kept from the previous export")
      ->required()
      ->delimiter(',')
      ->check(CLI::IsMember(kExportFormats));
  exp->add_option("--out", a.export_out, "output directory (writes <out>/<case>_export/)");
  exp->add_option("--mesh", a.export_mesh, "solid mesh level")->check(CLI::IsMember(kLevels));
  exp->add_flag("--frd", a.export_frd,
                "the deck also writes each step's displacements and stresses to model.frd "
                "(*NODE FILE, *EL FILE)");
  return exp;
}

/// Checks the output directory and the cases' output folders before anything runs (sweeping
/// what interrupted runs left there). \return an exit status on a bad command line.
std::optional<int> prepare_outputs(const std::string& out, const std::vector<std::string>& cases) {
  if (const auto err = prepare_out_dir(out)) {
    std::cerr << "error: --out: " << *err << "\n";
    return 2;
  }
  if (const auto err = check_case_files(cases, out)) {
    std::cerr << "error: " << *err << "\n";
    return 2;
  }
  return std::nullopt;
}

/// The run options of `stiffx run` and of the main job. \return an error message, if any.
std::optional<std::string> run_options_of(const CliArgs& a, double max_memory, RunOptions& opt) {
  if (const auto err = parse_model_list(a.models, all_models(), "stiffx run", opt.models))
    return "--models: " + *err;
  opt.mesh_level = *parse_mesh_level(a.mesh);
  if (a.convergence_levels == 1 || a.convergence_levels == 2)
    return "--convergence: need 0 or at least 3 levels, got " +
           std::to_string(a.convergence_levels);
  opt.convergence_levels = a.convergence_levels;
  if (!std::isfinite(a.convergence_ratio))  // CLI::Range lets NaN through (NaN < x is false)
    return "--convergence-ratio: expected a number in [1.05, 3], found nan";
  opt.convergence_ratio = a.convergence_ratio;
  opt.max_solid_memory_bytes = max_memory;
  if (a.modes > kMaxModes) return "--modes: " + modes_bound_message(a.modes);
  opt.modes = a.modes;
  return std::nullopt;
}

/// `stiffx run ...` or `stiffx` alone (the main job: every case into out/, then every case's
/// sweeps, modest grids, docs/case-format.md). Everything is checked before the first case runs.
int run_or_main_job(const CliArgs& a, bool run, bool all, double max_memory) {
  const std::vector<std::string> cases = run ? a.run_cases : default_cases(all);
  RunOptions opt;
  if (const auto err = run_options_of(a, max_memory, opt)) {
    std::cerr << "error: " << *err << "\n";
    return 2;
  }
  if (const auto rc = prepare_outputs(a.out_dir, cases)) return *rc;
  if (run) return cmd_run(cases, opt, a.out_dir);
  // The main job's sweeps are checked with the cases, before the first case runs.
  if (const auto rc = check_case_sweeps(cases, a.out_dir, max_memory)) return *rc;
  const int rc = cmd_run(cases, opt, a.out_dir);
  return std::max(rc, run_case_sweeps(cases, a.out_dir, max_memory));
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "stiffx: analytic vs beam FE vs solid FE platform stiffness of parallel manipulators"};
  app.require_subcommand(0, 1);
  CliArgs a;
  auto* run = add_run_subcommand(app, a);
  auto* check = add_check_subcommand(app, a);
  auto* exp = add_export_subcommand(app, a);
  auto* sweep = add_sweep_subcommand(app, a.sweep);
  auto* all = app.add_subcommand(
      "all", "the main job over the built-in cases (" STIFFX_SOURCE_DIR
             "/cases) from any folder: every case, then their sweeps, into --out");
  all->add_option("--out", a.out_dir, "output directory (one folder per case)");
  CompareCcxCommand compare_ccx;
  auto* cmp = add_compare_ccx_subcommand(app, compare_ccx);
  for (auto* sub : {run, check, exp})
    sub->add_option("--max-memory", a.max_memory_gb,
                    "refuse a solid model whose estimated memory exceeds this many GB "
                    "(default: 80 % of the machine's physical memory)");
  app.set_version_flag("--version", version_text(), "print the version and commit, then exit");
  show_defaults(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  }

  install_output_signal_cleanup();
  if (*sweep) return run_sweep_command(a.sweep);
  if (*cmp) return run_compare_ccx(compare_ccx.dir, compare_ccx.run, compare_ccx.tolerance);
  double max_memory = 0;
  if (const auto err = max_memory_bytes(a.max_memory_gb, max_memory)) {
    std::cerr << "error: --max-memory: " << *err << "\n";
    return 2;
  }
  if (*check) {
    if (const auto err = check_output_file(a.junit)) {
      std::cerr << "error: --junit: " << *err << "\n";
      return 2;
    }
    if (const auto rc = prepare_outputs(a.check_out, a.check_cases)) return *rc;
    return cmd_check(a.check_cases, *parse_mesh_level(a.check_mesh), a.junit, a.check_out,
                     a.allow_no_checks, max_memory);
  }
  if (*exp) {
    if (const auto err = prepare_out_dir(a.export_out)) {
      std::cerr << "error: --out: " << *err << "\n";
      return 2;
    }
    for (std::size_t i = 0; i < a.formats.size(); ++i)
      if (std::find(a.formats.begin(), a.formats.begin() + i, a.formats[i]) !=
          a.formats.begin() + i) {
        std::cerr << "error: --format: '" << a.formats[i]
                  << "' is given twice; expected distinct formats among vtu, inp, msh\n";
        return 2;
      }
    return run_export(a.export_case, a.formats, *parse_mesh_level(a.export_mesh), a.export_out,
                      max_memory, a.export_frd);
  }
  // `stiffx` alone is the main job only where ./cases/ is (the repository, as scripts/run.sh
  // runs it): elsewhere it would write ./out from cases the user never named.
  if (!*run && !*all && !fs::is_directory("cases")) {
    std::cerr << app.help() << "\nerror: no cases/ folder here: give `stiffx run CASE...`, run "
              << "`stiffx` in the repository, or `stiffx all` for the built-in cases ("
              << STIFFX_SOURCE_DIR << "/cases)\n";
    return 2;
  }
  return run_or_main_job(a, static_cast<bool>(*run), static_cast<bool>(*all), max_memory);
}
