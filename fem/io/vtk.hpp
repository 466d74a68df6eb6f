#pragma once
/// \file
/// ParaView output: `.vtu` (XML, appended, zlib-compressed, via vtkXMLUnstructuredGridWriter)
/// of a model and one full displacement vector, and `.pvd` collections.
///
/// Points: every model node, then each rigid body's points (its reference node's position first,
/// then its outline points). Cells in this order: beams (VTK_LINE), solids (VTK_TETRA /
/// VTK_QUADRATIC_TETRA = 24, VTK node order), connectors (VTK_VERTEX at node a), rigid-body cells
/// (VtkRigidBody). Point data: `displacement` (3, the active vectors, what Warp By Vector takes)
/// and `rotation` (3; zero at 3-DOF nodes). Cell data: `cell_kind` (0 beam, 1 solid,
/// 2 connector, 3 rigid body), `kind` (the same as text: "beam", "solid", "connector",
/// "rigid_body"), `part` (text: the caller's label per beam, solid and connector, the body's name
/// at rigid-body cells), `section_forces_a` and `section_forces_b` (6 each, [N Vy Vz T My Mz],
/// zero for non-beam cells), plus any extra arrays (e.g. crossval's `limb`, `joint_axis_z`,
/// `joint_axis_x`); FieldData as given. This is the one .vtu writer of beam and solid models.
#include <string>
#include <vector>

#include "fem/dof_map.hpp"
#include "fem/model.hpp"

class vtkFieldData;

namespace stiffx::fem {

/// An extra named array for the `.vtu`.
struct VtkArray {
  enum class Location { points, beams, solids, connectors };
  std::string name;
  int n_components = 1;
  Location location = Location::points;
  /// Row-major values: n_components per model node (Points) or per item of the given kind (one
  /// per beam, solid or connector, in model order); cells of other kinds (rigid-body cells too)
  /// get `fill`, the rigid bodies' points get 0.
  std::vector<double> values;
  /// Value of every component at the cells of the other kinds (cell arrays only), e.g. −1 for a
  /// per-beam index that connectors do not have.
  double fill = 0.0;
};

/// One FieldData array (metadata of the whole file): a vtkStringArray, vtkIntArray or
/// vtkDoubleArray holding the one non-empty value list.
struct VtkFieldValue {
  std::string name;
  std::vector<std::string> strings;
  std::vector<int> ints;
  std::vector<double> doubles;
};

/// A rigid body drawn as cells of its own (a body the model has as a coupling, e.g. a platform):
/// its points are the reference node's position and `outline`; each moves by the reference
/// node's twist (v; ω) as a rigid body, u(p) = v + ω × (p − x_ref), rotation ω. Cells: a
/// VTK_VERTEX at the reference point, a VTK_LINE from it to each outline point and, with three
/// or more outline points, one VTK_POLYGON through them ordered by angle about their centroid.
struct VtkRigidBody {
  std::string name;           ///< its cells' `part`, e.g. "platform"
  int reference_node = -1;    ///< the 6-DOF node whose twist moves it
  std::vector<Vec3> outline;  ///< e.g. the platform joint points [m]
};

/// What a .vtu carries besides the model and its displacement.
struct VtuContent {
  std::vector<VtkArray> arrays;  ///< extra point and cell arrays
  /// `part` labels per beam, solid and connector (model order); empty = "" for every cell.
  std::vector<std::string> beam_parts, solid_parts, connector_parts;
  std::vector<VtkRigidBody> rigid_bodies;
  std::vector<VtkFieldValue> field_data;
};

/// Writes `path` (.vtu) for the model deformed by u_full (size dofs.n_dofs, full dof order; may
/// be empty for the undeformed model). Throws Error if the file cannot be written or an extra
/// array, a part list or a rigid body's reference node does not fit the model.
void write_vtu(const std::string& path, const Model& model, const DofMap& dofs, const VecX& u_full,
               const VtuContent& content);

/// The same with extra arrays only.
void write_vtu(const std::string& path, const Model& model, const DofMap& dofs, const VecX& u_full,
               const std::vector<VtkArray>& extra = {});

/// Adds `values` to a VTK dataset's FieldData (for writers of other datasets, e.g. line sets).
/// \throws Error on an entry with no values or several value lists.
void add_vtk_field_data(vtkFieldData* field_data, const std::vector<VtkFieldValue>& values);

/// One entry of a `.pvd` collection.
struct PvdEntry {
  double timestep = 0;  ///< load case or pose index
  int part = 0;         ///< e.g. 0 beam model, 1 solid model
  std::string file;     ///< path of the .vtu, relative to the .pvd
  std::string name;     ///< the block's name (`name` attribute); empty = none
};

/// Writes a `.pvd` collection. Throws Error if the file cannot be written.
void write_pvd(const std::string& path, const std::vector<PvdEntry>& entries);

}  // namespace stiffx::fem
