#include "fem/io/vtk.hpp"

#include <fstream>
#include <sstream>

#include "core/errors.hpp"
#include "fem/element/timoshenko_beam.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>

namespace stiffx::fem {

namespace {
/// Fails early with a stiffx error (VTK would only print to stderr) if `path` is not writable.
void check_writable(const std::string& path) {
  std::ofstream probe(path, std::ios::binary | std::ios::trunc);
  STIFFX_CHECK(probe.good(), Error, "cannot write '" << path << "'");
}

std::string xml_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// How many points and cells of each kind the file has, in write order.
struct Layout {
  int n_nodes = 0, n_points = 0, n_beams = 0, n_solids = 0, n_conn = 0, n_cells = 0;
  /// Rigid-body cells: type, point ids, body index; and per extra point, its body and position.
  std::vector<int> body_cell_type, body_cell_body, body_point_body;
  std::vector<std::vector<vtkIdType>> body_cell_ids;
  std::vector<Vec3> body_points;
};

// The outline's indices ordered by angle about its centroid, in the plane of its two largest
// principal directions.
std::vector<int> ordered_by_angle(const std::vector<Vec3>& pts) {
  Vec3 c = Vec3::Zero();
  for (const Vec3& p : pts) c += p / static_cast<double>(pts.size());
  Mat3 S = Mat3::Zero();
  for (const Vec3& p : pts) S += (p - c) * (p - c).transpose();
  const Eigen::SelfAdjointEigenSolver<Mat3> es(S);  // ascending: column 0 = the plane normal
  const Vec3 e1 = es.eigenvectors().col(2), e2 = es.eigenvectors().col(1);
  std::vector<int> idx(pts.size());
  std::vector<double> angle(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    idx[i] = static_cast<int>(i);
    angle[i] = std::atan2((pts[i] - c).dot(e2), (pts[i] - c).dot(e1));
  }
  std::stable_sort(idx.begin(), idx.end(), [&](int a, int b) { return angle[a] < angle[b]; });
  return idx;
}

Layout layout_of(const Model& model, const VtuContent& content) {
  Layout L;
  L.n_nodes = static_cast<int>(model.nodes.size());
  L.n_beams = static_cast<int>(model.beams.size());
  L.n_solids = static_cast<int>(model.solids.size());
  L.n_conn = static_cast<int>(model.connectors.size());
  for (std::size_t b = 0; b < content.rigid_bodies.size(); ++b) {
    const VtkRigidBody& body = content.rigid_bodies[b];
    STIFFX_CHECK(body.reference_node >= 0 && body.reference_node < L.n_nodes, Error,
                 "write_vtu: rigid body '" << body.name << "' has no reference node");
    const vtkIdType ref = L.n_nodes + static_cast<vtkIdType>(L.body_points.size());
    L.body_points.push_back(model.nodes[body.reference_node].x);
    for (const Vec3& p : body.outline) L.body_points.push_back(p);
    L.body_point_body.resize(L.body_points.size(), static_cast<int>(b));
    const auto add = [&](int type, std::vector<vtkIdType> ids) {
      L.body_cell_type.push_back(type);
      L.body_cell_body.push_back(static_cast<int>(b));
      L.body_cell_ids.push_back(std::move(ids));
    };
    add(VTK_VERTEX, {ref});
    for (std::size_t i = 0; i < body.outline.size(); ++i)
      add(VTK_LINE, {ref, ref + 1 + vtkIdType(i)});
    if (body.outline.size() >= 3) {
      std::vector<vtkIdType> ids;
      for (int i : ordered_by_angle(body.outline)) ids.push_back(ref + 1 + i);
      add(VTK_POLYGON, ids);
    }
  }
  L.n_points = L.n_nodes + static_cast<int>(L.body_points.size());
  L.n_cells = L.n_beams + L.n_solids + L.n_conn + static_cast<int>(L.body_cell_type.size());
  return L;
}

// The mesh: every node as a point, then the rigid bodies' points; the beams, the solids, the
// connectors and the rigid-body cells, in that order (the cell data below relies on it).
void add_geometry(vtkUnstructuredGrid* grid, const Model& model, const Layout& L) {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(L.n_points);
  for (int i = 0; i < L.n_points; ++i) {
    const Vec3& x = i < L.n_nodes ? model.nodes[i].x : L.body_points[i - L.n_nodes];
    points->SetPoint(i, x.x(), x.y(), x.z());
  }
  grid->SetPoints(points);
  grid->Allocate(L.n_cells);
  for (const BeamElement& b : model.beams) {
    const vtkIdType ids[2] = {b.node_a, b.node_b};
    grid->InsertNextCell(VTK_LINE, 2, ids);
  }
  for (const SolidElement& s : model.solids) {
    vtkIdType ids[10];
    const int n = n_solid_nodes(s.type);
    for (int k = 0; k < n; ++k) ids[k] = s.nodes[k];  // stored in VTK order already
    grid->InsertNextCell(s.type == SolidType::tet4 ? VTK_TETRA : VTK_QUADRATIC_TETRA, n, ids);
  }
  for (const Connector& c : model.connectors) {
    const vtkIdType id = c.node_a;
    grid->InsertNextCell(VTK_VERTEX, 1, &id);
  }
  for (std::size_t c = 0; c < L.body_cell_type.size(); ++c)
    grid->InsertNextCell(L.body_cell_type[c], static_cast<vtkIdType>(L.body_cell_ids[c].size()),
                         L.body_cell_ids[c].data());
}

// Point data: displacement (active vectors) and rotation, zero where there is no solution or no
// rotational dof; a rigid body's points move with its reference node's twist.
void add_point_fields(vtkUnstructuredGrid* grid, const Model& model, const DofMap& dofs,
                      const VecX& u_full, const Layout& L, const VtuContent& content) {
  const bool have_u = u_full.size() > 0;
  vtkNew<vtkDoubleArray> disp, rot;
  disp->SetName("displacement");
  rot->SetName("rotation");
  for (vtkDoubleArray* a : {disp.Get(), rot.Get()}) {
    a->SetNumberOfComponents(3);
    a->SetNumberOfTuples(L.n_points);
    a->Fill(0.0);
  }
  for (int i = 0; have_u && i < L.n_points; ++i) {
    Vec3 u, r = Vec3::Zero();
    if (i < L.n_nodes) {
      u = u_full.segment<3>(dofs.first_dof[i]);
      if (dofs.n_node_dofs[i] == 6) r = u_full.segment<3>(dofs.first_dof[i] + 3);
    } else {
      const int ref = content.rigid_bodies[L.body_point_body[i - L.n_nodes]].reference_node;
      const Vec6 t = u_full.segment<6>(dofs.first_dof[ref]);
      r = t.tail<3>();
      u = t.head<3>() + r.cross(L.body_points[i - L.n_nodes] - model.nodes[ref].x);
    }
    disp->SetTypedTuple(i, u.data());
    rot->SetTypedTuple(i, r.data());
  }
  grid->GetPointData()->AddArray(rot);
  grid->GetPointData()->SetVectors(disp);
}

// Cell data: `part` per cell, from the caller's labels and the rigid bodies' names.
void add_part_array(vtkUnstructuredGrid* grid, const Layout& L, const VtuContent& content) {
  const std::vector<std::string>* lists[3] = {&content.beam_parts, &content.solid_parts,
                                              &content.connector_parts};
  const int counts[3] = {L.n_beams, L.n_solids, L.n_conn};
  vtkNew<vtkStringArray> part;
  part->SetName("part");
  part->SetNumberOfValues(L.n_cells);
  vtkIdType c = 0;
  for (int k = 0; k < 3; ++k) {
    STIFFX_CHECK(lists[k]->empty() || static_cast<int>(lists[k]->size()) == counts[k], Error,
                 "write_vtu: " << lists[k]->size() << " part labels for " << counts[k] << " cells");
    for (int i = 0; i < counts[k]; ++i, ++c)
      part->SetValue(c, lists[k]->empty() ? "" : (*lists[k])[i]);
  }
  for (int body : L.body_cell_body) part->SetValue(c++, content.rigid_bodies[body].name);
  grid->GetCellData()->AddArray(part);
}

// Cell data: the kind of each cell (number and text) and the beams' section forces at both ends
// (zero elsewhere).
void add_cell_fields(vtkUnstructuredGrid* grid, const Model& model, const DofMap& dofs,
                     const VecX& u_full, const Layout& L) {
  static const char* const kKinds[4] = {"beam", "solid", "connector", "rigid_body"};
  vtkNew<vtkIntArray> kind;
  kind->SetName("cell_kind");
  kind->SetNumberOfTuples(L.n_cells);
  vtkNew<vtkStringArray> kind_text;
  kind_text->SetName("kind");
  kind_text->SetNumberOfValues(L.n_cells);
  vtkNew<vtkDoubleArray> sfa, sfb;
  static const char* const kForces[6] = {"N", "Vy", "Vz", "T", "My", "Mz"};
  for (vtkDoubleArray* a : {sfa.Get(), sfb.Get()}) {
    a->SetNumberOfComponents(6);
    a->SetNumberOfTuples(L.n_cells);
    for (int k = 0; k < 6; ++k) a->SetComponentName(k, kForces[k]);
    a->Fill(0.0);
  }
  sfa->SetName("section_forces_a");
  sfb->SetName("section_forces_b");
  for (int c = 0; c < L.n_cells; ++c) {
    const int k = c < L.n_beams                           ? 0
                  : c < L.n_beams + L.n_solids            ? 1
                  : c < L.n_beams + L.n_solids + L.n_conn ? 2
                                                          : 3;
    kind->SetValue(c, k);
    kind_text->SetValue(c, kKinds[k]);
  }
  for (int e = 0; u_full.size() > 0 && e < L.n_beams; ++e) {
    const BeamElement& b = model.beams[e];
    Vec12 ue;
    ue << u_full.segment<6>(dofs.first_dof[b.node_a]), u_full.segment<6>(dofs.first_dof[b.node_b]);
    const BeamSectionForces f = compute_beam_section_forces(model, b, ue);
    sfa->SetTypedTuple(e, f.at_a.data());
    sfb->SetTypedTuple(e, f.at_b.data());
  }
  grid->GetCellData()->AddArray(kind);
  grid->GetCellData()->AddArray(kind_text);
  grid->GetCellData()->AddArray(sfa);
  grid->GetCellData()->AddArray(sfb);
}

// One caller-supplied array, checked against the count of its location; point arrays are 0 at
// the rigid bodies' points, cell arrays cover every cell, filled with a.fill outside their range.
void add_extra_array(vtkUnstructuredGrid* grid, const Layout& L, const VtkArray& a) {
  STIFFX_CHECK(a.n_components >= 1, Error, "write_vtu: array '" << a.name << "' has no components");
  vtkNew<vtkDoubleArray> arr;
  arr->SetName(a.name.c_str());
  arr->SetNumberOfComponents(a.n_components);
  const std::size_t nc = static_cast<std::size_t>(a.n_components);
  int first = 0, count = L.n_nodes;
  switch (a.location) {
    case VtkArray::Location::points:
      break;
    case VtkArray::Location::beams:
      count = L.n_beams;
      break;
    case VtkArray::Location::solids:
      first = L.n_beams;
      count = L.n_solids;
      break;
    case VtkArray::Location::connectors:
      first = L.n_beams + L.n_solids;
      count = L.n_conn;
      break;
  }
  const bool points = a.location == VtkArray::Location::points;
  STIFFX_CHECK(a.values.size() == nc * count, Error,
               "write_vtu: " << (points ? "point" : "cell") << " array '" << a.name << "' needs "
                             << nc * count << " values, has " << a.values.size());
  arr->SetNumberOfTuples(points ? L.n_points : L.n_cells);
  arr->Fill(points ? 0.0 : a.fill);
  for (int i = 0; i < count; ++i) arr->SetTypedTuple(first + i, a.values.data() + nc * i);
  if (points)
    grid->GetPointData()->AddArray(arr);
  else
    grid->GetCellData()->AddArray(arr);
}

}  // namespace

void write_vtu(const std::string& path, const Model& model, const DofMap& dofs, const VecX& u_full,
               const VtuContent& content) {
  STIFFX_CHECK(u_full.size() == 0 || u_full.size() == dofs.n_dofs, Error,
               "write_vtu: displacement has " << u_full.size() << " entries, model has "
                                              << dofs.n_dofs << " dofs");
  const Layout L = layout_of(model, content);
  for (const VtkRigidBody& b : content.rigid_bodies)
    STIFFX_CHECK(dofs.n_node_dofs[b.reference_node] == 6, Error,
                 "write_vtu: rigid body '" << b.name << "': its reference node has no rotations");
  vtkNew<vtkUnstructuredGrid> grid;
  add_geometry(grid.Get(), model, L);
  add_point_fields(grid.Get(), model, dofs, u_full, L, content);
  add_cell_fields(grid.Get(), model, dofs, u_full, L);
  add_part_array(grid.Get(), L, content);
  for (const VtkArray& a : content.arrays) add_extra_array(grid.Get(), L, a);
  add_vtk_field_data(grid->GetFieldData(), content.field_data);

  check_writable(path);
  vtkNew<vtkXMLUnstructuredGridWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(grid);
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();  // raw binary after the XML header: smallest, ParaView reads it
  writer->SetCompressorTypeToZLib();
  STIFFX_CHECK(writer->Write() == 1, Error, "VTK could not write '" << path << "'");
}

void write_vtu(const std::string& path, const Model& model, const DofMap& dofs, const VecX& u_full,
               const std::vector<VtkArray>& extra) {
  VtuContent content;
  content.arrays = extra;
  write_vtu(path, model, dofs, u_full, content);
}

void add_vtk_field_data(vtkFieldData* field_data, const std::vector<VtkFieldValue>& values) {
  for (const VtkFieldValue& v : values) {
    const int n_lists = int(!v.strings.empty()) + int(!v.ints.empty()) + int(!v.doubles.empty());
    STIFFX_CHECK(n_lists == 1, Error, "FieldData '" << v.name << "' needs exactly one value list");
    vtkSmartPointer<vtkAbstractArray> arr;
    if (!v.strings.empty()) {
      auto a = vtkSmartPointer<vtkStringArray>::New();
      for (const std::string& s : v.strings) a->InsertNextValue(s);
      arr = a;
    } else if (!v.ints.empty()) {
      auto a = vtkSmartPointer<vtkIntArray>::New();
      for (int i : v.ints) a->InsertNextValue(i);
      arr = a;
    } else {
      auto a = vtkSmartPointer<vtkDoubleArray>::New();
      for (double d : v.doubles) a->InsertNextValue(d);
      arr = a;
    }
    arr->SetName(v.name.c_str());
    field_data->AddArray(arr);
  }
}

void write_pvd(const std::string& path, const std::vector<PvdEntry>& entries) {
  std::ostringstream os;
  os << "<?xml version=\"1.0\"?>\n"
     << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
     << "  <Collection>\n";
  for (const PvdEntry& e : entries) {
    os << "    <DataSet timestep=\"" << e.timestep << "\" part=\"" << e.part << "\" file=\""
       << xml_escape(e.file) << "\"";
    if (!e.name.empty()) os << " name=\"" << xml_escape(e.name) << "\"";
    os << "/>\n";
  }
  os << "  </Collection>\n</VTKFile>\n";
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  STIFFX_CHECK(f.good(), Error, "cannot write '" << path << "'");
  f << os.str();
  f.close();
  STIFFX_CHECK(f.good(), Error, "error while writing '" << path << "'");
}

}  // namespace stiffx::fem
