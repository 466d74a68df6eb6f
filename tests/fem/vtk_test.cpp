// VTK output: the .vtu is read back with VTK's own XML reader (an independent parser) and its
// points, cells and arrays compared with the model and the solved displacement field.
#include "fem/io/vtk.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/errors.hpp"
#include "fem/apps/example_models.hpp"
#include "fem/platform_stiffness.hpp"

#include <vtkCell.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkStringArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

namespace stiffx::fem {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir() {
  const fs::path d = fs::temp_directory_path() / ("stiffx_vtk_test_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

// A tet10 of 3-DOF nodes at (1, 1, 0), not connected to the rest of `m`, appended to its solids.
SolidElement add_detached_tet10(Model& m) {
  const Vec3 o(1, 1, 0);
  const Vec3 v[4] = {o, o + Vec3(0.1, 0, 0), o + Vec3(0, 0.1, 0), o + Vec3(0, 0, 0.1)};
  SolidElement tet;
  tet.type = SolidType::tet10;
  const int edges[6][2] = {{0, 1}, {1, 2}, {0, 2}, {0, 3}, {1, 3}, {2, 3}};  // VTK tet10 order
  for (int k = 0; k < 4; ++k) tet.nodes[k] = m.add_node(v[k], 3);
  for (int k = 0; k < 6; ++k)
    tet.nodes[4 + k] = m.add_node(0.5 * (v[edges[k][0]] + v[edges[k][1]]), 3);
  tet.material = 0;
  m.solids.push_back(tet);
  return tet;
}

// The bytes of a file.
std::string file_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(Vtk, VtuReadBackHasTheModelPointsCellsAndDisplacements) {
  const Material steel = Material::from_E_nu("steel", 210e9, 0.3, 7850);
  auto b = examples::gough_stewart(0.5, 0.3, 0.6, steel, Section::circle(0.03, 0.3), 5e7, 2);
  PlatformStiffnessData data;
  compute_platform_stiffness(b.model, b.reference_node, {}, data);
  // A detached tet10 so the solid cell path is written and read back too; it is added after the
  // solve, with zero displacement.
  Model m = b.model;
  const SolidElement tet = add_detached_tet10(m);
  const DofMap dofs = build_dof_map(m);
  VecX u = VecX::Zero(dofs.n_dofs);
  u.head(data.n_full_dofs) = data.displacements.col(2);  // unit Fz load case

  std::vector<VtkArray> extra(1);
  extra[0].name = "von_mises";
  extra[0].location = VtkArray::Location::solids;
  extra[0].values = {123.0};
  const fs::path file = temp_dir() / "gs.vtu";
  write_vtu(file.string(), m, dofs, u, extra);

  // Appended, zlib-compressed.
  const std::string text = file_text(file);
  EXPECT_NE(text.find("format=\"appended\""), std::string::npos);
  EXPECT_NE(text.find("vtkZLibDataCompressor"), std::string::npos);

  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName(file.string().c_str());
  reader->Update();
  vtkUnstructuredGrid* g = reader->GetOutput();
  ASSERT_EQ(g->GetNumberOfPoints(), static_cast<vtkIdType>(m.nodes.size()));
  ASSERT_EQ(g->GetNumberOfCells(),
            static_cast<vtkIdType>(m.beams.size() + m.solids.size() + m.connectors.size()));
  for (std::size_t i = 0; i < m.nodes.size(); ++i) {
    double x[3];
    g->GetPoint(static_cast<vtkIdType>(i), x);
    EXPECT_EQ(Vec3(x[0], x[1], x[2]), m.nodes[i].x);  // written as Float64: bit-exact
  }
  EXPECT_EQ(g->GetCellType(0), VTK_LINE);
  EXPECT_EQ(g->GetCellType(static_cast<vtkIdType>(m.beams.size())), VTK_QUADRATIC_TETRA);
  EXPECT_EQ(g->GetCellType(g->GetNumberOfCells() - 1), VTK_VERTEX);
  vtkIdType npts;
  const vtkIdType* pts;
  g->GetCellPoints(static_cast<vtkIdType>(m.beams.size()), npts, pts);
  ASSERT_EQ(npts, 10);
  for (int k = 0; k < 10; ++k) EXPECT_EQ(pts[k], tet.nodes[k]);

  vtkDataArray* d = g->GetPointData()->GetVectors();
  ASSERT_NE(d, nullptr);
  EXPECT_STREQ(d->GetName(), "displacement");
  ASSERT_EQ(d->GetNumberOfComponents(), 3);
  vtkDataArray* r = g->GetPointData()->GetArray("rotation");
  ASSERT_NE(r, nullptr);
  for (std::size_t i = 0; i < m.nodes.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(d->GetComponent(static_cast<vtkIdType>(i), k), u(dofs.first_dof[i] + k));
      const double rot = dofs.n_node_dofs[i] == 6 ? u(dofs.first_dof[i] + 3 + k) : 0.0;
      EXPECT_EQ(r->GetComponent(static_cast<vtkIdType>(i), k), rot);
    }
  // Beam section forces: a leg is a two-force member, so its axial force is the only non-zero
  // component (moments at the spherical ends vanish).
  vtkDataArray* sf = g->GetCellData()->GetArray("section_forces_a");
  ASSERT_NE(sf, nullptr);
  ASSERT_EQ(sf->GetNumberOfComponents(), 6);
  EXPECT_GT(std::abs(sf->GetComponent(0, 0)), 1e-3);
  EXPECT_LT(std::abs(sf->GetComponent(0, 4)), 1e-9);
  vtkDataArray* vm = g->GetCellData()->GetArray("von_mises");
  ASSERT_NE(vm, nullptr);
  EXPECT_EQ(vm->GetComponent(static_cast<vtkIdType>(m.beams.size()), 0), 123.0);
  EXPECT_EQ(vm->GetComponent(0, 0), 0.0);
  fs::remove_all(file.parent_path());
}

TEST(Vtk, WrongSizedExtraArrayIsRejected) {
  Model m;
  m.add_node(Vec3::Zero());
  const DofMap dofs = build_dof_map(m);
  std::vector<VtkArray> extra(1);
  extra[0].name = "bad";
  extra[0].values = {1.0, 2.0};
  EXPECT_THROW(write_vtu((temp_dir() / "bad.vtu").string(), m, dofs, VecX(), extra), Error);
  EXPECT_THROW(write_vtu("/nonexistent_dir/x.vtu", m, dofs, VecX()), Error);
}

TEST(Vtk, PvdListsEveryEntryWithTimestepPartAndFile) {
  const fs::path file = temp_dir() / "cases.pvd";
  write_pvd(file.string(), {{0, 0, "beam_0.vtu", ""},
                            {1, 0, "beam_1.vtu", ""},
                            {0, 1, "solid & 0.vtu", "solid <Fx> — 1"}});
  std::ifstream in(file);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string t = ss.str();
  EXPECT_NE(t.find("type=\"Collection\""), std::string::npos);
  EXPECT_NE(t.find("<DataSet timestep=\"1\" part=\"0\" file=\"beam_1.vtu\"/>"), std::string::npos);
  // A named entry carries its (escaped) block name; an unnamed one has no `name` attribute.
  EXPECT_NE(t.find("file=\"solid &amp; 0.vtu\" name=\"solid &lt;Fx&gt; — 1\"/>"), std::string::npos)
      << t;
  fs::remove_all(file.parent_path());
}

// A rigid body drawn as cells of its own: 1 + n points, a vertex, n spokes and a polygon, moved by
// the reference node's twist as a rigid body; `cell_kind`, `kind` and `part` mark every cell;
// the FieldData comes back with its types and values.
TEST(Vtk, RigidBodyCellsMoveByTheReferenceTwistAndAreMarkedWithTheirPartAndKind) {
  const Material steel = Material::from_E_nu("steel", 210e9, 0.3, 7850);
  auto b = examples::gough_stewart(0.5, 0.3, 0.6, steel, Section::circle(0.03, 0.3), 5e7, 2);
  PlatformStiffnessData data;
  compute_platform_stiffness(b.model, b.reference_node, {}, data);
  const Model& m = b.model;
  const VecX u = data.displacements.col(3);  // unit Mx: both v and ω are non-zero
  VtuContent content;
  const Vec3 r = m.nodes[b.reference_node].x;
  content.rigid_bodies.push_back({"platform",
                                  b.reference_node,
                                  {r + Vec3(0.3, 0, 0), r + Vec3(-0.15, 0.26, 0.01),
                                   r + Vec3(-0.15, -0.26, -0.01), r + Vec3(0.1, 0.2, 0)}});
  content.beam_parts.assign(m.beams.size(), "leg");
  content.field_data = {{"units", {"SI: m, N, Pa"}, {}, {}},
                        {"mode", {}, {3}, {}},
                        {"frequency_hz", {}, {}, {41.25}}};
  const fs::path file = temp_dir() / "body.vtu";
  write_vtu(file.string(), m, data.dofs, u, content);
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName(file.string().c_str());
  reader->Update();
  vtkUnstructuredGrid* g = reader->GetOutput();
  const vtkIdType n_nodes = static_cast<vtkIdType>(m.nodes.size());
  const vtkIdType n_model_cells = static_cast<vtkIdType>(m.beams.size() + m.connectors.size());
  ASSERT_EQ(g->GetNumberOfPoints(), n_nodes + 5);
  ASSERT_EQ(g->GetNumberOfCells(), n_model_cells + 1 + 4 + 1);
  EXPECT_EQ(g->GetCellType(n_model_cells), VTK_VERTEX);
  EXPECT_EQ(g->GetCellType(n_model_cells + 1), VTK_LINE);
  EXPECT_EQ(g->GetCellType(n_model_cells + 5), VTK_POLYGON);
  EXPECT_EQ(g->GetCell(n_model_cells + 5)->GetNumberOfPoints(), 4);
  // u(p) = v + ω × (p − r): the points are written as Float64, the twist is read from the
  // reference node's dofs; only the cross product's rounding separates the two (1e-12 of the
  // largest rigid-body displacement is ~1e4 ulps).
  const Vec6 t = u.segment<6>(data.dofs.first_dof[b.reference_node]);
  vtkDataArray* d = g->GetPointData()->GetArray("displacement");
  vtkDataArray* rot = g->GetPointData()->GetArray("rotation");
  for (vtkIdType p = n_nodes; p < n_nodes + 5; ++p) {
    double x[3], up[3], rp[3];
    g->GetPoint(p, x);
    d->GetTuple(p, up);
    rot->GetTuple(p, rp);
    const Vec3 expected = t.head<3>() + t.tail<3>().cross(Vec3(x[0], x[1], x[2]) - r);
    const double scale = t.head<3>().norm() + 0.3 * t.tail<3>().norm();
    EXPECT_LE((Vec3(up[0], up[1], up[2]) - expected).norm(), 1e-12 * scale) << p;
    EXPECT_EQ(Vec3(rp[0], rp[1], rp[2]), Vec3(t.tail<3>()));
  }
  auto* part = vtkStringArray::SafeDownCast(g->GetCellData()->GetAbstractArray("part"));
  auto* kind = vtkStringArray::SafeDownCast(g->GetCellData()->GetAbstractArray("kind"));
  vtkDataArray* ck = g->GetCellData()->GetArray("cell_kind");
  ASSERT_TRUE(part && kind && ck);
  EXPECT_EQ(part->GetValue(0), "leg");
  EXPECT_EQ(kind->GetValue(0), "beam");
  EXPECT_EQ(kind->GetValue(n_model_cells - 1), "connector");
  EXPECT_EQ(ck->GetComponent(n_model_cells - 1, 0), 2);
  for (vtkIdType c = n_model_cells; c < g->GetNumberOfCells(); ++c) {
    EXPECT_EQ(part->GetValue(c), "platform");
    EXPECT_EQ(kind->GetValue(c), "rigid_body");
    EXPECT_EQ(ck->GetComponent(c, 0), 3);
  }
  vtkFieldData* fd = g->GetFieldData();
  auto* units = vtkStringArray::SafeDownCast(fd->GetAbstractArray("units"));
  ASSERT_NE(units, nullptr);
  EXPECT_EQ(units->GetValue(0), "SI: m, N, Pa");
  ASSERT_TRUE(vtkIntArray::SafeDownCast(fd->GetAbstractArray("mode")));
  EXPECT_EQ(vtkIntArray::SafeDownCast(fd->GetAbstractArray("mode"))->GetValue(0), 3);
  ASSERT_TRUE(vtkDoubleArray::SafeDownCast(fd->GetAbstractArray("frequency_hz")));
  EXPECT_EQ(vtkDoubleArray::SafeDownCast(fd->GetAbstractArray("frequency_hz"))->GetValue(0), 41.25);
  fs::remove_all(file.parent_path());
}

TEST(Vtk, RigidBodyWithoutAReferenceNodeAndMisSizedPartListsAreRejected) {
  Model m;
  m.add_node(Vec3::Zero());
  const DofMap dofs = build_dof_map(m);
  VtuContent bad_body;
  bad_body.rigid_bodies.push_back({"platform", 5, {Vec3::UnitX()}});
  EXPECT_THROW(write_vtu((temp_dir() / "b.vtu").string(), m, dofs, VecX(), bad_body), Error);
  VtuContent bad_parts;
  bad_parts.beam_parts = {"one beam too many"};
  EXPECT_THROW(write_vtu((temp_dir() / "b.vtu").string(), m, dofs, VecX(), bad_parts), Error);
  fs::remove_all(temp_dir());
}

}  // namespace
}  // namespace stiffx::fem
