// gmsh front end: builds OpenCASCADE geometry, names joint faces, meshes, extracts plain data.
#include <gmsh.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <mutex>
#include <unordered_map>

#include "core/errors.hpp"
#include "meshes/shapes.hpp"

namespace stiffx::meshes {
namespace {

std::mutex& gmsh_mutex() {
  static std::mutex m;
  return m;
}

// Holds the lock and a fresh gmsh instance for the duration of one meshing call.
class GmshSession {
 public:
  GmshSession() : lock_(gmsh_mutex()) {
    gmsh::initialize(0, nullptr, false);
    gmsh::option::setNumber("General.Terminal", 0);
    gmsh::option::setNumber("General.Verbosity", 1);
    gmsh::model::add("stiffx");
  }
  ~GmshSession() { gmsh::finalize(); }
  GmshSession(const GmshSession&) = delete;
  GmshSession& operator=(const GmshSession&) = delete;

 private:
  std::lock_guard<std::mutex> lock_;
};

struct NamedFaces {
  std::string name;
  std::vector<int> surface_tags;
};

void check_options(const MeshOptions& o) {
  if (!(o.size > 0 && std::isfinite(o.size)))
    throw InputError("mesh size must be positive, got " + std::to_string(o.size), "", 0,
                     "mesh.size");
  if (o.order != 1 && o.order != 2)
    throw InputError("mesh order must be 1 or 2, got " + std::to_string(o.order), "", 0,
                     "mesh.order");
}

// Surfaces whose centroid is within tol of p.
std::vector<int> surfaces_near(const Vec3& p, double tol) {
  gmsh::vectorpair surfaces;
  gmsh::model::getEntities(surfaces, 2);
  std::vector<int> out;
  for (const auto& dt : surfaces) {
    double x, y, z;
    gmsh::model::occ::getCenterOfMass(2, dt.second, x, y, z);
    if ((Vec3(x, y, z) - p).norm() <= tol) out.push_back(dt.second);
  }
  return out;
}

// Meshes the synchronized OCC model and extracts it. `faces` become physical groups.
SolidMesh mesh_and_extract(const std::vector<NamedFaces>& faces, const MeshOptions& o) {
  gmsh::model::occ::synchronize();
  gmsh::vectorpair volumes;
  gmsh::model::getEntities(volumes, 3);
  STIFFX_CHECK(!volumes.empty(), InputError, "geometry holds no solid volume");
  std::vector<int> vtags;
  for (const auto& v : volumes) vtags.push_back(v.second);
  const int pv = gmsh::model::addPhysicalGroup(3, vtags);
  gmsh::model::setPhysicalName(3, pv, "solid");
  std::vector<int> face_groups;
  for (const NamedFaces& f : faces) {
    STIFFX_CHECK(!f.surface_tags.empty(), InputError,
                 "face group '" << f.name << "' matches no CAD face");
    const int pg = gmsh::model::addPhysicalGroup(2, f.surface_tags);
    gmsh::model::setPhysicalName(2, pg, f.name);
    face_groups.push_back(pg);
  }
  gmsh::option::setNumber("Mesh.MeshSizeMax", o.size);
  gmsh::option::setNumber("Mesh.MeshSizeMin", o.size_min);
  gmsh::option::setNumber("Mesh.Algorithm3D", o.algorithm_3d);
  gmsh::option::setNumber("General.NumThreads", o.n_threads);
  // Curved midside nodes on the CAD surfaces (docs/architecture.md, "Measured facts": straight ones
  // over-predict a coarse round rod's deflection by up to 16%).
  gmsh::option::setNumber("Mesh.SecondOrderLinear", 0);
  gmsh::option::setNumber("Mesh.SaveAll", 0);
  if (!o.local.empty()) {
    std::vector<double> fields;
    for (const LocalSize& l : o.local) {
      const int f = gmsh::model::mesh::field::add("Ball");
      gmsh::model::mesh::field::setNumber(f, "Radius", l.radius);
      gmsh::model::mesh::field::setNumber(f, "VIn", l.size);
      gmsh::model::mesh::field::setNumber(f, "VOut", o.size);
      gmsh::model::mesh::field::setNumber(f, "XCenter", l.center.x());
      gmsh::model::mesh::field::setNumber(f, "YCenter", l.center.y());
      gmsh::model::mesh::field::setNumber(f, "ZCenter", l.center.z());
      fields.push_back(f);
    }
    const int fmin = gmsh::model::mesh::field::add("Min");
    gmsh::model::mesh::field::setNumbers(fmin, "FieldsList", fields);
    gmsh::model::mesh::field::setAsBackgroundMesh(fmin);
  }
  gmsh::model::mesh::generate(3);
  if (o.order == 2) gmsh::model::mesh::setOrder(2);
  if (!o.write_msh_path.empty()) {
    gmsh::option::setNumber("Mesh.MshFileVersion", 4.1);
    gmsh::option::setNumber("Mesh.Binary", 0);
    gmsh::write(o.write_msh_path);
  }

  SolidMesh mesh;
  mesh.order = o.order;
  for (int v : vtags) {
    double m;
    gmsh::model::occ::getMass(3, v, m);
    mesh.volume += m;
  }
  // Elements of the volume physical group, node tags compacted in tag order.
  const int tet_type = o.order == 2 ? 11 : 4;
  const int npe = o.order == 2 ? 10 : 4;
  std::vector<std::size_t> all_node_tags;
  std::vector<std::vector<std::size_t>> conn_per_volume;
  for (int v : vtags) {
    std::vector<std::size_t> et, nt;
    gmsh::model::mesh::getElementsByType(tet_type, et, nt, v);
    conn_per_volume.push_back(nt);
  }
  std::vector<std::size_t> node_tags;
  std::vector<double> coord, param;
  gmsh::model::mesh::getNodes(node_tags, coord, param, -1, -1, true, false);
  std::unordered_map<std::size_t, int> index_of_tag;
  {
    std::vector<std::size_t> used;
    for (const auto& c : conn_per_volume) used.insert(used.end(), c.begin(), c.end());
    std::sort(used.begin(), used.end());
    used.erase(std::unique(used.begin(), used.end()), used.end());
    std::unordered_map<std::size_t, std::size_t> pos;
    pos.reserve(node_tags.size());
    for (std::size_t i = 0; i < node_tags.size(); ++i) pos[node_tags[i]] = i;
    mesh.nodes.reserve(used.size());
    index_of_tag.reserve(used.size());
    for (std::size_t t : used) {
      const std::size_t p = pos.at(t);
      index_of_tag[t] = static_cast<int>(mesh.nodes.size());
      mesh.nodes.push_back(
          o.placement.apply(Vec3(coord[3 * p], coord[3 * p + 1], coord[3 * p + 2])));
    }
  }
  for (const auto& c : conn_per_volume) {
    for (std::size_t e = 0; e + npe <= c.size(); e += npe) {
      std::array<int, 10> t{};
      for (int a = 0; a < npe; ++a) t[a] = index_of_tag.at(c[e + a]);
      mesh.tets.push_back(t);
    }
  }
  STIFFX_CHECK(!mesh.tets.empty(), InputError, "gmsh produced no tetrahedra");
  // gmsh 4.8 places curved midside nodes on the CAD without checking validity: at re-entrant
  // edges (a stepped rod's shoulder) a curved element can fold over. Straighten those (a tiny
  // fraction; reported in n_straightened_elements) rather than solve on a negative det J.
  straighten_invalid_elements(mesh);
  STIFFX_CHECK(min_scaled_jacobian(mesh) > 0.0, InputError,
               "mesh has invalid elements even with straight edges (degenerate tetrahedra)");
  // Face groups: triangles of every surface of the group.
  const int tri_type = o.order == 2 ? 9 : 2;
  const int npt = o.order == 2 ? 6 : 3;
  for (std::size_t g = 0; g < faces.size(); ++g) {
    FaceGroup fg;
    fg.name = faces[g].name;
    Vec3 c_acc = Vec3::Zero();
    for (int s : faces[g].surface_tags) {
      std::vector<std::size_t> et, nt;
      gmsh::model::mesh::getElementsByType(tri_type, et, nt, s);
      for (std::size_t e = 0; e + npt <= nt.size(); e += npt) {
        std::array<int, 6> tri{-1, -1, -1, -1, -1, -1};
        for (int a = 0; a < npt; ++a) {
          tri[a] = index_of_tag.at(nt[e + a]);
          fg.nodes.push_back(tri[a]);
        }
        fg.triangles.push_back(tri);
      }
      double area, x, y, z;
      gmsh::model::occ::getMass(2, s, area);
      gmsh::model::occ::getCenterOfMass(2, s, x, y, z);
      fg.area += area;
      c_acc += area * Vec3(x, y, z);
    }
    std::sort(fg.nodes.begin(), fg.nodes.end());
    fg.nodes.erase(std::unique(fg.nodes.begin(), fg.nodes.end()), fg.nodes.end());
    fg.centroid = o.placement.apply(c_acc / fg.area);
    mesh.faces.push_back(std::move(fg));
  }
  return mesh;
}

// Runs `build` (geometry) and the meshing inside one guarded gmsh session, converting gmsh's
// exceptions into InputError.
SolidMesh run(const MeshOptions& o, const std::function<std::vector<NamedFaces>()>& build) {
  check_options(o);
  GmshSession session;
  try {
    return mesh_and_extract(build(), o);
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(std::string("gmsh: ") + e.what());
  } catch (...) {
    std::string msg;
    gmsh::logger::getLastError(msg);
    throw InputError("gmsh failed: " + msg);
  }
}

std::vector<NamedFaces> end_faces(double length, double scale) {
  const double tol = 1e-7 * scale;
  return {{"end_a", surfaces_near(Vec3(0, 0, 0), tol)},
          {"end_b", surfaces_near(Vec3(0, 0, length), tol)}};
}

}  // namespace

SolidMesh mesh_stepped_rod(const std::vector<RodSegment>& segments, const MeshOptions& options) {
  STIFFX_CHECK(!segments.empty(), InputError, "stepped rod needs at least one segment");
  double L = 0, dmax = 0;
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const RodSegment& s = segments[i];
    STIFFX_CHECK(
        s.length > 0 && s.outer_diameter > 0 && s.inner_diameter >= 0 &&
            s.inner_diameter < s.outer_diameter,
        InputError,
        "rod segment " << i << ": need length > 0 and 0 <= inner < outer diameter, got L = "
                       << s.length << ", D = " << s.outer_diameter << ", d = " << s.inner_diameter);
    if (i > 0) {
      const RodSegment& p = segments[i - 1];
      STIFFX_CHECK(s.outer_diameter > p.inner_diameter && p.outer_diameter > s.inner_diameter,
                   InputError, "rod segments " << i - 1 << " and " << i << " do not overlap");
    }
    L += s.length;
    dmax = std::max(dmax, s.outer_diameter);
  }
  return run(options, [&] {
    gmsh::vectorpair parts;
    double z = 0;
    for (const RodSegment& s : segments) {
      int tag = gmsh::model::occ::addCylinder(0, 0, z, 0, 0, s.length, 0.5 * s.outer_diameter);
      if (s.inner_diameter > 0) {
        const int bore =
            gmsh::model::occ::addCylinder(0, 0, z, 0, 0, s.length, 0.5 * s.inner_diameter);
        gmsh::vectorpair out;
        std::vector<gmsh::vectorpair> map;
        gmsh::model::occ::cut({{3, tag}}, {{3, bore}}, out, map);
        tag = out.at(0).second;
      }
      parts.push_back({3, tag});
      z += s.length;
    }
    if (parts.size() > 1) {
      gmsh::vectorpair out;
      std::vector<gmsh::vectorpair> map;
      gmsh::model::occ::fuse({parts[0]}, gmsh::vectorpair(parts.begin() + 1, parts.end()), out,
                             map);
    }
    gmsh::model::occ::synchronize();
    return end_faces(L, std::max(L, dmax));
  });
}

SolidMesh mesh_rod(double length, double diameter, const MeshOptions& options) {
  return mesh_stepped_rod({{length, diameter, 0.0}}, options);
}

SolidMesh mesh_tube(double length, double outer_diameter, double inner_diameter,
                    const MeshOptions& options) {
  STIFFX_CHECK(inner_diameter > 0, InputError, "tube inner diameter must be > 0");
  return mesh_stepped_rod({{length, outer_diameter, inner_diameter}}, options);
}

SolidMesh mesh_bar(double length, double width, double height, const MeshOptions& options) {
  STIFFX_CHECK(length > 0 && width > 0 && height > 0, InputError,
               "bar dimensions must be positive");
  return run(options, [&] {
    gmsh::model::occ::addBox(-0.5 * width, -0.5 * height, 0, width, height, length);
    gmsh::model::occ::synchronize();
    return end_faces(length, std::max({length, width, height}));
  });
}

SolidMesh mesh_plate(double size_x, double size_y, double thickness,
                     const std::vector<PlatePad>& pads, const MeshOptions& options) {
  STIFFX_CHECK(size_x > 0 && size_y > 0 && thickness > 0, InputError,
               "plate dimensions must be positive");
  for (const PlatePad& p : pads)
    STIFFX_CHECK(p.radius > 0 && std::abs(p.x) + p.radius < 0.5 * size_x &&
                     std::abs(p.y) + p.radius < 0.5 * size_y,
                 InputError, "plate pad '" << p.name << "' must lie inside the plate face");
  return run(options, [&] {
    const int box =
        gmsh::model::occ::addBox(-0.5 * size_x, -0.5 * size_y, 0, size_x, size_y, thickness);
    gmsh::vectorpair disks;
    for (const PlatePad& p : pads)
      disks.push_back(
          {2, gmsh::model::occ::addDisk(p.x, p.y, p.top ? thickness : 0.0, p.radius, p.radius)});
    std::vector<gmsh::vectorpair> map;
    if (!disks.empty()) {
      gmsh::vectorpair out;
      gmsh::model::occ::fragment({{3, box}}, disks, out, map);
    }
    gmsh::model::occ::synchronize();
    // The fragment map gives, for each input (the box, then every disk), the surfaces it became:
    // a pad is exactly what its disk became (a centroid test would also catch the remainder of a
    // face when a pad is centred on it).
    std::vector<NamedFaces> named;
    std::vector<int> pad_surfaces;
    for (std::size_t i = 0; i < pads.size(); ++i) {
      NamedFaces nf{pads[i].name, {}};
      for (const auto& dt : map.at(i + 1))
        if (dt.first == 2) nf.surface_tags.push_back(dt.second);
      pad_surfaces.insert(pad_surfaces.end(), nf.surface_tags.begin(), nf.surface_tags.end());
      named.push_back(nf);
    }
    // Remainders of the top and bottom faces: planar surfaces at z = t / z = 0 not in a pad.
    NamedFaces top{"top", {}}, bottom{"bottom", {}};
    gmsh::vectorpair surfaces;
    gmsh::model::getEntities(surfaces, 2);
    for (const auto& dt : surfaces) {
      if (std::find(pad_surfaces.begin(), pad_surfaces.end(), dt.second) != pad_surfaces.end())
        continue;
      double x0, y0, z0, x1, y1, z1;
      gmsh::model::getBoundingBox(2, dt.second, x0, y0, z0, x1, y1, z1);
      // OCC bounding boxes are enlarged by the shape tolerance (~1e-7 absolute): compare
      // against a looser flatness bound, far below the plate thickness.
      const double tol_bb = 1e-3 * thickness;
      if (std::abs(z1 - z0) > 2 * tol_bb) continue;
      const double zc = 0.5 * (z0 + z1);
      if (std::abs(zc - thickness) <= tol_bb) top.surface_tags.push_back(dt.second);
      if (std::abs(zc) <= tol_bb) bottom.surface_tags.push_back(dt.second);
    }
    named.push_back(top);
    named.push_back(bottom);
    return named;
  });
}

SolidMesh mesh_step_file(const std::string& path, const std::vector<FaceSelector>& faces,
                         const MeshOptions& options, double scale) {
  STIFFX_CHECK(scale > 0, InputError, "STEP scale must be positive");
  return run(options, [&] {
    gmsh::vectorpair imported;
    try {
      gmsh::model::occ::importShapes(path, imported, true, "step");
    } catch (...) {
      throw InputError("cannot import STEP file", path);
    }
    STIFFX_CHECK(!imported.empty(), InputError, "STEP file '" << path << "' holds no solid");
    if (scale != 1.0) gmsh::model::occ::dilate(imported, 0, 0, 0, scale, scale, scale);
    gmsh::model::occ::synchronize();
    std::vector<NamedFaces> named;
    for (const FaceSelector& f : faces) {
      named.push_back({f.name, surfaces_near(f.point, f.tolerance)});
      if (named.back().surface_tags.empty())
        throw InputError("STEP face selector '" + f.name + "': no face centroid within " +
                             std::to_string(f.tolerance) + " m of the point",
                         path, 0, "faces." + f.name);
    }
    return named;
  });
}

}  // namespace stiffx::meshes
