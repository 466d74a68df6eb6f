#include "crossval/solid_builder.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>
#include <utility>

#include "core/errors.hpp"
#include "crossval/beam_builder.hpp"
#include "fem/face_coupling.hpp"
#include "fem/solid_assembly.hpp"
#include "meshes/shapes.hpp"

namespace stiffx::crossval {
namespace {

// Characteristic transverse size of a section [m]: the mesh size is a fraction of it.
double section_size(const SectionSpec& s) {
  switch (s.shape) {
    case SectionSpec::Shape::circle:
    case SectionSpec::Shape::tube:
      return s.d;
    case SectionSpec::Shape::rectangle:
      return std::min(s.b, s.h);
    case SectionSpec::Shape::general:
      break;
  }
  return 0;
}

double level_factor(const Case& c, const SolidOptions& opt) {
  return opt.size_factor > 0 ? opt.size_factor : solid_size_factor(c.mesh, opt.level);
}

// Meshes a segment of section `s` and length L in its local frame (axis +z from 0 to L; local x =
// section y, local y = section z).
meshes::SolidMesh mesh_segment(const SectionSpec& s, double L, double h) {
  meshes::MeshOptions mo;
  mo.size = h;
  mo.order = 2;  // tet10 with curved midside nodes on the CAD surfaces
  switch (s.shape) {
    case SectionSpec::Shape::circle:
      return meshes::mesh_rod(L, s.d, mo);
    case SectionSpec::Shape::tube:
      return meshes::mesh_tube(L, s.d, s.d_in, mo);
    case SectionSpec::Shape::rectangle:
      return meshes::mesh_bar(L, s.b, s.h, mo);
    case SectionSpec::Shape::general:
      break;
  }
  throw InputError("section '" + s.name +
                   "' is 'general' (A, I, J only): the solid model needs a shape to mesh");
}

fem::FaceCoupling fem_coupling(FaceCoupling kind) {
  return kind == FaceCoupling::rigid ? fem::FaceCoupling::Rigid : fem::FaceCoupling::Distributing;
}

}  // namespace

SolidModel build_solid_model(const Case& c, const Placement& pl, const SolidOptions& opt) {
  // The beam model with one element per segment carries the exact joint, ground and platform
  // topology; its beams are then swapped for meshed solids between the same end nodes.
  BeamOptions bo;
  bo.elements_per_segment = 1;
  bo.joint_springs = opt.joint_springs;
  BeamModel bm = build_beam_model(c, pl, bo);
  SolidModel sm;
  sm.reference_node = bm.reference_node;
  sm.connector_joints = bm.connector_joints;
  sm.size_factor = level_factor(c, opt);
  sm.h_min = 1e300;
  fem::Model& m = bm.model;
  const std::vector<fem::BeamElement> beams = m.beams;
  m.beams.clear();

  std::map<std::tuple<std::string, long long>, meshes::SolidMesh> cache;
  std::size_t bi = 0;
  for (std::size_t li = 0; li < pl.limbs.size(); ++li) {
    const PlacedLimb& l = pl.limbs[li];
    for (std::size_t s = 0; s < l.segments.size(); ++s, ++bi) {
      STIFFX_CHECK(bi < beams.size(), Error, "solid builder: beam/segment bookkeeping mismatch");
      const PlacedSegment& seg = l.segments[s];
      const fem::BeamElement& be = beams[bi];
      const SectionSpec& sec = c.sections.at(seg.spec->section);
      const double d = section_size(sec);
      const double h = sm.size_factor * d;
      const double L = (seg.end - seg.start).norm();
      // Key by section and length in nanometres: identical legs reuse one mesh.
      const auto key = std::make_tuple(sec.name.empty() ? seg.spec->section : sec.name,
                                       static_cast<long long>(std::llround(L * 1e9)));
      auto it = cache.find(key);
      if (it == cache.end()) it = cache.emplace(key, mesh_segment(sec, L, h)).first;
      const meshes::SolidMesh& mesh = it->second;
      sm.h_min = std::min(sm.h_min, h);
      sm.h_max = std::max(sm.h_max, h);
      sm.n_straightened_elements += mesh.n_straightened_elements;

      // Local frame (x, y, z) = (section y, section z, segment axis): right-handed because the
      // section frame (axis, y, z) is.
      const Vec3 ez = (seg.end - seg.start) / L;
      Vec3 ex = l.section_frame.col(1) - l.section_frame.col(1).dot(ez) * ez;
      ex.normalize();
      Mat3 R;
      R.col(0) = ex;
      R.col(1) = ez.cross(ex);
      R.col(2) = ez;
      std::vector<Vec3> x(mesh.nodes.size());
      for (std::size_t i = 0; i < x.size(); ++i) x[i] = seg.start + R * mesh.nodes[i];

      int mat = -1;
      for (std::size_t k = 0; k < m.materials.size(); ++k)
        if (m.materials[k].name == seg.spec->material) mat = static_cast<int>(k);
      STIFFX_CHECK(mat >= 0, Error, "solid builder: material '" << seg.spec->material << "'");
      const int first = fem::add_solid_mesh(m, x, mesh.tets_vtk_order(), fem::SolidType::Tet10, mat,
                                            static_cast<int>(li));
      sm.n_elements += static_cast<int>(mesh.tets.size());
      sm.n_nodes += static_cast<int>(mesh.nodes.size());
      sm.solid_limb.insert(sm.solid_limb.end(), mesh.tets.size(), static_cast<int>(li));

      // Each end face to its end node; RBE3 weights are the consistent loads of a uniform end
      // stress (fem::consistent_face_weights).
      const std::string base = l.spec->name + ".segment" + std::to_string(s);
      for (const auto& [end, node] : {std::pair<const char*, int>{"end_a", be.node_a},
                                      std::pair<const char*, int>{"end_b", be.node_b}}) {
        const meshes::FaceGroup& face = mesh.face(end);
        std::vector<double> weights;
        if (opt.coupling == FaceCoupling::distributing)
          weights =
              fem::consistent_face_weights(mesh.nodes, face.nodes, face.triangles, mesh.order);
        fem::tie_face(m, first, face.nodes, node, fem_coupling(opt.coupling), base + "." + end,
                      std::move(weights));
      }
    }
  }
  STIFFX_CHECK(bi == beams.size(), Error, "solid builder: beam/segment bookkeeping mismatch");
  sm.model = std::move(m);
  return sm;
}

SolidResult solve_solid(const SolidModel& sm, fem::PlatformStiffnessData& data, bool twist_path) {
  fem::PlatformStiffnessOptions o;
  o.twist_path = twist_path;
  // The default residual bound (1e-8) holds: tet10 + rigid end-face ties reach cond ~1e10, and
  // compute_platform_stiffness restores the residual by iterative refinement instead.
  fem::compute_platform_stiffness(sm.model, sm.reference_node, o, data);
  return fe_result_from(data);
}

}  // namespace stiffx::crossval
