// The ParaView files of a run (docs/outputs.md, "Opening the results in ParaView"), read back with
// VTK's own XML reader and the .pvd collections parsed as XML: mode collections timed by mode
// number with named blocks, the FieldData of every .vtu, the platform drawn as cells that move
// rigidly with the platform twist, and the connectors marked as connectors. One `stiffx run` of
// the Stewart case (beam and quick solid model, its 12 modes) is shared by the tests.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>
#include <string>

#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLUnstructuredGridReader.h>
#include <vtkXMLUtilities.h>
#include <nlohmann/json.hpp>

#include "core/dof_names.hpp"
#include "core/types.hpp"
#include "crossval/output/modal_vtk.hpp"
#include "crossval/sweep_digest.hpp"
#include "tests/crossval/cli_run.hpp"

namespace stiffx::crossval {
namespace {

namespace fs = std::filesystem;
using test_support::kCaseDir;
using test_support::read_file;
using test_support::run_stiffx;

/// The output folder of one `stiffx run` of the Stewart case, made once per process.
const fs::path& stewart_out() {
  static const fs::path dir = [] {
    const fs::path d = test_support::scratch_dir("paraview");
    std::string log;
    const int rc = run_stiffx(
        "run '" + kCaseDir + "stewart_6sps.yaml' --out out --mesh quick --convergence 0", d, &log);
    EXPECT_EQ(rc, 0) << log;
    return d / "out" / "stewart_6sps";
  }();
  return dir;
}

const nlohmann::json& results() {
  static const nlohmann::json j = nlohmann::json::parse(read_file(stewart_out() / "results.json"));
  return j;
}

/// A measured deviation as text for RecordProperty (std::to_string prints 6 fixed decimals).
std::string sci(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3e", v);
  return b;
}

vtkSmartPointer<vtkUnstructuredGrid> read_vtu(const fs::path& f) {
  auto r = vtkSmartPointer<vtkXMLUnstructuredGridReader>::New();
  r->SetFileName(f.c_str());
  r->Update();
  vtkSmartPointer<vtkUnstructuredGrid> g = r->GetOutput();
  EXPECT_GT(g->GetNumberOfPoints(), 0) << f;
  return g;
}

/// The DataSet elements of a .pvd, parsed by VTK's XML parser.
struct PvdSet {
  double time;
  int part;
  std::string file, name;
};
std::vector<PvdSet> read_pvd(const fs::path& f) {
  vtkSmartPointer<vtkXMLDataElement> root;
  root.TakeReference(vtkXMLUtilities::ReadElementFromFile(f.c_str()));
  std::vector<PvdSet> out;
  EXPECT_NE(root, nullptr) << f;
  if (!root) return out;
  vtkXMLDataElement* coll = root->FindNestedElementWithName("Collection");
  EXPECT_NE(coll, nullptr);
  for (int i = 0; coll && i < coll->GetNumberOfNestedElements(); ++i) {
    vtkXMLDataElement* e = coll->GetNestedElement(i);
    const char* name = e->GetAttribute("name");
    out.push_back({std::stod(e->GetAttribute("timestep")), std::stoi(e->GetAttribute("part")),
                   e->GetAttribute("file"), name ? name : ""});
  }
  return out;
}

std::string field_string(vtkUnstructuredGrid* g, const char* name) {
  auto* a = vtkStringArray::SafeDownCast(g->GetFieldData()->GetAbstractArray(name));
  return a && a->GetNumberOfValues() == 1 ? a->GetValue(0) : "<missing " + std::string(name) + ">";
}

Vec6 field_twist(vtkUnstructuredGrid* g) {
  auto* a = vtkDoubleArray::SafeDownCast(g->GetFieldData()->GetAbstractArray("platform_twist"));
  Vec6 t = Vec6::Constant(std::nan(""));
  for (int k = 0; a && a->GetNumberOfValues() == 6 && k < 6; ++k) t(k) = a->GetValue(k);
  return t;
}

void expect_identity(vtkUnstructuredGrid* g, const std::string& model) {
  EXPECT_EQ(field_string(g, "units"), "SI: m, N, Pa");
  EXPECT_EQ(field_string(g, "stiffx_version"), stiffx_version());
  EXPECT_EQ(field_string(g, "stiffx_commit"), stiffx_commit());
  EXPECT_EQ(field_string(g, "model"), model);
  EXPECT_EQ(field_string(g, "pose"), results()["pose"]["name"].get<std::string>());
}

/// Largest |u(p) − (v + ω × (p − r))| over the points of the cells whose `part` is "platform",
/// over the largest rigid-body displacement of those points; the number of such cells in *n.
double platform_rigid_motion_error(vtkUnstructuredGrid* g, const Vec6& t, const Vec3& r, int* n) {
  auto* part = vtkStringArray::SafeDownCast(g->GetCellData()->GetAbstractArray("part"));
  vtkDataArray* disp = g->GetPointData()->GetArray("displacement");
  *n = 0;
  if (!part || !disp) return 1e300;
  double worst = 0, largest = 0;
  for (vtkIdType c = 0; c < g->GetNumberOfCells(); ++c) {
    if (part->GetValue(c) != "platform") continue;
    ++*n;
    vtkIdType np;
    const vtkIdType* ids;
    g->GetCellPoints(c, np, ids);
    for (vtkIdType i = 0; i < np; ++i) {
      double x[3], u[3];
      g->GetPoint(ids[i], x);
      disp->GetTuple(ids[i], u);
      const Vec3 rigid = t.head<3>() + t.tail<3>().cross(Vec3(x[0], x[1], x[2]) - r);
      worst = std::max(worst, (Vec3(u[0], u[1], u[2]) - rigid).norm());
      largest = std::max(largest, rigid.norm());
    }
  }
  return largest > 0 ? worst / largest : 1e300;
}

Vec3 reference_point() {
  const auto& p = results()["reference_point"];
  return Vec3(p[0].get<double>(), p[1].get<double>(), p[2].get<double>());
}

TEST(ParaView, StewartBeamModePvdHasOneTimeStepPerModeNumberedFromOneAndNamedWithItsFrequency) {
  const auto& modes = results()["models"]["beam"]["modes"];
  ASSERT_EQ(modes.size(), 12u);
  const std::vector<PvdSet> sets = read_pvd(stewart_out() / "modes_beam.pvd");
  ASSERT_EQ(sets.size(), 12u);
  std::set<double> times;
  for (std::size_t i = 0; i < sets.size(); ++i) {
    const double f = modes[i]["frequency_hz"].get<double>();
    times.insert(sets[i].time);
    EXPECT_EQ(sets[i].time, static_cast<double>(i + 1));
    EXPECT_EQ(sets[i].name, mode_block_name(static_cast<int>(i + 1), f));
    EXPECT_EQ(sets[i].name.rfind("mode " + std::to_string(i + 1) + " \xE2\x80\x94 ", 0), 0u)
        << sets[i].name;
    // The mode's file: its number, and its frequency bit-equal to results.json's (both printed
    // from the same double: JSON with 17 digits, VTK as raw Float64).
    const auto g = read_vtu(stewart_out() / sets[i].file);
    expect_identity(g, "beam");
    auto* mode = vtkIntArray::SafeDownCast(g->GetFieldData()->GetAbstractArray("mode"));
    auto* fhz = vtkDoubleArray::SafeDownCast(g->GetFieldData()->GetAbstractArray("frequency_hz"));
    ASSERT_TRUE(mode && fhz);
    EXPECT_EQ(mode->GetValue(0), static_cast<int>(i + 1));
    EXPECT_EQ(fhz->GetValue(0), f);
  }
  // Degenerate pairs (the case's 3-fold symmetry) no longer share a time step.
  EXPECT_EQ(times.size(), 12u);
  std::set<std::string> distinct_f;
  for (const auto& m : modes) distinct_f.insert(mode_block_name(1, m["frequency_hz"]));
  ::testing::Test::RecordProperty("distinct_frequencies_4_digits",
                                  static_cast<int>(distinct_f.size()));
}

TEST(ParaView, ModeFilesPlatformMovesRigidlyWithTheScaledModalPlatformTwist) {
  const auto& modes = results()["models"]["beam"]["modes"];
  double worst = 0, worst_twist = 0;
  for (std::size_t i = 0; i < modes.size(); ++i) {
    const auto g = read_vtu(stewart_out() / ("modes_beam_" + std::to_string(i + 1) + ".vtu"));
    const Vec6 t = field_twist(g);
    auto* s = vtkDoubleArray::SafeDownCast(g->GetFieldData()->GetAbstractArray("mode_scale"));
    ASSERT_NE(s, nullptr);
    // The file's twist is results.json's mass-normalized twist times the written scale: one
    // multiplication each, so 1e-14 relative.
    Vec6 tj;
    for (int k = 0; k < 6; ++k) tj(k) = modes[i]["platform_twist"][k].get<double>();
    worst_twist = std::max(worst_twist, (t - s->GetValue(0) * tj).norm() / t.norm());
    int n = 0;
    worst = std::max(worst, platform_rigid_motion_error(g, t, reference_point(), &n));
    EXPECT_GE(n, 7);  // a vertex, six spokes, one polygon
  }
  ::testing::Test::RecordProperty("max_rel_rigid_motion_error", sci(worst));
  ::testing::Test::RecordProperty("max_rel_twist_vs_results_json", sci(worst_twist));
  EXPECT_LE(worst, 1e-12);
  EXPECT_LE(worst_twist, 1e-14);
}

// Per unit load case, beam and solid: the platform cells (8: a vertex at the reference point, six
// spokes to the platform joints, the hexagon) move by T(p − r)·twist, the twist being the
// FieldData `platform_twist`, which is the reference node's displacement and, to the
// symmetrization of C (results.json holds (C + Cᵀ)/2), column k of results.json's C.
TEST(ParaView, LoadCasePlatformCellsMoveByExactlyTheRigidMotionOfThePlatformTwist) {
  double worst = 0, worst_c = 0;
  for (const std::string model : {"beam", "solid"}) {
    const auto& C = results()["models"][model]["C"];
    for (int k = 0; k < 6; ++k) {
      const auto g = read_vtu(stewart_out() / (model + "_" + kLoadNames[k] + ".vtu"));
      expect_identity(g, model);
      EXPECT_EQ(field_string(g, "load_case"), kLoadNames[k]);
      const Vec6 t = field_twist(g);
      Vec6 c;
      for (int i = 0; i < 6; ++i) c(i) = C[i][k].get<double>();
      worst_c = std::max(worst_c, (t - c).norm() / c.norm());
      int n = 0;
      worst = std::max(worst, platform_rigid_motion_error(g, t, reference_point(), &n));
      EXPECT_EQ(n, 8) << model << " " << kLoadNames[k];
    }
  }
  ::testing::Test::RecordProperty("max_rel_rigid_motion_error", sci(worst));
  ::testing::Test::RecordProperty("max_rel_twist_vs_C_column", sci(worst_c));
  EXPECT_LE(worst, 1e-12);
  EXPECT_LE(worst_c, 1e-9);  // as Cli.VtuAndPvdOutputs...: C is symmetrized before results.json
}

// An independent path: the FE model's own nodes at the platform joint points (the rigid
// coupling's slaves, whose displacements come from the solver's elimination u = T q) move as the
// drawn platform does. 1e-12 of the largest platform displacement: T q is a product of a few
// terms per entry (rounding ~1e-16 each), far below that.
TEST(ParaView, PlatformCellsMoveWithTheFeModelsOwnNodesAtThePlatformJoints) {
  double worst = 0;
  for (const std::string model : {"beam", "solid"})
    for (int k = 0; k < 6; ++k) {
      const auto g = read_vtu(stewart_out() / (model + "_" + kLoadNames[k] + ".vtu"));
      auto* part = vtkStringArray::SafeDownCast(g->GetCellData()->GetAbstractArray("part"));
      vtkDataArray* disp = g->GetPointData()->GetArray("displacement");
      ASSERT_TRUE(part && disp);
      std::set<vtkIdType> drawn;  // the platform cells' points
      for (vtkIdType c = 0; c < g->GetNumberOfCells(); ++c) {
        if (part->GetValue(c) != "platform") continue;
        vtkIdType np;
        const vtkIdType* ids;
        g->GetCellPoints(c, np, ids);
        drawn.insert(ids, ids + np);
      }
      int n_matched = 0;
      double largest = 0, err = 0;
      for (vtkIdType p : drawn) {
        double x[3], u[3];
        g->GetPoint(p, x);
        disp->GetTuple(p, u);
        largest = std::max(largest, Vec3(u[0], u[1], u[2]).norm());
        for (vtkIdType q = 0; q < *drawn.begin(); ++q) {  // the model's own nodes come first
          double y[3], v[3];
          g->GetPoint(q, y);
          if ((Vec3(x[0], x[1], x[2]) - Vec3(y[0], y[1], y[2])).norm() > 1e-9) continue;
          disp->GetTuple(q, v);
          err = std::max(err, (Vec3(u[0], u[1], u[2]) - Vec3(v[0], v[1], v[2])).norm());
          ++n_matched;
        }
      }
      EXPECT_GE(n_matched, 7) << model << " " << kLoadNames[k];  // reference and six joints
      worst = std::max(worst, err / largest);
    }
  ::testing::Test::RecordProperty("max_rel_platform_vs_fe_nodes", sci(worst));
  EXPECT_LE(worst, 1e-12);
}

TEST(ParaView, ConnectorCellsAreMarkedAsConnectorsWithTheirJointsLimbAndNoLimbIndex) {
  for (const std::string file : {"beam_Fz.vtu", "solid_Fz.vtu", "modes_solid_1.vtu"}) {
    const auto g = read_vtu(stewart_out() / file);
    auto* kind = vtkStringArray::SafeDownCast(g->GetCellData()->GetAbstractArray("kind"));
    auto* part = vtkStringArray::SafeDownCast(g->GetCellData()->GetAbstractArray("part"));
    vtkDataArray* limb = g->GetCellData()->GetArray("limb");
    vtkDataArray* ck = g->GetCellData()->GetArray("cell_kind");
    ASSERT_TRUE(kind && part && limb && ck) << file;
    int n_conn = 0, n_platform = 0;
    for (vtkIdType c = 0; c < g->GetNumberOfCells(); ++c) {
      const std::string k = kind->GetValue(c);
      if (k == "connector") {
        ++n_conn;
        EXPECT_EQ(g->GetCellType(c), VTK_VERTEX);
        EXPECT_EQ(ck->GetComponent(c, 0), 2);
        EXPECT_EQ(limb->GetComponent(c, 0), -1);
        EXPECT_EQ(part->GetValue(c).rfind("leg", 0), 0u) << part->GetValue(c);
      } else if (k == "rigid_body") {
        ++n_platform;
        EXPECT_EQ(part->GetValue(c), "platform");
      } else {
        EXPECT_GE(limb->GetComponent(c, 0), 0) << file << " cell " << c;
      }
    }
    // Stewart: six legs of S–P–S, each joint one connector (the P as the actuator's spring).
    EXPECT_GE(n_conn, 12) << file;
    EXPECT_EQ(n_platform, 8) << file;
  }
}

TEST(ParaView, CasePvdNamesEveryBlockAndShowsTheEigenscrewsAtEveryLoadCase) {
  const std::vector<PvdSet> sets = read_pvd(stewart_out() / "stewart_6sps.pvd");
  ASSERT_EQ(sets.size(), 18u);
  for (int part = 0; part < 3; ++part) {
    std::set<double> times;
    for (const PvdSet& s : sets)
      if (s.part == part) times.insert(s.time);
    EXPECT_EQ(times, (std::set<double>{0, 1, 2, 3, 4, 5})) << "part " << part;
  }
  for (const PvdSet& s : sets) {
    EXPECT_FALSE(s.name.empty()) << s.file;
    const int k = static_cast<int>(s.time);
    const std::string expected = s.part == 0   ? std::string("beam ") + kLoadNames[k]
                                 : s.part == 1 ? std::string("solid ") + kLoadNames[k]
                                               : std::string("eigenscrews");
    EXPECT_EQ(s.name, expected);
  }
  const auto g = read_vtu(stewart_out() / "eigenscrews.vtu");
  expect_identity(g, "beam");
}

}  // namespace
}  // namespace stiffx::crossval
