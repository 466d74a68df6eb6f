// `stiffx sweep CASE --slurm N` (crossval/apps/sweep_slurm) without a cluster: a stand-in sbatch
// on PATH records what stiffx submits, so the scripts, the dependency and every refusal are
// checked in every test pass. The live cluster runs them in the test labelled `slurm`
// (tests/crossval/slurm_sweep.sh).
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "tests/crossval/cli_run.hpp"

namespace fs = std::filesystem;
using namespace stiffx::crossval::test_support;

namespace {

const std::string kSweepCase = kCaseDir + "zhang2018_2rpu2spr_home.yaml";
const std::string kSweep =
    "sweep '" + kSweepCase + "' --sweep fig4_alpha_beta --models analytic,beam";

// Stand-ins for sbatch and scancel in <d>/bin: each call's arguments appended to
// <d>/calls.txt; sbatch prints job 42 for the shards and 43 for the merge (as --parsable does,
// 42 with a cluster name), or refuses the shards (FAKE_SBATCH_REFUSE=shards) or the merge (=merge).
void write_fake_slurm(const fs::path& d) {
  fs::create_directories(d / "bin");
  std::ofstream(d / "bin" / "sbatch")
      << "#!/bin/sh\necho \"sbatch $*\" >>'" << (d / "calls.txt").string() << "'\n"
      << "case \"$*\" in\n"
      << "  *merge.sbatch) [ \"$FAKE_SBATCH_REFUSE\" = merge ] && "
         "{ echo 'sbatch: error: merge refused' >&2; exit 1; }; echo 43 ;;\n"
      << "  *) [ \"$FAKE_SBATCH_REFUSE\" = shards ] && "
         "{ echo 'sbatch: error: invalid partition name specified' >&2; exit 1; }; "
         "echo '42;cluster' ;;\n"
      << "esac\n";
  std::ofstream(d / "bin" / "scancel")
      << "#!/bin/sh\necho \"scancel $*\" >>'" << (d / "calls.txt").string() << "'\n";
  fs::permissions(d / "bin" / "sbatch", fs::perms::owner_all);
  fs::permissions(d / "bin" / "scancel", fs::perms::owner_all);
}

// Runs `env ENV stiffx ARGS` in `dir` (stdout+stderr in *out); the exit status.
int run_with_env(const std::string& env, const std::string& args, const fs::path& dir,
                 std::string* out) {
  const fs::path log = dir / "log.txt";
  const std::string cmd = "cd '" + dir.string() + "' && env " + env + " '" + STIFFX_BIN + "' " +
                          args + " >'" + log.string() + "' 2>&1";
  const int rc = std::system(cmd.c_str());
  *out = read_file(log);
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

std::string fake_path(const fs::path& d) {
  return "PATH='" + (d / "bin").string() + ":/usr/bin:/bin'";
}

void expect_has(const std::string& text, const std::string& part) {
  EXPECT_NE(text.find(part), std::string::npos) << "no '" << part << "' in:\n" << text;
}

}  // namespace

TEST(CliSlurm, SubmitsTheShardArrayThenTheMergeAfterItAndComputesNothing) {
  const fs::path d = scratch_dir("slurm_submit");
  write_fake_slurm(d);
  std::string out;
  ASSERT_EQ(
      run_with_env(fake_path(d), kSweep + " --slurm 4 --partition gpu-a.1 --out out", d, &out), 0)
      << out;
  const std::string calls = read_file(d / "calls.txt");
  const std::string slurm = (d / "out" / "slurm").string();
  EXPECT_EQ(calls, "sbatch --parsable " + slurm + "/shards.sbatch\nsbatch --parsable " +
                       "--dependency=afterok:42 " + slurm + "/merge.sbatch\n");
  expect_has(out, "slurm: shards: job 42 (sbatch " + slurm + "/shards.sbatch: --array=0-3)");
  expect_has(out,
             "slurm: merge: job 43 (sbatch --dependency=afterok:42 " + slurm + "/merge.sbatch)");
  EXPECT_EQ(out.find(" points, "), std::string::npos) << "computed: " << out;

  const std::string shards = read_file(d / "out" / "slurm" / "shards.sbatch");
  for (const std::string& line : std::vector<std::string>{
           "#SBATCH --array=0-3\n", "#SBATCH --partition=gpu-a.1\n", "#SBATCH --cpus-per-task=1\n",
           "#SBATCH --chdir=" + fs::canonical(d).string() + "\n",
           "#SBATCH --output=" + slurm + "/shard_%A_%a.log\n",
           " sweep '" + kSweepCase + "' '--sweep' 'fig4_alpha_beta' '--models' 'analytic,beam' " +
               "'--mesh' 'default' '--threads' '1' --shard \"${SLURM_ARRAY_TASK_ID}/4\" --out " +
               "'out/parts/'\"${SLURM_ARRAY_TASK_ID}\"\n"})
    expect_has(shards, line);
  const std::string merge = read_file(d / "out" / "slurm" / "merge.sbatch");
  expect_has(merge, "#SBATCH --output=" + slurm + "/merge_%j.log\n");
  expect_has(merge,
             " sweep --merge 'out/parts/'*/'zhang2018_2rpu2spr_home_sweep_fig4_alpha_beta_part'*"
             "'of4' --threads 1 --out 'out'\n");
  EXPECT_TRUE(fs::exists(d / "out" / "slurm" / ".stiffx-output"));  // a folder stiffx made
  fs::remove_all(d);
}

TEST(CliSlurm, BadSlurmOptionsAreRefusedBeforeAnythingIsWrittenOrSubmitted) {
  const fs::path d = scratch_dir("slurm_bad");
  write_fake_slurm(d);
  fs::create_directories(d / "empty");
  const std::string path = fake_path(d);
  const std::string no_sbatch = "PATH='" + (d / "empty").string() + "'";
  struct Bad {
    std::string env, args, message;
  };
  const std::vector<Bad> bad = {
      {path, "--slurm 1", "error: --slurm: expected a shard count from 2 to 1000"},
      {path, "--slurm 0", "error: --slurm: expected a shard count from 2 to 1000"},
      {path, "--slurm 1001", "error: --slurm: expected a shard count from 2 to 1000"},
      {path, "--slurm four", "Could not convert: --slurm = four"},
      {path, "--partition debug", "error: --partition: only with --slurm N"},
      {path, "--slurm 4 --partition ''", "error: --partition: expected a Slurm partition name"},
      {path, "--slurm 4 --partition 'a;b'", "error: --partition: expected a Slurm partition name"},
      {path, "--slurm 4 --shard 0/4", "error: --slurm: submits the shards and their merge itself"},
      {path, "--slurm 4 --out 'a b'", "error: --out: a --slurm sweep's paths hold no whitespace"},
      {path, "--slurm 4 --out 'a%b'", "error: --out: a --slurm sweep's paths hold no whitespace"},
      {path, "--slurm 4 --sweep nosuch",
       "error: --sweep: zhang2018_2rpu2spr_home has no sweep 'nosuch'"},
      {no_sbatch, "--slurm 4", "error: --slurm: sbatch is not on PATH"},
  };
  for (const Bad& b : bad) {
    std::string out;
    const bool has_out = b.args.find("--out") != std::string::npos;
    EXPECT_EQ(run_with_env(b.env, kSweep + " " + b.args + (has_out ? "" : " --out out"), d, &out),
              2)
        << b.args << out;
    expect_has(out, b.message);
    EXPECT_FALSE(fs::exists(d / "out" / "slurm")) << b.args;
    EXPECT_FALSE(fs::exists(d / "a b") || fs::exists(d / "a%b")) << b.args;
    EXPECT_FALSE(fs::exists(d / "calls.txt")) << b.args << ": submitted";
  }
  std::string out;
  EXPECT_EQ(run_with_env(path, "sweep --merge parts --slurm 4 --out out", d, &out), 2) << out;
  expect_has(out, "error: --slurm: submits the shards and their merge itself");
  fs::remove_all(d);
}

TEST(CliSlurm, ARefusedSubmissionLeavesNoScriptsAndCancelsTheShardsOfARefusedMerge) {
  const fs::path d = scratch_dir("slurm_refused");
  write_fake_slurm(d);
  std::string out;
  EXPECT_EQ(run_with_env(fake_path(d) + " FAKE_SBATCH_REFUSE=shards",
                         kSweep + " --slurm 4 --out out", d, &out),
            1)
      << out;
  expect_has(out, "sbatch: error: invalid partition name specified");
  expect_has(out, "error: --slurm: sbatch ");
  EXPECT_FALSE(fs::exists(d / "out" / "slurm"));
  fs::remove(d / "calls.txt");

  EXPECT_EQ(run_with_env(fake_path(d) + " FAKE_SBATCH_REFUSE=merge",
                         kSweep + " --slurm 4 --out out", d, &out),
            1)
      << out;
  expect_has(out, "sbatch: error: merge refused");
  expect_has(out, "error: --slurm: the shards (job 42) were cancelled");
  expect_has(read_file(d / "calls.txt"), "scancel 42\n");
  EXPECT_FALSE(fs::exists(d / "out" / "slurm"));
  fs::remove_all(d);
}
