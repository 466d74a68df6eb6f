// The command line's self-description and installation: `stiffx --version` prints the identity
// the .vtu files and sweep parts carry, `--help` shows every option's default, and the install
// rule puts a working binary at <prefix>/bin/stiffx.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "crossval/sweep_digest.hpp"
#include "tests/crossval/cli_run.hpp"

namespace stiffx::crossval {
namespace {

namespace fs = std::filesystem;
using test_support::run_stiffx;

std::string expected_version() {
  return std::string("stiffx ") + stiffx_version() + "\ncommit " + stiffx_commit() + "\n";
}

TEST(CliVersion, VersionPrintsTheVersionAndCommitOfTheBuildAndExitsZero) {
  const fs::path d = test_support::scratch_dir("version");
  std::string out;
  EXPECT_EQ(run_stiffx("--version", d, &out), 0) << out;
  EXPECT_EQ(out, expected_version());
  EXPECT_FALSE(std::string(stiffx_commit()).empty());
  fs::remove_all(d);
}

TEST(CliVersion, HelpShowsTheDefaultOfEveryOptionThatHasOne) {
  const fs::path d = test_support::scratch_dir("help_defaults");
  std::string out;
  ASSERT_EQ(run_stiffx("run --help", d, &out), 0) << out;
  for (const char* s :
       {"(default: out)", "(default: analytic,beam,solid,paper_method,paper_matrix)",
        "(default: default)", "(default: 3)", "(default: 1.3)", "(default: the case's modal.modes",
        "(default: 80 %"})
    EXPECT_NE(out.find(s), std::string::npos) << s << "\n" << out;
  ASSERT_EQ(run_stiffx("check --help", d, &out), 0) << out;
  EXPECT_NE(out.find("mesh level (default: quick)"), std::string::npos) << out;
  ASSERT_EQ(run_stiffx("export --help", d, &out), 0) << out;
  EXPECT_NE(out.find("(default: out)"), std::string::npos) << out;
  EXPECT_NE(out.find("solid mesh level (default: default)"), std::string::npos) << out;
  ASSERT_EQ(run_stiffx("sweep --help", d, &out), 0) << out;
  for (const char* s :
       {"(default: analytic,paper_method,beam)", "one per core) (default: 0)", "(default: 1)"})
    EXPECT_NE(out.find(s), std::string::npos) << s << "\n" << out;
  EXPECT_EQ(out.find("(default: [])"), std::string::npos) << out;  // lists without a default
  fs::remove_all(d);
}

TEST(CliVersion, InstallPutsStiffxIntoThePrefixsBinAndTheInstalledBinaryRuns) {
  const fs::path d = test_support::scratch_dir("install");
  const std::string cmd = "'" + std::string(STIFFX_CMAKE) + "' --install '" + STIFFX_BUILD_DIR +
                          "' --prefix '" + (d / "prefix").string() + "' --component stiffx >'" +
                          (d / "install.log").string() + "' 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << test_support::read_file(d / "install.log");
  const fs::path bin = d / "prefix" / "bin" / "stiffx";
  ASSERT_TRUE(fs::exists(bin)) << test_support::read_file(d / "install.log");
  const std::string run = "'" + bin.string() + "' --version >'" + (d / "v.txt").string() + "'";
  ASSERT_EQ(std::system(run.c_str()), 0);
  EXPECT_EQ(test_support::read_file(d / "v.txt"), expected_version());
  fs::remove_all(d);
}

}  // namespace
}  // namespace stiffx::crossval
