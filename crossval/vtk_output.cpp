#include "crossval/vtk_output.hpp"

#include <fstream>

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include "core/dof_names.hpp"
#include "core/errors.hpp"
#include "crossval/built_models.hpp"
#include "crossval/eigenscrew_view.hpp"
#include "crossval/sweep_digest.hpp"
#include "fem/dof_map.hpp"

#include "fem/io/von_mises.hpp"
#include "fem/io/vtk.hpp"

namespace stiffx::crossval {
namespace {

void write_eigenscrews(const PoseRun& pose, const std::string& path) {
  const ModelKind from = pose.model(ModelKind::beam).available()    ? ModelKind::beam
                         : pose.model(ModelKind::solid).available() ? ModelKind::solid
                                                                    : ModelKind::analytic;
  const auto& K = pose.model(from).K;
  const auto es = eigenscrews(K, pose.placement.reference_point);
  // Axis segments as long as the mechanism, centred on the axis point.
  double span = 0;
  for (const auto& l : pose.placement.limbs) span = std::max(span, l.length);
  vtkNew<vtkPoints> pts;
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkDoubleArray> lam, pitch, dir;
  lam->SetName("eigenstiffness");
  pitch->SetName("pitch");
  dir->SetName("direction");
  dir->SetNumberOfComponents(3);
  for (const auto& e : es) {
    const Vec3 a = e.point - 0.5 * span * e.direction, b = e.point + 0.5 * span * e.direction;
    const vtkIdType ia = pts->InsertNextPoint(a.data());
    const vtkIdType ib = pts->InsertNextPoint(b.data());
    vtkIdType ids[2] = {ia, ib};
    lines->InsertNextCell(2, ids);
    for (int k = 0; k < 2; ++k) {
      lam->InsertNextValue(e.eigenvalue);
      pitch->InsertNextValue(e.pitch);
      dir->InsertNextTuple(e.direction.data());
    }
  }
  vtkNew<vtkUnstructuredGrid> grid;
  grid->SetPoints(pts);
  grid->SetCells(VTK_LINE, lines);
  grid->GetPointData()->AddArray(lam);
  grid->GetPointData()->AddArray(pitch);
  grid->GetPointData()->AddArray(dir);
  grid->GetPointData()->SetActiveVectors("direction");
  fem::add_vtk_field_data(grid->GetFieldData(), vtu_identity(pose, from));
  vtkNew<vtkXMLUnstructuredGridWriter> w;
  w->SetFileName(path.c_str());
  w->SetInputData(grid);
  w->SetDataModeToAppended();
  w->SetCompressorTypeToZLib();
  if (w->Write() != 1) throw Error("cannot write " + path);
}

// The limb (index into placement.limbs) of connector joint `j`, by its case-file joint; −1 if
// none (the connector's bookkeeping comes from another placement).
int limb_of_joint(const Placement& pl, const PlacedJoint* j) {
  for (std::size_t l = 0; j && l < pl.limbs.size(); ++l)
    for (const PlacedJoint& pj : pl.limbs[l].joints)
      if (j->spec && pj.spec == j->spec) return static_cast<int>(l);
  return -1;
}

std::string limb_name(const Placement& pl, int l) {
  if (l < 0 || l >= static_cast<int>(pl.limbs.size())) return "";
  return pl.limbs[l].spec ? pl.limbs[l].spec->name : "limb " + std::to_string(l);
}

// The parts shared by the beam and the solid files: `part` of each connector (its joint's limb),
// the connectors' joint axes, and the platform through the limbs' platform joint points.
void add_connectors_and_platform(const Placement& pl, int reference_node,
                                 const std::vector<const PlacedJoint*>& joints,
                                 fem::VtuContent& out) {
  fem::VtkArray az, ax;
  az.name = "joint_axis_z";
  ax.name = "joint_axis_x";
  for (fem::VtkArray* a : {&az, &ax}) {
    a->n_components = 3;
    a->location = fem::VtkArray::Location::connectors;
  }
  for (const PlacedJoint* j : joints) {
    out.connector_parts.push_back(limb_name(pl, limb_of_joint(pl, j)));
    for (int k = 0; k < 3; ++k) {
      az.values.push_back(j ? j->frame(k, 2) : 0.0);
      ax.values.push_back(j ? j->frame(k, 0) : 0.0);
    }
  }
  out.arrays.push_back(az);
  out.arrays.push_back(ax);
  fem::VtkRigidBody platform;
  platform.name = "platform";
  platform.reference_node = reference_node;
  for (const PlacedLimb& l : pl.limbs) platform.outline.push_back(l.platform);
  out.rigid_bodies.push_back(platform);
}

}  // namespace

std::vector<fem::VtkFieldValue> vtu_identity(const PoseRun& pose, ModelKind model) {
  return {{"model", {std::string(to_string(model))}, {}, {}},
          {"pose", {pose.placement.pose_name}, {}, {}},
          {"units", {"SI: m, N, Pa"}, {}, {}},
          {"stiffx_version", {stiffx_version()}, {}, {}},
          {"stiffx_commit", {stiffx_commit()}, {}, {}}};
}

fem::VtkFieldValue platform_twist_field(const fem::DofMap& dofs, int reference_node,
                                        const VecX& u) {
  fem::VtkFieldValue f{"platform_twist", {}, {}, {}};
  const bool have = u.size() == dofs.n_dofs && reference_node >= 0;
  for (int k = 0; k < 6; ++k)
    f.doubles.push_back(have ? u(dofs.first_dof[reference_node] + k) : 0.0);
  return f;
}

namespace {

// The `limb` cell array of the beams or solids (−1 where a cell has none) and the part name of
// each cell, from the cells' limb indices.
void add_limb_cells(const Placement& pl, fem::VtkArray::Location where,
                    const std::vector<int>& limbs, std::vector<std::string>& parts,
                    fem::VtuContent& out) {
  fem::VtkArray limb;
  limb.name = "limb";
  limb.location = where;
  limb.fill = -1.0;
  for (int l : limbs) {
    limb.values.push_back(l);
    parts.push_back(limb_name(pl, l));
  }
  out.arrays.push_back(limb);
}

}  // namespace

fem::VtuContent beam_vtu_content(const Placement& pl, const BeamModel& bm) {
  fem::VtuContent out;
  std::vector<int> limbs(bm.model.beams.size(), -1);
  for (std::size_t e = 0; e < limbs.size() && e < bm.beam_limb.size(); ++e)
    limbs[e] = bm.beam_limb[e];
  add_limb_cells(pl, fem::VtkArray::Location::beams, limbs, out.beam_parts, out);
  add_connectors_and_platform(pl, bm.reference_node, bm.connector_joints, out);
  return out;
}

fem::VtuContent solid_vtu_content(const Placement& pl, const SolidModel& sm) {
  fem::VtuContent out;
  add_limb_cells(pl, fem::VtkArray::Location::solids, sm.solid_limb, out.solid_parts, out);
  add_connectors_and_platform(pl, sm.reference_node, sm.connector_joints, out);
  return out;
}

namespace {

// The FieldData of unit load case k: its name and index, the load and the platform twist.
std::vector<fem::VtkFieldValue> load_case_fields(const PoseRun& pose, ModelKind m, int k) {
  auto f = vtu_identity(pose, m);
  f.push_back({"load_case", {kLoadNames[k]}, {}, {}});
  f.push_back({"load_case_index", {}, {k}, {}});
  f.push_back({"unit_load",
               {k < 3 ? "1 N at the reference point" : "1 N m at the reference point"},
               {},
               {}});
  return f;
}

}  // namespace

int write_vtk_outputs(const Case& c, const PoseRun& pose, const std::string& dir,
                      const std::string& prefix) {
  const auto& names = kLoadNames;
  std::vector<fem::PvdEntry> entries;
  int n = 0;
  if (pose.beam && pose.beam_model) {
    const auto& bm = *pose.beam_model;
    const fem::DofMap dofs = fem::build_dof_map(bm.model);
    fem::VtuContent content = beam_vtu_content(pose.placement, bm);
    for (int k = 0; k < 6; ++k) {
      const std::string file = prefix + "beam_" + names[k] + ".vtu";
      const bool have =
          pose.beam->displacements.cols() == 6 && pose.beam->displacements.rows() == dofs.n_dofs;
      const VecX u = have ? VecX(pose.beam->displacements.col(k)) : VecX();
      content.field_data = load_case_fields(pose, ModelKind::beam, k);
      content.field_data.push_back(platform_twist_field(dofs, bm.reference_node, u));
      fem::write_vtu(dir + "/" + file, bm.model, dofs, u, content);
      entries.push_back({static_cast<double>(k), 0, file, std::string("beam ") + names[k]});
      ++n;
    }
  }
  if (pose.solid && pose.solid_model) {
    n += write_solid_vtus(pose, dir, prefix + "solid_", &entries);
  }
  if (n == 0) return 0;
  bool any_k = false;
  for (ModelKind m : kModelKinds) any_k = any_k || pose.model(m).available();
  if (any_k) {
    write_eigenscrews(pose, dir + "/" + prefix + "eigenscrews.vtu");
    // At every load case, so that the axes stay shown while the time slider moves.
    for (int k = 0; k < 6; ++k)
      entries.push_back({static_cast<double>(k), 2, prefix + "eigenscrews.vtu", "eigenscrews"});
    ++n;
  }
  // The .pvd collection: timestep = unit load case, part 0 = beam, 1 = solid, 2 = eigenscrews.
  const std::string pvd = prefix.empty()
                              ? c.name + ".pvd"
                              : c.name + "_" + prefix.substr(0, prefix.size() - 1) + ".pvd";
  fem::write_pvd(dir + "/" + pvd, entries);
  return n + 1;
}

int write_solid_vtus(const PoseRun& pose, const std::string& dir, const std::string& prefix,
                     std::vector<fem::PvdEntry>* entries) {
  const auto& names = kLoadNames;
  STIFFX_CHECK(pose.solid && pose.solid_model, Error, "the pose has no solid model to write");
  const SolidModel& sm = *pose.solid_model;
  const FeResult& sr = *pose.solid;
  const fem::DofMap dofs = fem::build_dof_map(sm.model);
  const fem::VtuContent base = solid_vtu_content(pose.placement, sm);
  int n = 0;
  for (int k = 0; k < 6; ++k) {
    const std::string file = prefix + names[k] + ".vtu";
    STIFFX_CHECK(sr.displacements.cols() == 6 && sr.displacements.rows() == dofs.n_dofs, Error,
                 "solid result has no unit-wrench displacements to write");
    const VecX u = sr.displacements.col(k);
    fem::SolidStressData st;
    fem::compute_solid_stresses(sm.model, dofs, u, st);
    fem::VtuContent content = base;
    for (const fem::VtkArray& a : fem::solid_stress_vtk_arrays(st)) content.arrays.push_back(a);
    content.field_data = load_case_fields(pose, ModelKind::solid, k);
    content.field_data.push_back(platform_twist_field(dofs, sm.reference_node, u));
    fem::write_vtu(dir + "/" + file, sm.model, dofs, u, content);
    if (entries)
      entries->push_back({static_cast<double>(k), 1, file, std::string("solid ") + names[k]});
    ++n;
  }
  return n;
}

}  // namespace stiffx::crossval
