// Messages: every option and output path is checked before any computation, the same
// way in every subcommand (crossval/apps/cli_checks): each bad input below is refused with a
// clear message and a non-zero exit, and nothing is computed.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tests/crossval/cli_run.hpp"

namespace fs = std::filesystem;
using namespace stiffx::crossval::test_support;

namespace {

const std::string kSmall = kCaseDir + "zhang2018_2rpu_spr_home.yaml";
const std::string kSweepCase = kCaseDir + "zhang2018_2rpu2spr_home.yaml";

// Nothing was computed: no model's progress line, no sweep summary.
void expect_nothing_computed(const std::string& out) {
  for (const char* s : {"analytic model", "beam FE model", "solid FE model", " points, ", "→"})
    EXPECT_EQ(out.find(s), std::string::npos) << "computed (" << s << "): " << out;
  EXPECT_EQ(out.find("internal"), std::string::npos) << out;
}

}  // namespace

TEST(CliValidation, UnknownSweepNameAmongKnownOnesIsRefused) {
  const fs::path d = scratch_dir("val_sweepname");
  std::string out;
  EXPECT_EQ(run_stiffx("sweep '" + kSweepCase +
                           "' --sweep fig6_7_eigenvalues_vs_height --sweep nosuch --out out",
                       d, &out),
            2)
      << out;
  EXPECT_NE(out.find("error: --sweep: zhang2018_2rpu2spr_home has no sweep 'nosuch' (it has "),
            std::string::npos)
      << out;
  expect_nothing_computed(out);
  fs::remove_all(d);
}

TEST(CliValidation, SweepRefusesTheModelListsRunRefuses) {
  const fs::path d = scratch_dir("val_models");
  std::string out;
  for (const std::string m : {"''", "beam,beam", "beam,,analytic", "nosuch", "paper_matrix"}) {
    EXPECT_EQ(run_stiffx("sweep '" + kSweepCase + "' --models " + m + " --out out", d, &out), 2)
        << m << out;
    EXPECT_NE(out.find("error: --models: "), std::string::npos) << m << out;
    expect_nothing_computed(out);
    if (m == "paper_matrix") continue;  // a model of `run`, not of a sweep
    EXPECT_EQ(run_stiffx("run '" + kSmall + "' --models " + m + " --out out", d, &out), 2)
        << m << out;
    EXPECT_NE(out.find("error: --models: "), std::string::npos) << m << out;
  }
  fs::remove_all(d);
}

TEST(CliValidation, ModesAboveTheStatedMaximumAreRefusedWithTheReason) {
  const fs::path d = scratch_dir("val_modes");
  std::string out;
  EXPECT_EQ(run_stiffx("run '" + kSmall + "' --modes 500 --out out", d, &out), 2) << out;
  EXPECT_NE(out.find("error: --modes: expected at most 100 natural modes, found 500 (modes "),
            std::string::npos)
      << out;
  expect_nothing_computed(out);
  fs::remove_all(d);
}

TEST(CliValidation, FileOrUnwritableOutIsRefusedBeforeTheSweepComputes) {
  const fs::path d = scratch_dir("val_sweepout");
  std::ofstream(d / "afile") << "x";
  std::string out;
  const std::string sweep = "sweep '" + kSweepCase + "' --sweep fig6_7_eigenvalues_vs_height";
  EXPECT_EQ(run_stiffx(sweep + " --out afile", d, &out), 2) << out;
  EXPECT_NE(out.find("error: --out: expected a directory, found a file"), std::string::npos) << out;
  expect_nothing_computed(out);
  EXPECT_EQ(run_stiffx(sweep + " --out /proc/stiffx_out", d, &out), 2) << out;
  EXPECT_NE(out.find("error: --out: cannot create"), std::string::npos) << out;
  expect_nothing_computed(out);
  EXPECT_EQ(run_stiffx("export '" + kSmall + "' --format msh --out afile", d, &out), 2) << out;
  EXPECT_NE(out.find("error: --out: expected a directory, found a file"), std::string::npos) << out;
  expect_nothing_computed(out);
  fs::remove_all(d);
}

TEST(CliValidation, BadMaxMemoryIsRefusedBySweepAsByRun) {
  const fs::path d = scratch_dir("val_maxmem");
  std::string out;
  EXPECT_EQ(run_stiffx("sweep '" + kSweepCase + "' --max-memory nan --out out", d, &out), 2) << out;
  EXPECT_NE(out.find("error: --max-memory: expected a non-negative number of GB"),
            std::string::npos)
      << out;
  EXPECT_EQ(run_stiffx("run '" + kSmall + "' --max-memory nan --out out", d, &out), 2) << out;
  EXPECT_NE(out.find("error: --max-memory: expected a non-negative number of GB"),
            std::string::npos)
      << out;
  fs::remove_all(d);
}

TEST(CliValidation, CompareBlockWithAMissingFileOrWithItselfIsRefusedUpFront) {
  const fs::path d = scratch_dir("val_compare");
  const std::string text = read_file(kCaseDir + "gu2020_type1_4_2prr.yaml");
  // The other case its sweep checks name, beside it.
  fs::copy_file(kCaseDir + "gu2020_type2_4_2rpr.yaml", d / "gu2020_type2_4_2rpr.yaml");
  const std::string with = "with: gu2020_type2_4_2rpr.yaml";
  ASSERT_NE(text.find(with), std::string::npos);
  struct Bad {
    std::string to, message;
  };
  for (const Bad& b : {Bad{"with: nosuch.yaml", "nosuch.yaml is not a file"},
                       Bad{"with: self.yaml", "compares the case with itself"}}) {
    std::string t = text;
    t.replace(t.find(with), with.size(), b.to);
    std::ofstream(d / "self.yaml") << t;
    std::string out;
    EXPECT_EQ(run_stiffx("run self.yaml --out out --models analytic", d, &out), 2) << out;
    EXPECT_NE(out.find("compare 'gu2020_type1_vs_type2': "), std::string::npos) << out;
    EXPECT_NE(out.find(b.message), std::string::npos) << out;
    expect_nothing_computed(out);
  }
  fs::remove_all(d);
}

TEST(CliValidation, JunitPathInAMissingFolderOrAFolderIsRefusedBeforeTheChecksRun) {
  const fs::path d = scratch_dir("val_junit");
  fs::create_directories(d / "adir");
  std::string out;
  EXPECT_EQ(run_stiffx("check '" + kSmall + "' --junit nodir/j.xml", d, &out), 2) << out;
  EXPECT_NE(out.find("error: --junit: no directory nodir"), std::string::npos) << out;
  expect_nothing_computed(out);
  EXPECT_EQ(run_stiffx("check '" + kSmall + "' --junit adir", d, &out), 2) << out;
  EXPECT_NE(out.find("error: --junit: expected a file, found a directory"), std::string::npos)
      << out;
  expect_nothing_computed(out);
  fs::remove_all(d);
}

TEST(CliValidation, SweepCheckAgainstAMissingOtherCaseIsRefusedBeforeTheSweepComputes) {
  // The case's less_than_other checks name zhang2018_2rpu2spr_home.yaml beside it: alone in a
  // folder, the comparison could only fail after the whole sweep.
  const fs::path d = scratch_dir("val_other");
  fs::copy_file(kSmall, d / "lone.yaml");
  std::string out;
  EXPECT_EQ(run_stiffx("sweep lone.yaml --sweep fig8_alpha_beta --out out", d, &out), 2) << out;
  EXPECT_NE(out.find("check 'fig8_eig_max_below_redundant': the other case does not load"),
            std::string::npos)
      << out;
  expect_nothing_computed(out);
  fs::remove_all(d);
}

TEST(CliValidation, MainJobRefusesABrokenSweepBeforeItsFirstCaseRuns) {
  // `stiffx` alone runs ./cases/*.yaml; this case's sweep checks name a case that is not there.
  const fs::path d = scratch_dir("val_mainjob");
  fs::create_directories(d / "cases");
  fs::copy_file(kSmall, d / "cases" / "zhang2018_2rpu_spr_home.yaml");
  std::string out;
  EXPECT_EQ(run_stiffx("", d, &out), 2) << out;
  EXPECT_NE(out.find("the other case does not load"), std::string::npos) << out;
  expect_nothing_computed(out);
  EXPECT_FALSE(fs::exists(d / "out" / "zhang2018_2rpu_spr_home"));
  fs::remove_all(d);
}

TEST(CliValidation, ModesAModelCannotGiveFailTheCaseInsteadOfExitZero) {
  // The beam model of zhang2018_2rpu2spr_home has 92 reduced dofs that carry mass: 100 modes
  // (within the maximum) cannot be had, which fails the case (it ended "not available", exit 0).
  const fs::path d = scratch_dir("val_modes_fail");
  std::string out;
  EXPECT_EQ(run_stiffx("run '" + kSweepCase +
                           "' --models analytic,beam --modes 100 --mesh quick --convergence 0 "
                           "--out out",
                       d, &out),
            1)
      << out;
  EXPECT_NE(out.find("beam modes at pose 'home': "), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(d / "out" / "zhang2018_2rpu2spr_home"));
  fs::remove_all(d);
}

// `stiffx` alone outside a folder with cases/ prints the help and exits 2 (a bad command line),
// writing nothing: it no longer runs the compiled-in cases into ./out from any folder.
TEST(CliValidation, BareStiffxOutsideAFolderWithCasesPrintsHelpAndWritesNothing) {
  const fs::path d = scratch_dir("val_bare");
  std::string out;
  EXPECT_EQ(run_stiffx("", d, &out), 2) << out;
  EXPECT_NE(out.find("Subcommands:"), std::string::npos) << out;
  EXPECT_NE(out.find("error: no cases/ folder here"), std::string::npos) << out;
  EXPECT_NE(out.find("stiffx all"), std::string::npos) << out;
  expect_nothing_computed(out);
  EXPECT_FALSE(fs::exists(d / "out")) << "an output folder was written";
  fs::remove_all(d);
}
