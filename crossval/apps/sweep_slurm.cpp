#include "crossval/apps/sweep_slurm.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <utility>

#include "crossval/apps/cli_checks.hpp"
#include "crossval/apps/sweep_command.hpp"
#include "crossval/output/output_dir.hpp"

extern char** environ;

namespace fs = std::filesystem;

namespace stiffx::crossval {

namespace {

// `s` as one word of a POSIX shell: single-quoted, each ' written as '\''.
std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char ch : s) q += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return q + "'";
}

// The executable `name` on PATH, or empty.
std::string find_on_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    const fs::path p = fs::path(dir.empty() ? "." : dir) / name;
    std::error_code ec;
    if (fs::is_regular_file(p, ec) && ::access(p.c_str(), X_OK) == 0) return p.string();
  }
  return {};
}

// Runs argv (found on PATH), its stdout captured into `out`, its stderr passed through.
// \return its exit status (127 when it could not be started).
int run_capture(const std::vector<std::string>& argv, std::string& out) {
  int fds[2];
  if (::pipe(fds) != 0) return 127;
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_adddup2(&fa, fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_addclose(&fa, fds[0]);
  posix_spawn_file_actions_addclose(&fa, fds[1]);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  const int err = posix_spawnp(&pid, args[0], &fa, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  ::close(fds[1]);
  if (err == 0) {
    char buf[4096];
    ssize_t n = 0;
    while ((n = ::read(fds[0], buf, sizeof buf)) > 0 || (n < 0 && errno == EINTR))
      if (n > 0) out.append(buf, static_cast<std::size_t>(n));
  }
  ::close(fds[0]);
  if (err != 0) return 127;
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// The job id that `sbatch --parsable` printed ("<id>" or "<id>;<cluster>"), or empty.
std::string job_id_of(const std::string& printed) {
  std::string id;
  for (char ch : printed) {
    if (!std::isdigit(static_cast<unsigned char>(ch))) break;
    id += ch;
  }
  const std::size_t rest = id.size();
  const bool tail_ok = rest < printed.size() && (printed[rest] == '\n' || printed[rest] == ';');
  return tail_ok ? id : std::string();
}

// Submits `script` with the extra sbatch options; the job id, or empty (sbatch printed why).
std::string submit(const std::string& script, const std::vector<std::string>& options) {
  std::vector<std::string> argv = {"sbatch", "--parsable"};
  argv.insert(argv.end(), options.begin(), options.end());
  argv.push_back(script);
  std::string printed;
  const int rc = run_capture(argv, printed);
  const std::string id = job_id_of(printed);
  if (rc != 0 || id.empty()) {
    std::cerr << "error: --slurm: sbatch " << script << " failed (exit " << rc << ")"
              << (printed.empty() ? "" : ": printed '" + printed + "'") << "\n";
    return {};
  }
  return id;
}

std::string slurm_dir(const SlurmSweep& s) {
  return (fs::path(s.out_abs) / "slurm").string();
}

// The #SBATCH lines both scripts share.
std::string common_header(const SlurmSweep& s, const std::string& job, const std::string& log) {
  std::ostringstream os;
  os << "#!/bin/sh\n"
     << "#SBATCH --job-name=" << job << "\n"
     << "#SBATCH --chdir=" << s.workdir << "\n"
     << "#SBATCH --ntasks=1\n"
     << "#SBATCH --cpus-per-task=" << s.cpus_per_task << "\n"
     << "#SBATCH --output=" << slurm_dir(s) << "/" << log << "\n";
  if (!s.partition.empty()) os << "#SBATCH --partition=" << s.partition << "\n";
  return os.str();
}

}  // namespace

std::optional<std::string> check_slurm_options(int n, const std::string& partition,
                                               const std::string& out_abs,
                                               const std::string& workdir) {
  if (n < 2 || n > kMaxSlurmShards)
    return "--slurm: expected a shard count from 2 to " + std::to_string(kMaxSlurmShards) +
           " (Slurm's default MaxArraySize), got " + std::to_string(n);
  for (char ch : partition)
    if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-' || ch == '.'))
      return "--partition: expected a Slurm partition name (letters, digits, _ . -), got '" +
             partition + "'";
  for (const auto& [what, path] : {std::pair<std::string, std::string>{"--out", out_abs},
                                   {"--slurm: the working directory", workdir}})
    for (char ch : path)
      if (std::isspace(static_cast<unsigned char>(ch)) || ch == '%')
        return what +
               ": a --slurm sweep's paths hold no whitespace or '%' (#SBATCH lines are "
               "split at whitespace; sbatch reads % in paths as a pattern), got '" +
               path + "'";
  if (find_on_path("sbatch").empty())
    return "--slurm: sbatch is not on PATH (install Slurm's client, Debian: slurm-client, or "
           "submit from a login node)";
  return std::nullopt;
}

std::string shards_script(const SlurmSweep& s) {
  std::ostringstream os;
  os << common_header(s, "stiffx-sweep", "shard_%A_%a.log") << "#SBATCH --array=0-"
     << s.n_shards - 1 << "\n"
     << "# Written by stiffx sweep --slurm " << s.n_shards << ": array task i runs shard i/"
     << s.n_shards << ".\n"
     << "# Rerun one shard: sbatch --array=i " << slurm_dir(s) << "/shards.sbatch\n"
     << "exec " << shell_quote(s.stiffx) << " sweep " << shell_quote(s.case_file);
  for (const std::string& a : s.shard_args) os << " " << shell_quote(a);
  // Each shard its own --out folder: a shard removes the leftovers of dead runs from its --out
  // (prepare_out_dir), which it tells by their pid on its own node; another node's live pid
  // must never look dead to it.
  os << " --shard \"${SLURM_ARRAY_TASK_ID}/" << s.n_shards << "\" --out "
     << shell_quote((fs::path(s.out) / "parts").string() + "/") << "\"${SLURM_ARRAY_TASK_ID}\"\n";
  return os.str();
}

std::string merge_script(const SlurmSweep& s) {
  std::ostringstream os;
  os << common_header(s, "stiffx-merge", "merge_%j.log") << "# Written by stiffx sweep --slurm "
     << s.n_shards << ": joins the " << s.n_shards
     << " parts of each sweep (it refuses, naming the shard, while one is missing).\n"
     << "exec " << shell_quote(s.stiffx) << " sweep --merge";
  const std::string parts = (fs::path(s.out) / "parts").string() + "/";
  for (const std::string& prefix : s.part_prefix)
    os << " " << shell_quote(parts) << "*/" << shell_quote(prefix) << "*"
       << shell_quote("of" + std::to_string(s.n_shards));
  os << " --threads " << s.cpus_per_task << " --out " << shell_quote(s.out) << "\n";
  return os.str();
}

namespace {

// The options every shard of `--slurm` repeats after CASE (all but --shard and --out).
std::vector<std::string> shard_args(const SweepCommand& cmd, int threads) {
  std::vector<std::string> a;
  for (const std::string& s : cmd.sweeps) a.insert(a.end(), {"--sweep", s});
  for (const std::string& d : cmd.defines) a.insert(a.end(), {"--define", d});
  a.insert(a.end(), {"--models", cmd.models, "--mesh", cmd.mesh});
  a.insert(a.end(), {"--threads", std::to_string(threads)});
  const auto number = [](double x) {
    std::ostringstream os;
    os << std::setprecision(17) << x;
    return os.str();
  };
  if (cmd.max_memory_gb != 0) a.insert(a.end(), {"--max-memory", number(cmd.max_memory_gb)});
  if (cmd.max_output_gb >= 0) a.insert(a.end(), {"--max-output", number(cmd.max_output_gb)});
  return a;
}

}  // namespace

int submit_slurm_sweep(const SweepCommand& cmd) {
  const auto refuse = [](const std::string& err) {
    std::cerr << "error: " << err << "\n";
    return 2;
  };
  if (!cmd.slurm_given) return refuse("--partition: only with --slurm N");
  if (cmd.partition_given && cmd.partition.empty())
    return refuse("--partition: expected a Slurm partition name, got ''");
  if (!cmd.merge.empty() || !cmd.shard.empty())
    return refuse("--slurm: submits the shards and their merge itself (no --shard or --merge)");
  SlurmSweep s;
  s.n_shards = cmd.slurm;
  s.partition = cmd.partition;
  s.workdir = fs::current_path().string();
  s.case_file = cmd.case_file;
  s.out = cmd.out;
  s.out_abs = fs::absolute(cmd.out).lexically_normal().string();
  if (const auto err = check_slurm_options(s.n_shards, s.partition, s.out_abs, s.workdir))
    return refuse(*err);
  CheckedSweep checked;
  if (const auto rc = check_sweep_command(cmd, checked)) return *rc;
  for (const std::string& name : checked.sweeps)
    s.part_prefix.push_back(checked.case_name + "_sweep_" + name + "_part");
  for (int i = 0; i < s.n_shards; ++i) {
    std::vector<std::string> parts;
    for (const std::string& prefix : s.part_prefix)
      parts.push_back(prefix + std::to_string(i) + "of" + std::to_string(s.n_shards));
    const std::string dir = (fs::path(cmd.out) / "parts" / std::to_string(i)).string();
    if (const auto err = check_output_folders(dir, parts)) return refuse("--out: " + *err);
  }
  if (const auto err = check_output_folders(cmd.out, {"slurm"})) return refuse("--out: " + *err);
  s.stiffx = fs::canonical("/proc/self/exe").string();
  s.cpus_per_task = cmd.threads > 0 ? cmd.threads : 1;
  s.shard_args = shard_args(cmd, s.cpus_per_task);
  return submit_sweep_array(s);
}

int submit_sweep_array(const SlurmSweep& s) {
  std::string dir;
  {
    OutputDir staged(s.out_abs, "slurm");
    staged.write("shards.sbatch", shards_script(s));
    staged.write("merge.sbatch", merge_script(s));
    dir = staged.commit();
  }
  const std::string shards = (fs::path(dir) / "shards.sbatch").string();
  const std::string merge = (fs::path(dir) / "merge.sbatch").string();
  const std::string shards_id = submit(shards, {});
  if (shards_id.empty()) {
    std::error_code ec;
    fs::remove_all(dir, ec);
    return 1;
  }
  const std::string merge_id = submit(merge, {"--dependency=afterok:" + shards_id});
  if (merge_id.empty()) {
    std::string ignored;
    run_capture({"scancel", shards_id}, ignored);
    std::error_code ec;
    fs::remove_all(dir, ec);
    std::cerr << "error: --slurm: the shards (job " << shards_id << ") were cancelled\n";
    return 1;
  }
  std::cout << "slurm: shards: job " << shards_id << " (sbatch " << shards << ": --array=0-"
            << s.n_shards - 1 << ")\n"
            << "slurm: merge: job " << merge_id << " (sbatch --dependency=afterok:" << shards_id
            << " " << merge << ")\n";
  return 0;
}

}  // namespace stiffx::crossval
