#pragma once
/// \file
/// `stiffx sweep` (docs/case-format.md, "Sweeps"; README, "Sweeps"):
///   stiffx sweep CASE [--sweep NAME]... [--define YAML]... [--models
///   analytic,paper_method,beam[,solid]]
///                [--out DIR] [--shard i/N] [--threads N] [--mesh LEVEL]
///                [--max-memory GB] [--max-output GB]
///   stiffx sweep CASE --slurm N [--partition P] [the options above but --shard]
///                (a Slurm array job of N shards and a dependent merge: apps/sweep_slurm)
///   stiffx sweep --merge PART_DIR_OR_JSON... [--out DIR]
#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <vector>

namespace stiffx::crossval {

/// The command line of `stiffx sweep`.
struct SweepCommand {
  std::string case_file;
  std::vector<std::string> sweeps;  ///< names to run (empty: every sweep of the case)
  std::vector<std::string> merge;   ///< part directories or sweep.json files
  /// Sweeps declared on the command line, one `sweep:` entry each (YAML); when given, only they
  /// run (with --sweep: the named ones among all).
  std::vector<std::string> defines;
  std::string models = "analytic,paper_method,beam";
  std::string out = "out";
  std::string shard;  ///< "i/N"
  std::string mesh = "default";
  bool models_given = false;  ///< --models was given (an error with --merge)
  bool mesh_given = false;    ///< --mesh was given (an error with --merge)
  int threads = 0;
  int slurm = 0;                 ///< --slurm N
  std::string partition;         ///< --partition (with --slurm)
  bool slurm_given = false;      ///< --slurm was given (any N: 0 is refused, not ignored)
  bool partition_given = false;  ///< --partition was given (even empty)
  double max_memory_gb = 0;      ///< --max-memory (0: 80 % of the physical memory)
  double max_output_gb = -1;     ///< --max-output (negative: kDefaultMaxOutputGb)
};

/// Adds the `sweep` subcommand to `app`, parsing into `cmd`.
CLI::App* add_sweep_subcommand(CLI::App& app, SweepCommand& cmd);

/// What run_case_sweeps will check before each case's sweeps (options, output folders, the other
/// cases of `less_than_other` checks, resources), for every case at once, so that the main job
/// refuses a sweep before its cases run. \return an exit status when one is refused.
std::optional<int> check_case_sweeps(const std::vector<std::string>& case_files,
                                     const std::string& out, double max_memory);

/// Runs every sweep of every case file that has a `sweep:` block into `out` (the main job's
/// `stiffx` without arguments) within `max_memory` [bytes]; cases without one are skipped.
/// 0 ok, 1 a check failed or a sweep could not be run.
int run_case_sweeps(const std::vector<std::string>& case_files, const std::string& out,
                    double max_memory);

/// What a sweep command would run, checked as run_sweep_command checks it before its first point
/// (options, case, output folders, resources; nothing computed).
struct CheckedSweep {
  std::string case_name;            ///< the case's `name:`
  std::vector<std::string> sweeps;  ///< the chosen sweeps' names, in the case's order
};

/// Checks `cmd` (not a merge) into `checked`, printing the refusal. \return its exit status when
/// it is refused (2 a bad command line, 1 a case without sweeps or beyond the limits).
std::optional<int> check_sweep_command(const SweepCommand& cmd, CheckedSweep& checked);

/// Runs it: 0 ok, 1 a check failed or a sweep could not be run (or is refused by its resource
/// estimate), 2 bad command line. Every option, the output directory (stale leftovers swept) and
/// the output folders are checked, and the resources estimated, before the first point
/// (apps/cli_checks, apps/sweep_limits).
int run_sweep_command(const SweepCommand& cmd);

}  // namespace stiffx::crossval
