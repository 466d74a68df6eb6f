// The stiffx command line: check gating, atomic outputs, mechanism and input errors, VTK files.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include "core/dof_names.hpp"
#include "tests/crossval/cli_run.hpp"
#include "tests/crossval/test_files.hpp"

using stiffx::crossval::test_support::run_stiffx;
using stiffx::test::read_file;

namespace fs = std::filesystem;

namespace {

const std::string kCases = std::string(STIFFX_SOURCE_DIR) + "/cases/";

/// A fresh scratch directory per test.
fs::path scratch(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("stiffx_cli_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

/// Writes the case `file` with `from` replaced by `to` into dir/name.
fs::path mutated_case(const std::string& file, const std::string& from, const std::string& to,
                      const fs::path& dir, const std::string& name) {
  std::string t = read_file(kCases + file);
  const auto pos = t.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  if (pos != std::string::npos) t.replace(pos, from.size(), to);
  const fs::path p = dir / name;
  std::ofstream(p) << t;
  return p;
}

}  // namespace

TEST(Cli, CheckPassesWithCaseTolerancesAndFailsWithJUnitWhenOneIsTightenedBelowTheDeviation) {
  const fs::path d = scratch("tight");
  std::string out;
  EXPECT_EQ(
      run_stiffx("check '" + kCases + "zhang2018_2rpu2spr_home.yaml' --junit ok.xml", d, &out), 0)
      << out;
  EXPECT_EQ(read_file(d / "ok.xml").find("<failure"), std::string::npos);
  // stiffx's k_x deviates +2.5e-4 from Table II's analytic value; a 1e-4 tolerance (the first
  // one in the file) must fail.
  const fs::path c = mutated_case("zhang2018_2rpu2spr_home.yaml", "tolerance: 5.0e-4",
                                  "tolerance: 1.0e-4", d, "tight.yaml");
  EXPECT_EQ(run_stiffx("check tight.yaml --mesh quick --junit tight.xml", d, &out), 1) << out;
  const std::string junit = read_file(d / "tight.xml");
  EXPECT_NE(junit.find("<failure"), std::string::npos) << junit;
  EXPECT_NE(junit.find("analytic_k_x_vs_paper_analytic"), std::string::npos);
  EXPECT_NE(junit.find("failures=\"1\""), std::string::npos) << junit;
  EXPECT_NE(out.find("FAIL zhang2018_2rpu2spr_home analytic_k_x_vs_paper_analytic"),
            std::string::npos);
  // The known deviations pass, and JUnit says what they are.
  EXPECT_NE(out.find("KNOWN zhang2018_2rpu2spr_home beam_k_w_vs_paper_fea"), std::string::npos);
  EXPECT_NE(junit.find("<system-out>known deviation (as measured)"), std::string::npos);
  fs::remove_all(d);
}

TEST(Cli, MechanismCaseFailsNamingTheFreeJointAndWritesNothing) {
  const fs::path d = scratch("mech");
  // leg1's prismatic joint left passive: the platform can move along leg1's line.
  mutated_case("stewart_6sps.yaml",
               "{type: P, at: 1, axis: leg, actuated: true, actuator_stiffness: 20000}",
               "{type: P, at: 1, axis: leg}", d, "free.yaml");
  std::string out;
  EXPECT_EQ(run_stiffx("run free.yaml --out out", d, &out), 1) << out;
  EXPECT_NE(out.find("leg1.P"), std::string::npos) << out;
  EXPECT_NE(out.find("mechanism"), std::string::npos) << out;
  // The joint is named with its place in the case file, as a field error is.
  EXPECT_NE(out.find("'leg1.P' (free.yaml:"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(d / "out" / "stewart_6sps"));
  // No temporary directory is left behind either.
  if (fs::exists(d / "out"))
    for (const auto& e : fs::directory_iterator(d / "out")) ADD_FAILURE() << e.path();
  fs::remove_all(d);
}

TEST(Cli, BadInputPrintsFileLineFieldAndExitsNonZero) {
  const fs::path d = scratch("bad");
  mutated_case("stewart_6sps.yaml", "beam_elements_per_segment: 4", "beam_elements: 4", d,
               "bad.yaml");
  std::string out;
  EXPECT_EQ(run_stiffx("run bad.yaml --out out", d, &out), 1) << out;
  const std::string text = read_file(d / "bad.yaml");
  const auto pos = text.find("beam_elements: 4");
  const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + pos, '\n'));
  EXPECT_NE(out.find("bad.yaml:" + std::to_string(line) + ": field 'mesh.beam_elements'"),
            std::string::npos)
      << out;
  EXPECT_FALSE(fs::exists(d / "out" / "stewart_6sps"));
  fs::remove_all(d);
}

TEST(Cli, VtuAndPvdOutputsLoadInVtkWithDisplacementEqualToComplianceColumn) {
  const fs::path d = scratch("vtk");
  std::string out;
  // No convergence study here (its run is covered by crossval_heavy_tests): keeps the test fast.
  ASSERT_EQ(
      run_stiffx("run '" + kCases + "stewart_6sps.yaml' --out out --mesh quick --convergence 0", d,
                 &out),
      0)
      << out;
  const fs::path cd = d / "out" / "stewart_6sps";
  const nlohmann::json j = nlohmann::json::parse(read_file(cd / "results.json"));
  const auto& C = j["models"]["beam"]["C"];
  // The .pvd lists 6 load cases of the beam model, 6 of the solid model and the eigenscrew
  // axes at each of the 6 load cases; every file loads.
  const std::string pvd = read_file(cd / "stewart_6sps.pvd");
  int n_sets = 0;
  for (auto p = pvd.find("<DataSet"); p != std::string::npos; p = pvd.find("<DataSet", p + 1))
    ++n_sets;
  EXPECT_EQ(n_sets, 18);
  EXPECT_NE(pvd.find("part=\"1\" file=\"solid_Fx.vtu\""), std::string::npos) << pvd;
  // results.json carries the solid model, the CalculiX deck is written, and the skipped
  // convergence study says why.
  const auto& js = j["models"]["solid"];
  ASSERT_TRUE(js["available"].get<bool>()) << js["status"];
  EXPECT_EQ(js["K"].size(), 6u);
  EXPECT_GT(js["n_dofs"].get<int>(), 0);
  // Wall times live in timings.json, so that results.json compares byte for byte between runs.
  EXPECT_FALSE(js.contains("seconds"));
  const nlohmann::json tj = nlohmann::json::parse(read_file(cd / "timings.json"));
  EXPECT_TRUE(tj["poses"][0]["models"].contains("solid"));
  EXPECT_GT(tj["poses"][0]["models"]["solid"].get<double>(), 0);
  EXPECT_NE(js["mesh"].get<std::string>().find("tet10"), std::string::npos);
  EXPECT_TRUE(fs::exists(cd / "model.inp"));
  EXPECT_NE(read_file(cd / "model.inp").find("*STEP"), std::string::npos);
  const auto& conv = j["solid_convergence"];
  EXPECT_EQ(conv["levels"].size(), 0u);
  EXPECT_NE(conv["note"].get<std::string>().find("not run"), std::string::npos) << conv["note"];
  const auto& names = stiffx::kLoadNames;
  for (int k = 0; k < 6; ++k) {
    const fs::path f = cd / (std::string("beam_") + names[k] + ".vtu");
    ASSERT_NE(pvd.find(f.filename().string()), std::string::npos);
    auto r = vtkSmartPointer<vtkXMLUnstructuredGridReader>::New();
    r->SetFileName(f.c_str());
    r->Update();
    vtkUnstructuredGrid* g = r->GetOutput();
    ASSERT_GT(g->GetNumberOfPoints(), 0);
    vtkDataArray* disp = g->GetPointData()->GetArray("displacement");
    ASSERT_NE(disp, nullptr);
    EXPECT_EQ(disp->GetNumberOfComponents(), 3);
    ASSERT_NE(g->GetPointData()->GetArray("rotation"), nullptr);
    vtkDataArray* az = g->GetCellData()->GetArray("joint_axis_z");
    ASSERT_NE(az, nullptr);
    EXPECT_EQ(az->GetNumberOfComponents(), 3);
    // Node 0 is the platform reference node: its displacement under unit load k is column k of
    // C in results.json (written by a different code path), to round-off.
    double u[3];
    disp->GetTuple(0, u);
    for (int i = 0; i < 3; ++i) {
      const double c = C[i][k].get<double>();
      EXPECT_NEAR(u[i], c, 1e-9 * std::abs(C[k][k].get<double>()) + 1e-300) << names[k] << i;
    }
  }
  auto r = vtkSmartPointer<vtkXMLUnstructuredGridReader>::New();
  r->SetFileName((cd / "eigenscrews.vtu").c_str());
  r->Update();
  EXPECT_EQ(r->GetOutput()->GetNumberOfCells(), 6);
  EXPECT_NE(r->GetOutput()->GetPointData()->GetArray("eigenstiffness"), nullptr);
  EXPECT_NE(r->GetOutput()->GetPointData()->GetArray("pitch"), nullptr);
  fs::remove_all(d);
}

TEST(Cli, ExportWritesTheSolidDeckAndMeshAtomicallyAndRejectsAnUnknownFormat) {
  const fs::path d = scratch("export");
  std::string out;
  // The smallest case (three legs, one rod each): two quick solid builds.
  const std::string c = "'" + kCases + "zhang2018_2rpu_spr_home.yaml'";
  ASSERT_EQ(run_stiffx("export " + c + " --format inp --mesh quick --out ex", d, &out), 0) << out;
  const std::string inp = read_file(d / "ex" / "zhang2018_2rpu_spr_home_export" / "model.inp");
  int n_steps = 0;
  for (auto p = inp.find("*STEP"); p != std::string::npos; p = inp.find("*STEP", p + 1)) ++n_steps;
  EXPECT_EQ(n_steps, 6);
  EXPECT_NE(inp.find("C3D10"), std::string::npos);
  const fs::path ex = d / "ex" / "zhang2018_2rpu_spr_home_export";
  ASSERT_EQ(run_stiffx("export " + c + " --format msh --mesh quick --out ex", d, &out), 0) << out;
  const std::string msh = read_file(ex / "model.msh");
  EXPECT_EQ(msh.rfind("$MeshFormat\n4.1 0 8", 0), 0u);
  // The msh export kept what the inp export wrote (another format's file), byte for byte, and
  // left no temporary.
  EXPECT_EQ(read_file(ex / "model.inp"), inp);
  EXPECT_NE(out.find("kept 2 files of the other formats"), std::string::npos)
      << out;  // deck, sidecar
  for (const auto& e : fs::directory_iterator(d / "ex"))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
  EXPECT_EQ(run_stiffx("export " + c + " --format stl --out ex", d, &out), 2) << out;
  EXPECT_NE(out.find("--format"), std::string::npos) << out;
  EXPECT_EQ(run_stiffx("export " + c + " --format inp,inp --out ex", d, &out), 2) << out;
  EXPECT_NE(out.find("error: --format: 'inp' is given twice"), std::string::npos) << out;
  fs::remove_all(d);
}

// Several formats in one export: the VTK files, the deck and the mesh from one solid build, in
// one folder; a later export of one format replaces only that format's files.
TEST(Cli, ExportWritesSeveralFormatsAtOnceAndAnotherExportReplacesOnlyItsOwnFiles) {
  const fs::path d = scratch("export_multi");
  std::string out;
  const std::string c = "'" + kCases + "zhang2018_2rpu_spr_home.yaml'";
  ASSERT_EQ(run_stiffx("export " + c + " --format msh,vtu,inp --mesh quick --out ex", d, &out), 0)
      << out;
  EXPECT_NE(out.find("(vtu,inp,msh)"), std::string::npos) << out;
  const fs::path ex = d / "ex" / "zhang2018_2rpu_spr_home_export";
  EXPECT_TRUE(fs::exists(ex / "model.inp"));
  EXPECT_TRUE(fs::exists(ex / "model.msh"));
  EXPECT_TRUE(fs::exists(ex / "zhang2018_2rpu_spr_home.pvd"));
  const std::string pvd = read_file(ex / "zhang2018_2rpu_spr_home.pvd");
  fs::remove(ex / "model.inp");
  std::ofstream(ex / "model.msh") << "stale";
  ASSERT_EQ(run_stiffx("export " + c + " --format msh --mesh quick --out ex", d, &out), 0) << out;
  EXPECT_NE(read_file(ex / "model.msh"), "stale");                // its own file replaced
  EXPECT_EQ(read_file(ex / "zhang2018_2rpu_spr_home.pvd"), pvd);  // the VTK files kept
  EXPECT_FALSE(fs::exists(ex / "model.inp"));                     // nothing resurrected
  fs::remove_all(d);
}

// The exported .msh opens in gmsh 4.8 without a warning or error (`gmsh -check` reads it and checks
// coherence, duplicates and isolated nodes) and gmsh reads as many nodes and elements as the header
// says: it was written by hand (crossval/solid_export.cpp), so gmsh is the independent reader.
TEST(Cli, ExportedMshPassesGmshCheckWithoutAWarning) {
  const fs::path d = scratch("export_gmsh");
  std::string out;
  const std::string c = "'" + kCases + "zhang2018_2rpu_spr_home.yaml'";
  ASSERT_EQ(run_stiffx("export " + c + " --format msh --mesh quick --out ex", d, &out), 0) << out;
  const fs::path msh = d / "ex" / "zhang2018_2rpu_spr_home_export" / "model.msh";
  const std::string log = (d / "gmsh.log").string();
  const int st = std::system(("gmsh -check '" + msh.string() + "' > '" + log + "' 2>&1").c_str());
  const std::string text = read_file(log);
  ASSERT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0) << text;
  EXPECT_EQ(text.find("Warning"), std::string::npos) << text;
  EXPECT_EQ(text.find("Error"), std::string::npos) << text;
  // The header's counts: "$Nodes\n<blocks> <nodes> ..." and "$Elements\n<blocks> <elements> ...".
  const std::string m = read_file(msh);
  const auto count_after = [&](const std::string& section) {
    std::istringstream is(m.substr(m.find(section) + section.size()));
    long blocks = 0, n = 0;
    is >> blocks >> n;
    return n;
  };
  EXPECT_NE(text.find(std::to_string(count_after("$Nodes\n")) + " nodes"), std::string::npos)
      << text;
  EXPECT_NE(text.find(std::to_string(count_after("$Elements\n")) + " elements"), std::string::npos)
      << text;
  fs::remove_all(d);
}

namespace {
/// The JSON paths under `j` whose key is `key` ("" if none).
void find_key(const nlohmann::json& j, const std::string& key, const std::string& at,
              std::vector<std::string>* found) {
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) {
      if (it.key() == key) found->push_back(at + "/" + it.key());
      find_key(it.value(), key, at + "/" + it.key(), found);
    }
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i)
      find_key(j[i], key, at + "/" + std::to_string(i), found);
  }
}
}  // namespace

// Two runs of one case write results.json byte for byte the same: it holds no wall time (those
// go to timings.json), so a reviewer can diff two runs and CI can compare against a recording.
// The Stewart case has modes with Sturm counts and a loaded state, the stages with timers.
TEST(Cli, TwoRunsOfOneCaseWriteByteIdenticalResultsWithNoWallTimeInThem) {
  const fs::path d = scratch("twice");
  const std::string args = " --models analytic,beam --mesh quick --convergence 0";
  std::string out;
  ASSERT_EQ(run_stiffx("run '" + kCases + "stewart_6sps.yaml' --out a" + args, d, &out), 0) << out;
  ASSERT_EQ(run_stiffx("run '" + kCases + "stewart_6sps.yaml' --out b" + args, d, &out), 0) << out;
  const std::string a = read_file(d / "a" / "stewart_6sps" / "results.json");
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(a, read_file(d / "b" / "stewart_6sps" / "results.json"));
  std::vector<std::string> timed;
  find_key(nlohmann::json::parse(a), "seconds", "", &timed);
  EXPECT_TRUE(timed.empty()) << ::testing::PrintToString(timed);
  const nlohmann::json tj =
      nlohmann::json::parse(read_file(d / "a" / "stewart_6sps" / "timings.json"));
  EXPECT_GT(tj["poses"][0]["sturm"]["beam"].get<double>(), 0);
}
