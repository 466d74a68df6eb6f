// Lost data: stiffx removes or replaces only folders it made (they hold its marker),
// in every subcommand and at the --out given; a file in the way of an output folder is an error.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "crossval/output/output_dir.hpp"
#include "tests/crossval/cli_run.hpp"

namespace fs = std::filesystem;
using namespace stiffx::crossval::test_support;
using stiffx::crossval::kOutputMarker;

namespace {

const std::string kSmall = kCaseDir + "zhang2018_2rpu_spr_home.yaml";
// A three-point analytic sweep declared on the command line (zhang2018_2rpu_spr_home).
const std::string kTinySweep =
    "sweep '" + kSmall +
    "' --define '{name: g, grid: {alpha: [-10, 10, 3]}, fixed: {z: 853}}' --models analytic";

// A user's folder whose name looks like a leftover of a dead process, with a file in it.
void make_user_folders(const fs::path& out) {
  for (const char* n : {"notes.tmp.999999", ".notes.tmp.999999", ".notes.old.999999"}) {
    fs::create_directories(out / n);
    std::ofstream(out / n / "mine.txt") << "my notes";
  }
}

void expect_user_folders(const fs::path& out, const std::string& after) {
  for (const char* n : {"notes.tmp.999999", ".notes.tmp.999999", ".notes.old.999999"})
    EXPECT_EQ(read_file(out / n / "mine.txt"), "my notes") << n << " after " << after;
}

}  // namespace

TEST(OutputOwnership, FolderNamedLikeALeftoverSurvivesRunSweepAndExport) {
  const fs::path d = scratch_dir("own_notes");
  make_user_folders(d / "out");
  std::string out;
  ASSERT_EQ(run_stiffx("run '" + kSmall + "' --out out --models analytic", d, &out), 0) << out;
  expect_user_folders(d / "out", "run");
  ASSERT_EQ(run_stiffx(kTinySweep + " --out out", d, &out), 0) << out;
  expect_user_folders(d / "out", "sweep");
  ASSERT_EQ(run_stiffx("export '" + kSmall + "' --format msh --mesh quick --out out", d, &out), 0)
      << out;
  expect_user_folders(d / "out", "export");
  EXPECT_EQ(out.find("note: removed"), std::string::npos) << out;
  fs::remove_all(d);
}

TEST(OutputOwnership, MarkedLeftoverOfADeadProcessIsSweptByRunSweepAndExport) {
  const fs::path d = scratch_dir("own_stale");
  std::string out;
  // pid_max is at most 2^22 on Linux: 4999999 names no process.
  const fs::path stale = d / "x" / ".zhang2018_2rpu_spr_home_sweep_g.tmp.4999999";
  for (const std::string& cmd :
       {kTinySweep + " --out x", "run '" + kSmall + "' --out x --models analytic",
        "export '" + kSmall + "' --format msh --mesh quick --out x"}) {
    fs::create_directories(stale);
    mark_as_stiffx_folder(stale);
    std::ofstream(stale / "sweep.json") << "{}";
    ASSERT_EQ(run_stiffx(cmd, d, &out), 0) << out;
    EXPECT_FALSE(fs::exists(stale)) << cmd;
    EXPECT_NE(out.find("left by an interrupted run"), std::string::npos) << out;
  }
  fs::remove_all(d);
}

TEST(OutputOwnership, SweepPreparesTheOutGivenAndNotTheWorkingFolder) {
  const fs::path d = scratch_dir("own_sweep_out");
  std::string out;
  ASSERT_EQ(run_stiffx(kTinySweep + " --out elsewhere", d, &out), 0) << out;
  EXPECT_TRUE(fs::exists(d / "elsewhere" / "zhang2018_2rpu_spr_home_sweep_g" / "sweep.json"));
  EXPECT_FALSE(fs::exists(d / "out")) << "sweep prepared ./out";
  fs::remove_all(d);
}

TEST(OutputOwnership, FileInTheWayOfAnOutputFolderIsRefusedBeforeComputing) {
  const fs::path d = scratch_dir("own_file");
  fs::create_directories(d / "out");
  std::string out;
  struct Way {
    std::string args, folder;
  };
  for (const Way& w :
       {Way{"run '" + kSmall + "' --out out --models analytic", "zhang2018_2rpu_spr_home"},
        Way{kTinySweep + " --out out", "zhang2018_2rpu_spr_home_sweep_g"},
        Way{"export '" + kSmall + "' --format msh --mesh quick --out out",
            "zhang2018_2rpu_spr_home_export"}}) {
    std::ofstream(d / "out" / w.folder) << "a file of mine";
    EXPECT_EQ(run_stiffx(w.args, d, &out), 2) << w.args << "\n" << out;
    EXPECT_NE(out.find("is in the way of the output folder: it is a file"), std::string::npos)
        << out;
    EXPECT_EQ(out.find("analytic model"), std::string::npos) << "computed: " << out;
    EXPECT_EQ(out.find("solid FE model"), std::string::npos) << "computed: " << out;
    EXPECT_EQ(read_file(d / "out" / w.folder), "a file of mine");
  }
  fs::remove_all(d);
}

TEST(OutputOwnership, FolderStiffxDidNotWriteIsNotReplaced) {
  const fs::path d = scratch_dir("own_foreign");
  fs::create_directories(d / "out" / "zhang2018_2rpu_spr_home");
  std::ofstream(d / "out" / "zhang2018_2rpu_spr_home" / "thesis.tex") << "chapter 1";
  std::string out;
  EXPECT_EQ(run_stiffx("run '" + kSmall + "' --out out --models analytic", d, &out), 2) << out;
  EXPECT_NE(out.find("is a folder stiffx did not write"), std::string::npos) << out;
  EXPECT_EQ(read_file(d / "out" / "zhang2018_2rpu_spr_home" / "thesis.tex"), "chapter 1");
  // An unmarked output of an older stiffx (its kinds of files only) is replaced, as before.
  fs::remove(d / "out" / "zhang2018_2rpu_spr_home" / "thesis.tex");
  std::ofstream(d / "out" / "zhang2018_2rpu_spr_home" / "results.json") << "{}";
  std::ofstream(d / "out" / "zhang2018_2rpu_spr_home" / "report.md") << "old";
  ASSERT_EQ(run_stiffx("run '" + kSmall + "' --out out --models analytic", d, &out), 0) << out;
  EXPECT_NE(read_file(d / "out" / "zhang2018_2rpu_spr_home" / "results.json"), "{}");
  // Its own output it replaces, as before.
  fs::remove_all(d / "out" / "zhang2018_2rpu_spr_home");
  ASSERT_EQ(run_stiffx("run '" + kSmall + "' --out out --models analytic", d, &out), 0) << out;
  ASSERT_EQ(run_stiffx("run '" + kSmall + "' --out out --models analytic", d, &out), 0) << out;
  EXPECT_TRUE(fs::exists(d / "out" / "zhang2018_2rpu_spr_home" / "results.json"));
  fs::remove_all(d);
}

TEST(OutputOwnership, AtomicWriteLeavesOnlyTheFileAndReplacesItWhole) {
  const fs::path d = scratch_dir("own_atomic");
  stiffx::crossval::write_file_atomic((d / "page.md").string(), "one");
  stiffx::crossval::write_file_atomic((d / "page.md").string(), "two");
  EXPECT_EQ(read_file(d / "page.md"), "two");
  int n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(d)) ++n;
  EXPECT_EQ(n, 1) << "a temporary was left";
  fs::remove_all(d);
}

TEST(OutputOwnership, SweepFromAReadOnlyWorkingFolderWritesIntoTheWritableOut) {
  const fs::path d = scratch_dir("own_ro");
  const fs::path ro = d / "ro";
  fs::create_directories(ro);
  // The README's commands run as root, so the read-only folder is always made.
  ASSERT_EQ(::geteuid(), 0u) << "needs root (the README's test command runs as root)";
  ASSERT_EQ(::mount("tmpfs", ro.c_str(), "tmpfs", MS_RDONLY, "size=64k"), 0);
  const std::string cmd = "cd '" + ro.string() + "' && '" + STIFFX_BIN + "' " + kTinySweep +
                          " --out '" + (d / "x").string() + "' >'" + (d / "log.txt").string() +
                          "' 2>&1";
  const int rc = std::system(cmd.c_str());
  EXPECT_TRUE(WIFEXITED(rc) && WEXITSTATUS(rc) == 0) << read_file(d / "log.txt");
  EXPECT_TRUE(fs::exists(d / "x" / "zhang2018_2rpu_spr_home_sweep_g" / "sweep.json"));
  ::umount(ro.c_str());
  fs::remove_all(d);
}

// A SIGKILL cannot be handled: the staging folder of a sweep killed while writing stays, marked,
// and the next sweep into the same --out removes it (before the output marker only `run` did).
TEST(OutputOwnership, StagingFolderOfASigkilledSweepIsRemovedByTheNextSweep) {
  const fs::path d = scratch_dir("own_sigkill");
  const std::string grid =
      "{name: g, grid: {alpha: [-30, 30, 100], beta: [-30, 30, 100]}, "
      "fixed: {z: 853}}";
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (::chdir(d.c_str()) != 0) ::_exit(126);
    const int fd = ::open("/dev/null", O_WRONLY);
    ::dup2(fd, 1);
    ::dup2(fd, 2);
    ::execl(STIFFX_BIN, STIFFX_BIN, "sweep", kSmall.c_str(), "--define", grid.c_str(), "--models",
            "analytic", "--out", "out", (char*)nullptr);
    ::_exit(127);
  }
  ASSERT_GT(pid, 0);
  const fs::path staging =
      d / "out" / (".zhang2018_2rpu_spr_home_sweep_g.tmp." + std::to_string(pid));
  const auto t0 = std::chrono::steady_clock::now();
  while (!fs::exists(staging / kOutputMarker) &&
         std::chrono::steady_clock::now() - t0 < std::chrono::seconds(120))
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the sweep finished before it was killed";
  ASSERT_TRUE(fs::exists(staging)) << "no staging folder to sweep";
  std::string out;
  ASSERT_EQ(run_stiffx(kTinySweep + " --out out", d, &out), 0) << out;
  EXPECT_FALSE(fs::exists(staging)) << out;
  EXPECT_NE(out.find("note: removed " + std::string("out/") + staging.filename().string()),
            std::string::npos)
      << out;
  fs::remove_all(d);
}
