// Input validation (docs/architecture.md, "Input validation"): the command line refuses bad options
// before running, an interrupted or failing run leaves nothing behind and keeps the previous
// output, and a full disk fails the run.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/mount.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

#include "tests/crossval/cli_run.hpp"
#include "tests/crossval/test_files.hpp"

using stiffx::crossval::test_support::run_stiffx;
using stiffx::test::read_file;

namespace fs = std::filesystem;

namespace {

const std::string kCases = std::string(STIFFX_SOURCE_DIR) + "/cases/";
const std::string kSmall = kCases + "zhang2018_2rpu_spr_home.yaml";

fs::path scratch(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("stiffx_faults_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

/// Entries of `dir` whose name contains ".tmp." or ".old." (leftovers of a run).
std::vector<std::string> leftovers(const fs::path& dir) {
  std::vector<std::string> out;
  if (!fs::exists(dir)) return out;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    if (n.find(".tmp.") != std::string::npos || n.find(".old.") != std::string::npos)
      out.push_back(n);
  }
  return out;
}

/// Starts `stiffx run CASE --out out --models analytic,beam --mesh quick --convergence 0` in
/// `dir` with its output discarded, and returns its pid (-1 if fork failed).
pid_t spawn_quick_run(const fs::path& dir, const std::string& case_file) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (::chdir(dir.c_str()) != 0) ::_exit(126);
    const int fd = ::open("/dev/null", O_WRONLY);
    ::dup2(fd, 1);
    ::dup2(fd, 2);
    ::execl(STIFFX_BIN, STIFFX_BIN, "run", case_file.c_str(), "--out", "out", "--models",
            "analytic,beam", "--mesh", "quick", "--convergence", "0", (char*)nullptr);
    ::_exit(127);
  }
  return pid;
}

}  // namespace

TEST(CliFaults, EmptyOnlyCommasOrRepeatedModelListIsABadCommandLine) {
  const fs::path d = scratch("models");
  std::string out;
  for (const std::string m : {"''", "',,,'", "beam,beam", "beam,,solid"}) {
    EXPECT_EQ(run_stiffx("run '" + kSmall + "' --out out --models " + m, d, &out), 2) << m << out;
    EXPECT_NE(out.find("error: --models: expected"), std::string::npos) << out;
  }
  EXPECT_FALSE(fs::exists(d / "out" / "zhang2018_2rpu_spr_home"));
}

TEST(CliFaults, NanConvergenceRatioIsABadCommandLine) {
  const fs::path d = scratch("ratio");
  std::string out;
  EXPECT_EQ(run_stiffx("run '" + kSmall + "' --out out --convergence-ratio nan", d, &out), 2)
      << out;
  EXPECT_NE(out.find("--convergence-ratio"), std::string::npos) << out;
}

TEST(CliFaults, OutputThatIsAFileIsRefusedBeforeAnyCaseRuns) {
  const fs::path d = scratch("outfile");
  std::ofstream(d / "afile") << "x";
  std::string out;
  EXPECT_EQ(run_stiffx("run '" + kSmall + "' --out afile --models analytic", d, &out), 2) << out;
  EXPECT_NE(out.find("expected a directory, found a file"), std::string::npos) << out;
  EXPECT_EQ(out.find("internal error"), std::string::npos) << out;
  EXPECT_EQ(out.find("analytic model"), std::string::npos) << "a case ran: " << out;
}

TEST(CliFaults, UnwritableOutputIsRefusedWithoutInternalError) {
  const fs::path d = scratch("outro");
  std::string out;
  EXPECT_EQ(run_stiffx("run '" + kSmall + "' --out /proc/stiffx_out --models analytic", d, &out), 2)
      << out;
  EXPECT_NE(out.find("error: --out: "), std::string::npos) << out;
  EXPECT_EQ(out.find("internal error"), std::string::npos) << out;
}

TEST(CliFaults, CheckOnACaseWithoutChecksExitsOneUnlessAllowed) {
  const fs::path d = scratch("nochecks");
  std::string t = read_file(kSmall);
  t = t.substr(0, t.find("\nchecks:")) + "\n";
  std::ofstream(d / "nochecks.yaml") << t;
  std::string out;
  EXPECT_EQ(run_stiffx("check nochecks.yaml --junit j.xml", d, &out), 1) << out;
  EXPECT_NE(out.find("no checks were evaluated"), std::string::npos) << out;
  EXPECT_EQ(run_stiffx("check nochecks.yaml --allow-no-checks", d, &out), 0) << out;
}

TEST(CliFaults, TwoCasesWithOneOutputFolderAreRefusedBeforeAnythingRuns) {
  const fs::path d = scratch("samename");
  fs::copy_file(kSmall, d / "copy.yaml");
  std::string out;
  EXPECT_EQ(run_stiffx("run '" + kSmall + "' copy.yaml --out out --models analytic", d, &out), 2)
      << out;
  EXPECT_NE(out.find("both write the output folder 'zhang2018_2rpu_spr_home'"), std::string::npos)
      << out;
  EXPECT_EQ(out.find("analytic model"), std::string::npos) << "a case ran: " << out;
  EXPECT_FALSE(fs::exists(d / "out" / "zhang2018_2rpu_spr_home"));
}

TEST(CliFaults, StaleStagingFolderOfADeadProcessIsSweptAndALiveOneIsKept) {
  const fs::path d = scratch("sweep");
  // A leftover is recognised by the marker stiffx writes into its folders, not by
  // its name: the marked folders of dead processes go, the live one and unmarked ones stay.
  const auto mark = [](const fs::path& dir) {
    fs::create_directories(dir);
    std::ofstream(dir / ".stiffx-output")
        << "stiffx output folder: stiffx removes or replaces only folders that hold this file\n";
  };
  // pid_max is at most 2^22 on Linux: 4999999 names no process.
  mark(d / "out" / ".zhang2018_2rpu_spr_home.tmp.4999999");
  std::ofstream(d / "out" / ".zhang2018_2rpu_spr_home.tmp.4999999" / "results.json") << "{}";
  mark(d / "out" / ".cmp.md.tmp.4999998");  // write_file_atomic's folder
  std::ofstream(d / "out" / ".cmp.md.tmp.4999998" / "cmp.md") << "x";
  fs::create_directories(d / "out" / ".unmarked.tmp.4999997");
  const std::string live = ".other.tmp." + std::to_string(::getpid());
  mark(d / "out" / live);
  std::string out;
  EXPECT_EQ(run_stiffx("run '" + kSmall + "' --out out --models analytic", d, &out), 0) << out;
  EXPECT_NE(out.find("left by an interrupted run"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(d / "out" / ".zhang2018_2rpu_spr_home.tmp.4999999"));
  EXPECT_FALSE(fs::exists(d / "out" / ".cmp.md.tmp.4999998"));
  EXPECT_TRUE(fs::exists(d / "out" / ".unmarked.tmp.4999997")) << "an unmarked folder was removed";
  EXPECT_TRUE(fs::exists(d / "out" / live)) << "a live process's staging folder was removed";
}

// SIGINT at several stages (loading, the models, the writers) leaves no staging folder and the
// previous output as it was. The writing stage is hit by polling for the staging folder.
TEST(CliFaults, SigintAtEveryStageLeavesNothingBehindAndKeepsThePreviousOutput) {
  const fs::path d = scratch("sigint");
  const std::string case_file = kCases + "stewart_6sps.yaml";
  std::string out;
  const std::string args =
      "run '" + case_file + "' --out out --models analytic,beam --mesh quick --convergence 0";
  ASSERT_EQ(run_stiffx(args, d, &out), 0) << out;
  const fs::path prev = d / "out" / "stewart_6sps" / "results.json";
  const std::string before = read_file(prev);
  ASSERT_FALSE(before.empty());
  // Delays after the start [s]: while loading (0), during the models (0.2, 0.5), and -1 = as
  // soon as the staging folder exists (while writing).
  int n_signalled = 0, n_signalled_writing = 0;
  for (double delay : {0.0, 0.2, 0.5, -1.0, -1.0, -1.0}) {
    const pid_t pid = spawn_quick_run(d, case_file);
    ASSERT_GE(pid, 0);
    const auto t0 = std::chrono::steady_clock::now();
    if (delay >= 0) {
      std::this_thread::sleep_for(std::chrono::duration<double>(delay));
    } else {
      const fs::path staging = d / "out" / (".stewart_6sps.tmp." + std::to_string(pid));
      while (!fs::exists(staging) &&
             std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60))
        std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
    ::kill(pid, SIGINT);
    int status = 0;
    ::waitpid(pid, &status, 0);
    // Killed by SIGINT, or finished before it arrived (then it exited 0 with a new output).
    const bool by_signal = WIFSIGNALED(status) && WTERMSIG(status) == SIGINT;
    n_signalled += by_signal ? 1 : 0;
    if (delay < 0) n_signalled_writing += by_signal ? 1 : 0;
    EXPECT_TRUE(by_signal || (WIFEXITED(status) && WEXITSTATUS(status) == 0))
        << "delay " << delay << " status " << status;
    EXPECT_TRUE(leftovers(d / "out").empty())
        << "delay " << delay << ": " << ::testing::PrintToString(leftovers(d / "out"));
    // The previous output is intact (a finished run writes the same results: byte-identical).
    EXPECT_EQ(read_file(prev), before) << "delay " << delay;
  }
  // The signal must have interrupted runs, at least one of them while writing (a run takes
  // about 1 s and writing about 0.1 s of it; the staging folder is polled every 0.2 ms).
  EXPECT_GE(n_signalled, 4);
  EXPECT_GE(n_signalled_writing, 1);
  std::cout << "[sigint] " << n_signalled << " of 6 runs interrupted, " << n_signalled_writing
            << " of 3 while writing\n";
}

// A process-directed SIGINT may be delivered to any thread that does not block it; stiffx has
// OpenBLAS, TBB and OpenMP threads besides the main one. Here the signal goes to a thread other
// than the main one, as soon as the staging folder exists, while the main thread goes on writing
// and swapping: the output swap must still be all or nothing, with nothing left behind.
TEST(CliFaults, SigintOnAWorkerThreadWhileWritingLeavesNothingBehindAndKeepsThePreviousOutput) {
  const fs::path d = scratch("sigint_thread");
  const std::string case_file = kCases + "stewart_6sps.yaml";
  std::string out;
  ASSERT_EQ(run_stiffx("run '" + case_file +
                           "' --out out --models analytic,beam --mesh quick "
                           "--convergence 0",
                       d, &out),
            0)
      << out;
  const fs::path prev = d / "out" / "stewart_6sps" / "results.json";
  const std::string before = read_file(prev);
  ASSERT_FALSE(before.empty());
  int n_on_worker = 0;
  for (int run = 0; run < 5; ++run) {
    const pid_t pid = spawn_quick_run(d, case_file);
    ASSERT_GE(pid, 0);
    const auto t0 = std::chrono::steady_clock::now();
    const fs::path staging = d / "out" / (".stewart_6sps.tmp." + std::to_string(pid));
    while (!fs::exists(staging) && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60))
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    // The first thread of /proc/<pid>/task that is not the main thread (tid == pid).
    pid_t worker = 0;
    std::error_code ec;
    for (fs::directory_iterator it("/proc/" + std::to_string(pid) + "/task", ec), end;
         !ec && it != end; it.increment(ec)) {
      const pid_t tid = static_cast<pid_t>(std::stol(it->path().filename().string()));
      if (tid != pid) {
        worker = tid;
        break;
      }
    }
    if (worker != 0 && ::syscall(SYS_tgkill, pid, worker, SIGINT) == 0)
      ++n_on_worker;
    else
      ::kill(pid, SIGINT);  // the run already ended its threads: any delivery will do
    int status = 0;
    ::waitpid(pid, &status, 0);
    const bool by_signal = WIFSIGNALED(status) && WTERMSIG(status) == SIGINT;
    EXPECT_TRUE(by_signal || (WIFEXITED(status) && WEXITSTATUS(status) == 0))
        << "run " << run << " status " << status;
    EXPECT_TRUE(leftovers(d / "out").empty())
        << "run " << run << ": " << ::testing::PrintToString(leftovers(d / "out"));
    EXPECT_EQ(read_file(prev), before) << "run " << run;
  }
  // stiffx has several threads while it writes (measured: 5), so the signal reaches a worker.
  EXPECT_GE(n_on_worker, 3);
  std::cout << "[sigint-thread] " << n_on_worker << " of 5 signals sent to a worker thread\n";
}

// A full disk while writing: the run exits 1 and the previous output stays. A 2 MiB tmpfs
// (root, as the README's commands run) holds the previous output and a filler leaving 64 kB free.
TEST(CliFaults, DiskFullWhileWritingExitsOneAndKeepsThePreviousOutput) {
  const fs::path d = scratch("diskfull");
  const fs::path mnt = d / "mnt";
  fs::create_directories(mnt);
  // The README's commands run as root, so the full disk is always made; a skip could never fail.
  ASSERT_EQ(::geteuid(), 0u) << "needs root (the README's test command runs as root)";
  ASSERT_EQ(::mount("tmpfs", mnt.c_str(), "tmpfs", 0, "size=2m"), 0) << "cannot mount a tmpfs";
  std::string out;
  const std::string args =
      "run '" + kSmall + "' --out mnt/out --models analytic,beam --mesh quick --convergence 0";
  const int rc1 = run_stiffx(args, d, &out);
  if (rc1 == 0) {
    const fs::path prev = mnt / "out" / "zhang2018_2rpu_spr_home" / "results.json";
    const std::string before = read_file(prev);
    // Fill the file system up to 64 kB free.
    {
      std::ofstream filler(mnt / "filler", std::ios::binary);
      const std::string block(4096, 'x');
      while (fs::space(mnt).available > 64 * 1024 && filler.write(block.data(), block.size())) {
        filler.flush();
      }
    }
    EXPECT_EQ(run_stiffx(args, d, &out), 1) << out;
    EXPECT_NE(out.find("error: "), std::string::npos) << out;
    EXPECT_EQ(out.find("internal error"), std::string::npos) << out;
    EXPECT_EQ(read_file(prev), before);
    EXPECT_TRUE(leftovers(mnt / "out").empty()) << ::testing::PrintToString(leftovers(mnt / "out"));
  } else {
    ADD_FAILURE() << "the first run did not fit in 2 MiB: " << out;
  }
  ::umount(mnt.c_str());
}
