// `stiffx compare-ccx` (crossval/apps/compare_ccx_command.cpp): CalculiX run on the deck stiffx
// exports, its compliance read from the two printed reference nodes and compared with stiffx's.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/crossval/cli_run.hpp"
#include "tests/crossval/test_files.hpp"

using stiffx::crossval::test_support::run_stiffx;
using stiffx::test::read_file;
namespace fs = std::filesystem;

namespace {

const std::string kZhang = std::string(STIFFX_SOURCE_DIR) + "/cases/zhang2018_2rpu_spr_home.yaml";

fs::path scratch(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("stiffx_cmpccx_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// The export folder of Zhang's 3-leg case at the quick mesh (one solid build per test).
fs::path exported(const fs::path& d, const std::string& extra = "") {
  std::string out;
  EXPECT_EQ(
      run_stiffx("export '" + kZhang + "' --format inp --mesh quick --out ex" + extra, d, &out), 0)
      << out;
  return d / "ex" / "zhang2018_2rpu_spr_home_export";
}

}  // namespace

// ccx on the exported deck reproduces stiffx's solid C to the .dat's print precision: 7 significant
// digits round an entry by ≤ 5e-7 of itself, so on the scale sqrt(C_ii C_jj) the bound 1e-6 holds
// (measured 4.2e-7). The deck prints two nodes per step, not the whole mesh.
TEST(CompareCcx, CalculixOnTheExportedZhangDeckAgreesToThePrintPrecision) {
  const fs::path d = scratch("agree");
  const fs::path ex = exported(d);
  std::string out;
  ASSERT_EQ(run_stiffx("compare-ccx '" + ex.string() + "' --run", d, &out), 0) << out;
  EXPECT_NE(out.find(": PASS"), std::string::npos) << out;
  const std::string inp = read_file(ex / "model.inp");
  EXPECT_NE(inp.find("*NSET, NSET=NREF\n"), std::string::npos);
  EXPECT_NE(inp.find("*NODE PRINT, NSET=NREFALL"), std::string::npos);
  EXPECT_EQ(inp.find("*NODE PRINT, NSET=NALLMODEL"), std::string::npos);
  EXPECT_NE(inp.find("** step 6: load case 'Mz'"), std::string::npos);
  EXPECT_LT(fs::file_size(ex / "model.dat"), 10000u);  // was 3.7 MB with every node printed
  // The printed worst deviation.
  const auto at = out.find("\nmax deviation ");
  ASSERT_NE(at, std::string::npos) << out;
  EXPECT_LE(std::stod(out.substr(at + 15)), 1e-6) << out;
  fs::remove_all(d);
}

// The comparison can fail: stiffx's C in the sidecar changed by 1e-4 in one entry makes
// compare-ccx exit 1 with FAIL (the .dat from the first run is reused, no --run).
TEST(CompareCcx, AChangedStiffxComplianceMakesTheComparisonFail) {
  const fs::path d = scratch("fail");
  const fs::path ex = exported(d);
  std::string out;
  ASSERT_EQ(run_stiffx("compare-ccx '" + ex.string() + "' --run", d, &out), 0) << out;
  nlohmann::json j = nlohmann::json::parse(read_file(ex / "model.stiffx.json"));
  j["C"][0][0] = j["C"][0][0].get<double>() * (1 + 1e-4);
  std::ofstream(ex / "model.stiffx.json") << j.dump(2);
  EXPECT_EQ(run_stiffx("compare-ccx '" + ex.string() + "'", d, &out), 1) << out;
  EXPECT_NE(out.find(": FAIL"), std::string::npos) << out;
  fs::remove_all(d);
}

// Bad input: a folder without a deck, without ccx's answer, or with a broken sidecar is an error
// naming what is missing and what was expected; no table is printed.
TEST(CompareCcx, MissingDeckResultsOrBrokenSidecarAreClearErrors) {
  const fs::path d = scratch("bad");
  std::string out;
  fs::create_directories(d / "empty");
  EXPECT_EQ(run_stiffx("compare-ccx empty", d, &out), 1) << out;
  EXPECT_NE(out.find("no model.inp in 'empty'"), std::string::npos) << out;
  EXPECT_EQ(run_stiffx("compare-ccx nosuchdir", d, &out), 2) << out;
  const fs::path ex = exported(d, " --frd");
  EXPECT_NE(read_file(ex / "model.inp").find("*NODE FILE\nU\n*EL FILE\nS\n"), std::string::npos);
  EXPECT_EQ(run_stiffx("compare-ccx '" + ex.string() + "'", d, &out), 1) << out;
  EXPECT_NE(out.find("no model.dat"), std::string::npos) << out;
  EXPECT_NE(out.find("--run"), std::string::npos) << out;
  nlohmann::json j = nlohmann::json::parse(read_file(ex / "model.stiffx.json"));
  j["C"].erase(5);
  std::ofstream(ex / "model.stiffx.json") << j.dump(2);
  std::ofstream(ex / "model.dat") << "\n";
  EXPECT_EQ(run_stiffx("compare-ccx '" + ex.string() + "'", d, &out), 1) << out;
  EXPECT_NE(out.find("field 'C': expected 6 rows of 6 numbers"), std::string::npos) << out;
  EXPECT_EQ(out.find("| dof |"), std::string::npos) << out;
  fs::remove_all(d);
}
