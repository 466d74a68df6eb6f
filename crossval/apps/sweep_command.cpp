#include "crossval/apps/sweep_command.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "core/errors.hpp"
#include "crossval/apps/cli_checks.hpp"
#include "crossval/apps/sweep_limits.hpp"
#include "crossval/apps/sweep_slurm.hpp"
#include "crossval/case.hpp"
#include "crossval/output/check_text.hpp"
#include "crossval/output/format.hpp"
#include "crossval/output/sweep_outputs.hpp"
#include "crossval/stages/sweep.hpp"
#include "crossval/stages/sweep_profile_checks.hpp"
#include "crossval/sweep_part.hpp"

namespace fs = std::filesystem;

namespace stiffx::crossval {

namespace {

// "i/N" → (i, N); false when malformed.
bool parse_shard(const std::string& s, int& i, int& n) {
  const auto slash = s.find('/');
  if (slash == std::string::npos) return false;
  try {
    std::size_t a = 0, b = 0;
    i = std::stoi(s.substr(0, slash), &a);
    n = std::stoi(s.substr(slash + 1), &b);
    return a == slash && b == s.size() - slash - 1 && n >= 1 && i >= 0 && i < n;
  } catch (const std::exception&) {
    return false;
  }
}

// A progress line with the rate and an ETA, on a terminal only, at most 10 times a second.
std::function<void(int, int)> progress_line(const std::string& tag) {
  if (!isatty(fileno(stderr))) return {};
  const auto t0 = std::chrono::steady_clock::now();
  auto last = std::make_shared<double>(-1);
  return [=](int done, int total) {
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (done < total && t - *last < 0.1) return;
    *last = t;
    const double rate = t > 0 ? done / t : 0;
    const double eta = rate > 0 ? (total - done) / rate : 0;
    std::fprintf(stderr, "\r%s: %d/%d points (%.0f%%), %.0f points/s, ETA %.0f s   ", tag.c_str(),
                 done, total, 100.0 * done / total, rate, eta);
    if (done == total) std::fprintf(stderr, "\n");
    std::fflush(stderr);
  };
}

// The other cases' sweeps that r's checks compare with, run with the same options (kept alive in
// `cases` and `runs`), then r's checks re-evaluated with them.
void run_other_sweeps(SweepRun& r, const SweepOptions& opt,
                      std::vector<std::unique_ptr<Case>>& cases,
                      std::vector<std::unique_ptr<SweepRun>>& runs) {
  std::vector<const SweepRun*> others;
  for (const SweepCheckSpec& k : r.spec->checks) {
    if (k.kind != SweepCheckSpec::Kind::less_than_other) continue;
    // Several checks may compare with the same sweep of the same case: run it once.
    const SweepRun* done = nullptr;
    for (const auto& run : runs)
      if (run->spec->name == k.other_sweep && run->c->file == k.other_file) done = run.get();
    if (done) {
      if (std::find(others.begin(), others.end(), done) == others.end()) others.push_back(done);
      continue;
    }
    cases.push_back(std::make_unique<Case>(load_case(k.other_file)));
    const Case& oc = *cases.back();
    const SweepSpec* os = nullptr;
    for (const auto& s : oc.sweeps)
      if (s.name == k.other_sweep) os = &s;
    if (!os)
      throw InputError("check '" + k.name + "': the case has no sweep '" + k.other_sweep + "'",
                       k.other_file, 0, "sweep");
    SweepOptions o = opt;
    o.shard = 0;
    o.n_shards = 1;
    o.progress = progress_line(oc.name + " sweep " + os->name + " (for " + k.name + ")");
    runs.push_back(std::make_unique<SweepRun>(run_sweep(oc, *os, o)));
    others.push_back(runs.back().get());
  }
  if (!others.empty()) evaluate_sweep_checks(r, others);
}

// Prints the checks and counts them into *tally; returns true when none fails (a check whose model
// was not requested is SKIP: neither).
bool print_checks(const SweepRun& r, CheckTally* tally) {
  bool ok = true;
  for (const auto& c : r.checks) {
    const auto& k = *c.spec;
    tally->add(c.skipped, c.passed, k.expected_deviation);
    std::cout << (c.skipped              ? "SKIP "
                  : !c.passed            ? "FAIL "
                  : k.expected_deviation ? "KNOWN "
                                         : "PASS ")
              << r.c->name << " sweep " << r.spec->name << " " << k.name << ": "
              << to_string(k.kind) << " " << to_string(k.model) << " " << k.quantity.name << " = "
              << (c.evaluated ? fmt(c.value, 4) : "-") << " ("
              << (k.expected_deviation ? "known contradiction in [" + fmt(k.deviation_low) + ", " +
                                             fmt(k.deviation_high) + "]"
                                       : "<= " + fmt(k.tolerance))
              << "); " << c.detail << "\n";
    ok = ok && !c.failed();
  }
  return ok;
}

void print_summary(const SweepRun& r, const std::string& dir) {
  int unreached = 0;
  int near_singular = 0;
  for (const auto& p : r.points) {
    unreached += p.placed ? 0 : 1;
    near_singular += p.near_singular ? 1 : 0;
  }
  std::cout << r.c->name << " sweep " << r.spec->name << " (" << to_string(r.spec->kind)
            << "): " << r.points.size() << " points";
  if (r.n_shards > 1) std::cout << " (shard " << r.shard << "/" << r.n_shards << ")";
  std::cout << ", " << unreached << " not reached";
  if (r.spec->singularity_condition > 0)
    std::cout << ", " << near_singular << " near a singularity";
  for (ModelKind m : kModelKinds) {
    if (!r.models[index_of(m)]) continue;
    int ok = 0;
    for (const auto& p : r.points) ok += p.model(m).available() ? 1 : 0;
    std::cout << ", " << to_string(m) << " " << ok;
  }
  if (r.seconds > 0)
    std::cout << "; " << fmt(r.seconds, 3) << " s on " << r.n_threads << " thread"
              << (r.n_threads == 1 ? "" : "s") << " ("
              << fmt(static_cast<double>(r.points.size()) / r.seconds, 4) << " points/s)";
  std::cout << " → " << dir << "\n";
  if (!r.complete() || !r.spec->has_profile()) return;
  for (ModelKind m : kModelKinds) {
    if (!r.models[index_of(m)]) continue;
    const SweepProfile p = sweep_profile(r, m);
    std::cout << "  " << to_string(m) << " RVR over " << r.spec->axes[0].name << " [%]: ASI "
              << fmt(p.rvr_asi, 4) << ", CSI " << fmt(p.rvr_csi, 4) << ", TLSI "
              << fmt(p.rvr_tlsi, 4) << ", TASI " << fmt(p.rvr_tasi, 4) << ", KSI "
              << fmt(p.rvr_ksi, 4) << "\n";
  }
}

// A --merge argument: a part folder (its sweep.json) or a sweep.json file.
std::string part_file(const std::string& arg) {
  std::error_code ec;
  return fs::is_directory(arg, ec) ? (fs::path(arg) / "sweep.json").string() : arg;
}

// The parts of one sweep run among the --merge arguments, checked alike (check_same_run).
struct PartGroup {
  std::vector<SweepIdentity> ids;
};

// The --merge arguments grouped by case and sweep, in the order first given: the parts of a case
// with two sweeps (the README's `parts/*_part*of8`) are two groups. Every part's identity is
// read (and its integers checked) before any case is loaded.
std::vector<PartGroup> group_parts(const std::vector<std::string>& args) {
  std::vector<PartGroup> groups;
  for (const std::string& arg : args) {
    const std::string file = part_file(arg);
    SweepIdentity id = read_sweep_identity(read_sweep_part_text(file), file);
    PartGroup* g = nullptr;
    for (auto& x : groups)
      if (x.ids[0].case_name == id.case_name && x.ids[0].sweep == id.sweep) g = &x;
    if (!g) g = &groups.emplace_back();
    for (const SweepIdentity& other : g->ids)
      STIFFX_CHECK(!same_file(other.file, id.file), InputError,
                   "merge: " << file << " is given twice");
    if (!g->ids.empty()) check_same_run(g->ids[0], id);
    g->ids.push_back(std::move(id));
  }
  return groups;
}

// One group read and joined: its case (loaded as the parts record it: file and --define texts)
// and the complete run, its checks evaluated without the other cases' sweeps.
struct MergedGroup {
  std::unique_ptr<Case> c;
  SweepRun r;
};

MergedGroup join_group(const PartGroup& g) {
  MergedGroup m;
  m.c = std::make_unique<Case>(load_case(g.ids[0].case_file, g.ids[0].defined_sweeps));
  std::vector<SweepRun> parts;
  for (const SweepIdentity& p : g.ids)
    parts.push_back(read_sweep_part(read_sweep_part_text(p.file), *m.c, p.file));
  m.r = merge_sweeps(std::move(parts));
  return m;
}

// Every group is read and joined before anything is written (a bad part of the second sweep
// leaves no merged first sweep behind); then the other cases' sweeps of less_than_other checks
// run with the parts' models and mesh level, and each sweep is written and printed.
int merge(const SweepCommand& cmd) {
  std::vector<MergedGroup> merged;
  for (const PartGroup& g : group_parts(cmd.merge)) merged.push_back(join_group(g));
  bool ok = true;
  CheckTally tally;
  for (MergedGroup& m : merged) {
    std::vector<std::unique_ptr<Case>> oc;
    std::vector<std::unique_ptr<SweepRun>> orun;
    SweepOptions opt;
    opt.models = m.r.models;
    opt.n_threads = cmd.threads;
    opt.mesh_level = m.r.mesh_level;
    run_other_sweeps(m.r, opt, oc, orun);
    const std::string dir = write_sweep_outputs(m.r, cmd.out);
    print_summary(m.r, dir);
    ok = print_checks(m.r, &tally) && ok;
  }
  std::cout << tally.line() << "\n";
  return ok ? 0 : 1;
}

}  // namespace

CLI::App* add_sweep_subcommand(CLI::App& app, SweepCommand& cmd) {
  auto* s = app.add_subcommand(
      "sweep", "stiffness maps over a case's sweeps (grid, trajectory, design parameter)");
  s->add_option("case", cmd.case_file, "case file (.yaml) with a sweep: block")
      ->check(CLI::ExistingFile);
  s->add_option("--sweep", cmd.sweeps, "run only this sweep of the case (repeatable)");
  s->add_option("--define", cmd.defines,
                "declare a sweep on the command line, one sweep: entry as YAML, e.g. "
                "\"{name: d, design: {sections: [rod30], field: d, range: [20, 40, 5]}}\" "
                "(repeatable; then only the declared sweeps run)");
  s->add_option("--models", cmd.models,
                "comma-separated subset of analytic,paper_method,beam,solid,solid_condensed")
      ->each([&cmd](const std::string&) { cmd.models_given = true; });
  s->add_option("--out", cmd.out, "output directory (writes <out>/<case>_sweep_<name>/)");
  s->add_option("--shard", cmd.shard,
                "i/N: evaluate the points with index % N == i and write a partial result");
  s->add_option("--threads", cmd.threads, "worker threads (0: one per core)")
      ->check(CLI::Range(0, 256));
  s->add_option("--mesh", cmd.mesh, "mesh level of the FE models")
      ->check(CLI::IsMember({"quick", "default", "fine"}))
      ->each([&cmd](const std::string&) { cmd.mesh_given = true; });
  s->add_option("--merge", cmd.merge, "join shard results (directories or sweep.json files)");
  s->add_option("--slurm", cmd.slurm,
                "N: submit the sweep as a Slurm array job of N shards (sbatch --array=0-(N-1), "
                "parts in <out>/parts/<i>) and the merge into <out> as a job with "
                "--dependency=afterok; the scripts go to <out>/slurm/ (rerun shard i: sbatch "
                "--array=i <out>/slurm/shards.sbatch). Each shard runs --threads threads "
                "(default 1 with --slurm) on as many CPUs")
      ->each([&cmd](const std::string&) { cmd.slurm_given = true; });
  s->add_option("--partition", cmd.partition, "the Slurm partition of --slurm's jobs")
      ->each([&cmd](const std::string&) { cmd.partition_given = true; });
  s->add_option("--max-memory", cmd.max_memory_gb,
                "refuse a sweep (or a point's solid model) whose estimated memory exceeds this "
                "many GB (default: 80 % of the machine's physical memory)");
  s->add_option("--max-output", cmd.max_output_gb,
                "refuse sweeps whose estimated output exceeds this many GB (default: " +
                    std::to_string(static_cast<int>(kDefaultMaxOutputGb)) + ")");
  return s;
}

namespace {

// The models a sweep can run: every model but the printed matrix (it holds at its pose only).
ModelSet sweep_models() {
  ModelSet m = all_models();
  m[index_of(ModelKind::paper_matrix)] = false;
  return m;
}

// The options that need no case file, checked first: models, shard, limits, --out.
std::optional<std::string> sweep_options_of(const SweepCommand& cmd, SweepOptions& opt,
                                            double& max_memory, double& max_output) {
  if (const auto err = parse_model_list(cmd.models, sweep_models(), "a sweep", opt.models))
    return "--models: " + *err;
  if (!cmd.shard.empty() && !parse_shard(cmd.shard, opt.shard, opt.n_shards))
    return "--shard: expected i/N with 0 <= i < N, got '" + cmd.shard + "'";
  if (const auto err = max_memory_bytes(cmd.max_memory_gb, max_memory))
    return "--max-memory: " + *err;
  const double out_gb = cmd.max_output_gb < 0 ? kDefaultMaxOutputGb : cmd.max_output_gb;
  if (!(std::isfinite(out_gb) && out_gb > 0))
    return "--max-output: expected a positive number of GB";
  max_output = out_gb * 1e9;
  opt.n_threads = cmd.threads;
  opt.mesh_level = *parse_mesh_level(cmd.mesh);
  opt.max_solid_memory_bytes = max_memory;
  if (const auto err = prepare_out_dir(cmd.out)) return "--out: " + *err;
  return std::nullopt;
}

// The sweeps of `c` to run: the --sweep names (each must exist), else the --define'd ones, else
// all; and their output folders, checked in `out`.
std::optional<std::string> chosen_sweeps(const SweepCommand& cmd, const Case& c,
                                         const SweepOptions& opt,
                                         std::vector<const SweepSpec*>& chosen) {
  for (const std::string& name : cmd.sweeps) {
    bool found = false;
    std::string names;
    for (const SweepSpec& s : c.sweeps) {
      found = found || s.name == name;
      names += (names.empty() ? "" : ", ") + s.name;
    }
    if (!found) return "--sweep: " + c.name + " has no sweep '" + name + "' (it has " + names + ")";
  }
  const std::size_t first_defined = c.sweeps.size() - c.defined_sweeps.size();
  std::vector<std::string> folders;
  for (std::size_t i = 0; i < c.sweeps.size(); ++i) {
    const SweepSpec& s = c.sweeps[i];
    if (!cmd.sweeps.empty() &&
        std::find(cmd.sweeps.begin(), cmd.sweeps.end(), s.name) == cmd.sweeps.end())
      continue;
    if (cmd.sweeps.empty() && !cmd.defines.empty() && i < first_defined) continue;
    chosen.push_back(&s);
    std::string folder = c.name + "_sweep_" + s.name;
    if (opt.n_shards > 1)
      folder += "_part" + std::to_string(opt.shard) + "of" + std::to_string(opt.n_shards);
    folders.push_back(folder);
  }
  if (const auto err = check_output_folders(cmd.out, folders)) return "--out: " + *err;
  return std::nullopt;
}

// Runs the chosen sweeps, each written as soon as it is done. \return true when all checks pass.
bool run_chosen(const SweepCommand& cmd, const Case& c, SweepOptions& opt,
                const std::vector<const SweepSpec*>& chosen) {
  bool ok = true;
  CheckTally tally;
  for (const SweepSpec* s : chosen) {
    opt.progress = progress_line(c.name + " sweep " + s->name);
    SweepRun r = run_sweep(c, *s, opt);
    std::vector<std::unique_ptr<Case>> oc;
    std::vector<std::unique_ptr<SweepRun>> orun;
    if (r.complete()) run_other_sweeps(r, opt, oc, orun);
    const std::string dir = write_sweep_outputs(r, cmd.out);
    print_summary(r, dir);
    ok = print_checks(r, &tally) && ok;
  }
  std::cout << tally.line() << "\n";
  return ok;
}

}  // namespace

namespace {

// The other cases' sweeps that `s`'s less_than_other checks compare with: the file loads and has
// the sweep (run_other_sweeps would find out only after `s` was computed).
std::optional<std::string> other_sweeps_problem(const SweepSpec& s) {
  for (const SweepCheckSpec& k : s.checks) {
    if (k.kind != SweepCheckSpec::Kind::less_than_other) continue;
    const std::string where = "sweep '" + s.name + "' check '" + k.name + "': ";
    try {
      const Case oc = load_case(k.other_file);
      bool found = false;
      for (const auto& os : oc.sweeps) found = found || os.name == k.other_sweep;
      if (!found) return where + k.other_file + " has no sweep '" + k.other_sweep + "'";
    } catch (const stiffx::Error& e) {
      return where + "the other case does not load: " + e.what();
    }
  }
  return std::nullopt;
}

// A sweep command checked and ready to run: everything before its first point.
struct SweepPlan {
  SweepOptions opt;
  double max_memory = 0, max_output = 0;
  std::unique_ptr<Case> c;
  std::vector<const SweepSpec*> chosen;
};

// Checks a (non-merge) sweep command into `plan`, printing the refusal. \return its exit status
// when it is refused (2 a bad command line, 1 a case without sweeps or beyond the limits).
std::optional<int> plan_sweep(const SweepCommand& cmd, SweepPlan& plan) {
  const auto refuse = [](const std::string& err, int rc) {
    std::cerr << "error: " << err << "\n";
    return std::optional<int>(rc);
  };
  if (cmd.case_file.empty()) return refuse("sweep: give a CASE file or --merge PARTS", 2);
  if (const auto err = sweep_options_of(cmd, plan.opt, plan.max_memory, plan.max_output))
    return refuse(*err, 2);
  plan.c = std::make_unique<Case>(load_case(cmd.case_file, cmd.defines));
  if (plan.c->sweeps.empty())
    return refuse(cmd.case_file + " has no sweep: block (or declare one with --define)", 1);
  if (const auto err = chosen_sweeps(cmd, *plan.c, plan.opt, plan.chosen)) return refuse(*err, 2);
  for (const SweepSpec* s : plan.chosen)
    if (const auto err = other_sweeps_problem(*s)) return refuse(*err, 2);
  if (const auto err = check_sweep_resources(*plan.c, plan.chosen, plan.opt, plan.max_memory,
                                             plan.max_output, cmd.out))
    return refuse(*err, 1);
  return std::nullopt;
}

}  // namespace

std::optional<int> check_sweep_command(const SweepCommand& cmd, CheckedSweep& checked) {
  SweepPlan plan;
  if (const auto rc = plan_sweep(cmd, plan)) return rc;
  checked.case_name = plan.c->name;
  for (const SweepSpec* s : plan.chosen) checked.sweeps.push_back(s->name);
  return std::nullopt;
}

namespace {

// The main job's sweep command of one case file.
SweepCommand case_sweep_command(const std::string& file, const std::string& out,
                                double max_memory) {
  SweepCommand cmd;
  cmd.case_file = file;
  cmd.out = out;
  cmd.max_memory_gb = max_memory / 1e9;
  return cmd;
}

bool has_sweeps(const std::string& file) {
  try {
    return !load_case(file).sweeps.empty();
  } catch (const stiffx::Error&) {
    return false;  // the case run reports it
  }
}

}  // namespace

int run_sweep_command(const SweepCommand& cmd) {
  try {
    if (cmd.slurm_given || cmd.partition_given) return submit_slurm_sweep(cmd);
    if (!cmd.merge.empty()) {
      if (!cmd.case_file.empty() || !cmd.shard.empty() || !cmd.defines.empty() ||
          cmd.models_given || cmd.mesh_given) {
        std::cerr << "error: --merge takes part results only (no CASE, --shard, --define, "
                     "--models or --mesh: each part records its case, sweep, models and mesh "
                     "level)\n";
        return 2;
      }
      if (const auto err = prepare_out_dir(cmd.out)) {
        std::cerr << "error: --out: " << *err << "\n";
        return 2;
      }
      return merge(cmd);
    }
    SweepPlan plan;
    if (const auto rc = plan_sweep(cmd, plan)) return *rc;
    return run_chosen(cmd, *plan.c, plan.opt, plan.chosen) ? 0 : 1;
  } catch (const stiffx::Error& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "error: internal: " << e.what() << "\n";
    return 1;
  }
}

std::optional<int> check_case_sweeps(const std::vector<std::string>& case_files,
                                     const std::string& out, double max_memory) {
  for (const std::string& f : case_files) {
    if (!has_sweeps(f)) continue;
    SweepPlan plan;
    try {
      if (const auto rc = plan_sweep(case_sweep_command(f, out, max_memory), plan)) return rc;
    } catch (const stiffx::Error& e) {
      std::cerr << "error: " << e.what() << "\n";
      return 1;
    }
  }
  return std::nullopt;
}

int run_case_sweeps(const std::vector<std::string>& case_files, const std::string& out,
                    double max_memory) {
  int rc = 0;
  for (const std::string& f : case_files) {
    if (!has_sweeps(f)) continue;
    std::cout << "\n";
    rc = std::max(rc, run_sweep_command(case_sweep_command(f, out, max_memory)));
  }
  return rc;
}

}  // namespace stiffx::crossval
