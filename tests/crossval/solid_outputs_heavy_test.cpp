// Outputs of the solid model: the CalculiX deck (run through ccx and compared with stiffx's own
// solve), the .vtu read back with VTK, the .msh read back with stiffx's independent .msh reader;
// and the convergence study and coupling row of a run. Label `heavy` (a 50k-dof solid solve per
// test process, ccx's six factorisations): they run in the release pass, not under ASan.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>

#include <vtkCellData.h>
#include <vtkCellTypes.h>
#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <Eigen/Eigenvalues>

#include "core/dof_names.hpp"
#include "crossval/case.hpp"
#include "crossval/pose.hpp"
#include "crossval/run.hpp"
#include "crossval/solid_builder.hpp"
#include "crossval/solid_export.hpp"
#include "crossval/vtk_output.hpp"
#include "fem/dof_map.hpp"
#include "fem/io/ccx.hpp"
#include "fem/io/msh.hpp"

using namespace stiffx;
using namespace stiffx::crossval;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("stiffx_solid_out_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

/// The Gough–Stewart case (6 legs of two segments, actuator springs along the inclined legs,
/// i.e. in rotated joint frames) at the quick solid mesh, solved once per process.
struct Stewart {
  Case c;
  Placement pl;
  SolidModel sm;
  FeResult sr;
};

bool skip_heavy() {
  return std::getenv("STIFFX_SKIP_HEAVY") != nullptr;
}

const Stewart& stewart() {
  static const Stewart s = [] {
    Stewart r;
    r.c = load_case(std::string(STIFFX_SOURCE_DIR) + "/cases/stewart_6sps.yaml");
    r.pl = solve_pose(r.c, r.c.poses[0]);
    SolidOptions o;
    o.level = MeshLevel::quick;
    r.sm = build_solid_model(r.c, r.pl, o);
    fem::PlatformStiffnessData d;
    r.sr = solve_solid(r.sm, d);
    return r;
  }();
  return s;
}

}  // namespace

// ccx (an independent solver: SPOOLES, its own C3D10 element and MPC handling) on the deck stiffx
// writes must reproduce stiffx's solid compliance. The deck carries every modelling choice
// (tet10 mesh, RBE2 faces, rigid platform, connectors, SPRING1-on-auxiliary-node actuator springs
// in rotated frames), so any error in writing it shows here. Tolerance 1e-6 of the natural scale
// sqrt(C_ii C_jj) (|C_ij| ≤ that for an SPD C, and it makes the units of mixed entries
// consistent): ccx prints 7 significant digits (rounding ≤ 5e-7 of the entry), and both direct
// solvers are backward stable, so their difference is bounded by cond·eps; the measured
// difference is reported in the failure message.
TEST(SolidDeck, CalculixOnTheWrittenDeckReproducesStiffxSolidComplianceOfStewartCase) {
  if (skip_heavy()) GTEST_SKIP() << "STIFFX_SKIP_HEAVY is set";
  const Stewart& s = stewart();
  const fs::path d = scratch("ccx");
  const std::string inp = (d / "model.inp").string();
  const fem::CcxDeckInfo info = write_solid_ccx_deck(s.sm, inp, "stewart quick");
  EXPECT_EQ(info.n_steps, 6);
  // The actuator springs lie along inclined legs: the general (auxiliary node) path is used.
  EXPECT_GT(info.n_spring_aux_nodes, 0);
  // Must fail, not skip, when ccx cannot run: run_ccx throws then.
  const fem::CcxRun run = fem::run_ccx(inp, 1);
  const auto steps = fem::read_ccx_dat_displacements(run.dat_path);
  ASSERT_EQ(steps.size(), 6u);
  // The deck prints only the reference node and its rotation companion (NREFALL).
  for (const auto& st : steps) EXPECT_EQ(st.size(), 2u);
  const fem::DofMap dofs = fem::build_dof_map(s.sm.model);
  const Mat6 C_ccx = fem::ccx_reference_compliance(info, s.sm.reference_node, steps);
  double worst = 0;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      const double scale = std::sqrt(s.sr.C(i, i) * s.sr.C(j, j));
      worst = std::max(worst, std::abs(C_ccx(i, j) - s.sr.C(i, j)) / scale);
    }
  std::cout << "[ccx vs stiffx] " << dofs.n_dofs << " stiffx dofs, ccx " << run.wall_seconds
            << " s, max |ΔC_ij| / sqrt(C_ii C_jj) = " << worst << "\n";
  EXPECT_LE(worst, 1e-6) << "ccx C:\n" << C_ccx << "\nstiffx C:\n" << s.sr.C;
  fs::remove_all(d);
}

// VTK's own reader on solid_<dof>.vtu: tet10 cells (VTK_QUADRATIC_TETRA = 24), the point array
// `displacement` equal to stiffx's unit-wrench solution at the reference node (= column k of C,
// written by a different code path), and the per-element von Mises array.
TEST(SolidVtu, VtkReaderFindsTet10CellsDisplacementAndVonMisesPerLoadCase) {
  if (skip_heavy()) GTEST_SKIP() << "STIFFX_SKIP_HEAVY is set";
  const Stewart& s = stewart();
  const fs::path d = scratch("vtu");
  std::vector<fem::PvdEntry> entries;
  PoseRun pose;
  pose.placement = s.pl;
  pose.solid_model = std::make_shared<const SolidModel>(s.sm);
  pose.solid = std::make_shared<const FeResult>(s.sr);
  ASSERT_EQ(write_solid_vtus(pose, d.string(), "solid_", &entries), 6);
  ASSERT_EQ(entries.size(), 6u);
  const auto& names = kLoadNames;
  for (int k = 0; k < 6; ++k) {
    EXPECT_EQ(entries[k].part, 1);
    auto r = vtkSmartPointer<vtkXMLUnstructuredGridReader>::New();
    r->SetFileName((d / (std::string("solid_") + names[k] + ".vtu")).c_str());
    r->Update();
    vtkUnstructuredGrid* g = r->GetOutput();
    // The model's nodes, then the drawn platform's: its reference point and one per limb.
    ASSERT_EQ(g->GetNumberOfPoints(),
              static_cast<vtkIdType>(s.sm.model.nodes.size() + 1 + s.pl.limbs.size()));
    int n_tet10 = 0;
    for (vtkIdType c = 0; c < g->GetNumberOfCells(); ++c)
      n_tet10 += g->GetCellType(c) == VTK_QUADRATIC_TETRA ? 1 : 0;
    EXPECT_EQ(n_tet10, s.sm.n_elements);
    vtkDataArray* disp = g->GetPointData()->GetArray("displacement");
    ASSERT_NE(disp, nullptr);
    EXPECT_EQ(disp->GetNumberOfComponents(), 3);
    vtkDataArray* vm = g->GetCellData()->GetArray("von_mises");
    ASSERT_NE(vm, nullptr);
    EXPECT_EQ(vm->GetNumberOfTuples(), g->GetNumberOfCells());
    double vmax = 0;
    for (vtkIdType c = 0; c < g->GetNumberOfCells(); ++c) vmax = std::max(vmax, vm->GetTuple1(c));
    EXPECT_GT(vmax, 0) << names[k];  // a unit wrench stresses the legs
    ASSERT_NE(g->GetCellData()->GetArray("limb"), nullptr);
    double u[3];
    disp->GetTuple(s.sm.reference_node, u);
    for (int i = 0; i < 3; ++i)
      EXPECT_NEAR(u[i], s.sr.C(i, k), 1e-9 * std::sqrt(s.sr.C(i, i) * s.sr.C(k, k)))
          << names[k] << i;
  }
  fs::remove_all(d);
}

// The .msh written for `stiffx export --format msh`, read back by fem::read_msh (an independent
// .msh 4.1 parser) and converted back from gmsh to VTK node order: the same tet10 elements on
// the same coordinates, and one physical volume per limb.
TEST(SolidMsh, ReadBackGivesTheModelsTet10sAndOnePhysicalVolumePerLimb) {
  if (skip_heavy()) GTEST_SKIP() << "STIFFX_SKIP_HEAVY is set";
  const Stewart& s = stewart();
  const fs::path d = scratch("msh");
  std::vector<std::string> limbs;
  for (const auto& l : s.c.limbs) limbs.push_back(l.name);
  write_solid_msh(s.sm, limbs, (d / "model.msh").string());
  const fem::MshFile f = fem::read_msh((d / "model.msh").string());
  int n_vol = 0;
  for (const auto& [key, name] : f.physical_names) n_vol += key.first == 3 ? 1 : 0;
  EXPECT_EQ(n_vol, static_cast<int>(s.c.limbs.size()));
  const fem::MshSolidMesh m = fem::extract_solid_mesh(f);
  ASSERT_EQ(m.tets.size(), s.sm.model.solids.size());
  EXPECT_EQ(m.type, fem::SolidType::tet10);
  // Elements are written limb by limb, limbs in order, and the solid model adds them in the same
  // order: compare element e's node coordinates.
  double worst = 0;
  for (std::size_t e = 0; e < m.tets.size(); ++e)
    for (int a = 0; a < 10; ++a)
      worst = std::max(
          worst,
          (m.nodes[m.tets[e][a]] - s.sm.model.nodes[s.sm.model.solids[e].nodes[a]].x).norm());
  EXPECT_LE(worst, 1e-12);  // 17 significant digits written: exact to round-off of metres
  fs::remove_all(d);
}

// A run with the convergence study on (3 levels, ratio 1.2 from the quick level, so every level
// meshes) and the coupling row: the levels refine (more elements each), the finest level is the
// run's solid model itself, every dof gets an estimate, and RBE3 end faces are never stiffer
// than RBE2 on the same mesh (RBE2 constrains a superset of RBE3's motions, so
// K_RBE2 − K_RBE3 is positive semidefinite; its smallest eigenvalue may dip below zero only by
// solver round-off, bounded here by 1e-9 of the largest entry).
TEST(SolidRun, ConvergenceStudyRefinesToTheRunsMeshAndRbe3IsNeverStifferThanRbe2) {
  if (skip_heavy()) GTEST_SKIP() << "STIFFX_SKIP_HEAVY is set";
  const Case c = load_case(std::string(STIFFX_SOURCE_DIR) + "/cases/zhang2018_2rpu2spr_home.yaml");
  RunOptions o;
  o.models = {false, false, true};
  o.mesh_level = MeshLevel::quick;
  o.convergence_levels = 3;
  o.convergence_ratio = 1.2;
  const CaseRun run = run_case(c, o);
  const PoseRun& r = run.first();
  ASSERT_TRUE(r.model(ModelKind::solid).available()) << r.model(ModelKind::solid).status;
  ASSERT_EQ(r.convergence.levels.size(), 3u) << r.convergence.note;
  EXPECT_LT(r.convergence.levels[0].n_elements, r.convergence.levels[1].n_elements);
  EXPECT_LT(r.convergence.levels[1].n_elements, r.convergence.levels[2].n_elements);
  EXPECT_GT(r.convergence.levels[0].h_eff, r.convergence.levels[2].h_eff);
  for (int i = 0; i < 6; ++i)
    EXPECT_EQ(r.convergence.levels[2].K_ii[i], r.model(ModelKind::solid).K(i, i));
  ASSERT_EQ(r.convergence.K_ii.size(), 6u);
  for (const auto& e : r.convergence.K_ii) EXPECT_GT(e.r21, 1) << e.note;
  const AttributionRow* coup = nullptr;
  for (const auto& a : r.attribution)
    if (a.model == ModelKind::solid) coup = &a;
  // attribution rows need the beam model only for the beam rows: the solid row is there alone.
  ASSERT_NE(coup, nullptr);
  ASSERT_TRUE(coup->applicable) << coup->note;
  const Eigen::SelfAdjointEigenSolver<Mat6> es(coup->K_on - coup->K);
  EXPECT_GE(es.eigenvalues().minCoeff(), -1e-9 * coup->K_on.cwiseAbs().maxCoeff());
}
