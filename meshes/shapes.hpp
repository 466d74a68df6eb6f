#pragma once
/// \file
/// Link geometries meshed with the gmsh C++ API (OpenCASCADE kernel): solid rod, stepped rod
/// (piston rod + cylinder), tube, rectangular bar, plate, and shapes imported from STEP.
///
/// Every straight link is built in its local frame with its axis along +z from z = 0 to z = L
/// (x, y across), then mapped by `MeshOptions::placement` to the base frame. Named face groups:
/// "end_a" (z = 0) and "end_b" (z = L) for rods, tubes and bars; user-named pads for plates and
/// user-selected faces for STEP geometry.
///
/// gmsh is global state: every call here holds a process-wide lock, initialises gmsh with
/// General.Terminal = 0 (silent), and finalises it before returning, so calls from several
/// threads or tests are safe (serialised). gmsh errors become stiffx::InputError.
#include <string>
#include <vector>

#include "core/spatial.hpp"
#include "meshes/solid_mesh.hpp"

namespace stiffx::meshes {

/// A sphere of local refinement: element size `size` within `radius` of `center`.
struct LocalSize {
  Vec3 center = Vec3::Zero();  ///< local frame [m]
  double radius = 0;           ///< [m]
  double size = 0;             ///< element size inside [m]
};

/// Mesh generation settings.
struct MeshOptions {
  double size = 0;      ///< global target (maximum) element size [m], > 0
  double size_min = 0;  ///< minimum element size [m] (0: no minimum)
  int order = 2;        ///< 1 = tet4, 2 = tet10 with curved midside nodes on the CAD surfaces
  std::vector<LocalSize> local;  ///< local refinements
  /// gmsh 3D algorithm: 1 = Delaunay (default, deterministic), 10 = HXT (parallel, fast).
  int algorithm_3d = 1;
  int n_threads = 1;  ///< gmsh threads (HXT only)
  /// Rigid placement of the link: x_base = placement.apply(x_local).
  RigidTransform placement;
  /// If not empty, gmsh also writes the mesh (local frame, .msh 4.1 ASCII with the physical
  /// groups) to this path.
  std::string write_msh_path;
};

/// One cylindrical segment of a stepped rod, along +z.
struct RodSegment {
  double length = 0;          ///< [m]
  double outer_diameter = 0;  ///< [m]
  double inner_diameter = 0;  ///< [m]; 0 = solid, > 0 = tube (bore)
};

/// Solid round rod of length L and diameter D [m].
SolidMesh mesh_rod(double length, double diameter, const MeshOptions& options);

/// Round tube of length L, outer and inner diameters [m].
SolidMesh mesh_tube(double length, double outer_diameter, double inner_diameter,
                    const MeshOptions& options);

/// Stepped rod: coaxial segments fused in order along +z (e.g. a hydraulic cylinder tube then its
/// piston rod). Adjacent segments must overlap in cross-section. Face groups end_a, end_b.
SolidMesh mesh_stepped_rod(const std::vector<RodSegment>& segments, const MeshOptions& options);

/// Rectangular bar: width b along local x, height h along local y, length L along z [m].
SolidMesh mesh_bar(double length, double width, double height, const MeshOptions& options);

/// A circular pad on a plate face that becomes a named face group (a joint face).
struct PlatePad {
  std::string name;
  double x = 0, y = 0;  ///< pad centre in the plate's local (x, y) [m]
  double radius = 0;    ///< [m]
  bool top = false;     ///< on the top face z = t (else the bottom face z = 0)
};

/// Rectangular plate [−a/2, a/2] × [−b/2, b/2] × [0, t] (a flexible platform or base) with named
/// circular pads imprinted on its faces. Also provides face groups "top" and "bottom" (the
/// remainders of the faces outside the pads).
SolidMesh mesh_plate(double size_x, double size_y, double thickness,
                     const std::vector<PlatePad>& pads, const MeshOptions& options);

/// Selects the CAD faces whose area centroid lies within `tolerance` of `point` (local frame).
/// OpenCASCADE's centroid of an imported face is only accurate to ~1e-3 of its size (measured:
/// 0.024 mm off on a Ø40 mm disc), so use a tolerance of about 1% of the face size.
struct FaceSelector {
  std::string name;
  Vec3 point = Vec3::Zero();  ///< [m], after `scale`
  double tolerance = 1e-3;    ///< [m]
};

/// Meshes the solids of a STEP file. `scale` converts file units to metres (STEP from CAD is
/// usually in mm: scale = 1e-3). Throws InputError if the file cannot be read, holds no solid,
/// or a selector matches no face.
SolidMesh mesh_step_file(const std::string& path, const std::vector<FaceSelector>& faces,
                         const MeshOptions& options, double scale = 1.0);

}  // namespace stiffx::meshes
