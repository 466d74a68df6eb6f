#pragma once
/// \file
/// `stiffx sweep CASE --slurm N [--partition P]` (README, "Beyond one machine"): a sweep as a
/// Slurm array job. stiffx writes two batch scripts into `<out>/slurm/` and submits them with
/// sbatch: `shards.sbatch`, an array of N tasks, task i running `stiffx sweep CASE --shard i/N
/// --out <out>/parts/i` with the command's options (a folder per shard: a shard removes dead
/// runs' leftovers from its --out by their pid, which means nothing on another node); and
/// `merge.sbatch`, submitted with `--dependency=afterok:<array job>`, running `stiffx sweep
/// --merge <out>/parts/*/..._part*ofN --out <out>`. A shard that fails leaves the merge pending
/// (the dependency is never satisfied); `sbatch --array=i <out>/slurm/shards.sbatch` reruns
/// shard i alone, and `sbatch --dependency=afterok:<its job> <out>/slurm/merge.sbatch` completes
/// the sweep. Tested against a live single-node Slurm (tests/crossval/slurm_sweep.sh,
/// scripts/slurm-local.sh).
#include <optional>
#include <string>
#include <vector>

namespace stiffx::crossval {

struct SweepCommand;

/// `stiffx sweep CASE --slurm N ...`: checks the command as a sweep (check_sweep_command: the
/// merged folders in --out, the whole sweep's resources, which the merge holds), the --slurm
/// options (check_slurm_options), the part folders in `<out>/parts/<i>` and `<out>/slurm`, then
/// submits (submit_sweep_array). \return 0 submitted, 1 sbatch refused, 2 bad command line.
int submit_slurm_sweep(const SweepCommand& cmd);

/// Most shards of `--slurm`: Slurm's default MaxArraySize (1001) allows array indices 0..1000;
/// a sweep that needs more is better split by `--sweep` or given more threads per shard.
inline constexpr int kMaxSlurmShards = 1000;

/// An array job of a sweep command, resolved: the jobs run in the submitting directory
/// (`#SBATCH --chdir`), so CASE and --out mean what they meant on the command line and the parts
/// record the case file as given (the merged sweep.json then equals an unsharded run's byte for
/// byte); the logs and this executable are named by absolute paths.
struct SlurmSweep {
  int n_shards = 0;
  std::string partition;       ///< empty: the cluster's default partition
  std::string stiffx;          ///< this executable, absolute
  std::string workdir;         ///< the submitting directory, absolute
  std::string case_file, out;  ///< as given on the command line
  std::string out_abs;         ///< `out`, absolute
  /// The shards' options after CASE (--sweep, --define, --models, --mesh, --threads,
  /// --max-memory, --max-output), without --shard and --out.
  std::vector<std::string> shard_args;
  int cpus_per_task = 1;                 ///< the shards' and the merge's --threads
  std::vector<std::string> part_prefix;  ///< per chosen sweep: "<case>_sweep_<name>_part"
};

/// Why `--slurm n`, `--partition p`, the absolute `--out` directory `out_abs` and the working
/// directory `workdir` cannot make an array job, if they cannot: n in [2, kMaxSlurmShards]; p a
/// Slurm partition name (letters, digits, `_.-`); both paths without whitespace or `%` (#SBATCH
/// lines are split at whitespace and sbatch reads `%` in paths as a pattern); sbatch on PATH.
std::optional<std::string> check_slurm_options(int n, const std::string& partition,
                                               const std::string& out_abs,
                                               const std::string& workdir);

/// The text of `<out>/slurm/shards.sbatch`: the #SBATCH lines (array 0..N-1, cpus per task,
/// log file `<out>/slurm/shard_%A_%a.log`, partition) and the shard's stiffx command.
std::string shards_script(const SlurmSweep& s);

/// The text of `<out>/slurm/merge.sbatch`: the merge of every chosen sweep's N parts.
std::string merge_script(const SlurmSweep& s);

/// Writes both scripts into `<out>/slurm/` (a staged output folder), submits the shards, then the
/// merge with `--dependency=afterok:<shards' job id>`, and prints both job ids. A refused
/// submission removes the scripts (and cancels the shards when the merge is refused).
/// \return 0 when both are submitted, 1 otherwise (sbatch's own message on stderr).
int submit_sweep_array(const SlurmSweep& s);

}  // namespace stiffx::crossval
