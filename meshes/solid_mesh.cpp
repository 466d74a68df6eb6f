#include "meshes/solid_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "core/errors.hpp"

namespace stiffx::meshes {
namespace {

// Tet10 shape-function derivatives in gmsh node order (midsides 01, 12, 20, 30, 32, 31).
Eigen::Matrix<double, 10, 3> dshape_gmsh(double x, double y, double z) {
  const double L[4] = {1 - x - y - z, x, y, z};
  static const double dL[4][3] = {{-1, -1, -1}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  static const int edge[6][2] = {{0, 1}, {1, 2}, {2, 0}, {3, 0}, {3, 2}, {3, 1}};
  Eigen::Matrix<double, 10, 3> d;
  for (int k = 0; k < 3; ++k) {
    for (int a = 0; a < 4; ++a) d(a, k) = (4 * L[a] - 1) * dL[a][k];
    for (int e = 0; e < 6; ++e) {
      const int i = edge[e][0], j = edge[e][1];
      d(4 + e, k) = 4 * (dL[i][k] * L[j] + L[i] * dL[j][k]);
    }
  }
  return d;
}

const std::vector<std::array<double, 4>>& sample_points() {
  // (ξ, η, ζ, weight); weight > 0 only for the 4 Gauss points.
  static const std::vector<std::array<double, 4>> pts = [] {
    const double a = (5 + 3 * std::sqrt(5.0)) / 20, b = (5 - std::sqrt(5.0)) / 20;
    return std::vector<std::array<double, 4>>{
        {b, b, b, 1.0 / 24}, {a, b, b, 1.0 / 24}, {b, a, b, 1.0 / 24}, {b, b, a, 1.0 / 24},
        {0, 0, 0, 0},        {1, 0, 0, 0},        {0, 1, 0, 0},        {0, 0, 1, 0},
        {.5, 0, 0, 0},       {.5, .5, 0, 0},      {0, .5, 0, 0},       {0, 0, .5, 0},
        {0, .5, .5, 0},      {.5, 0, .5, 0}};
  }();
  return pts;
}

}  // namespace

const FaceGroup& SolidMesh::face(const std::string& name) const {
  for (const FaceGroup& f : faces)
    if (f.name == name) return f;
  std::ostringstream os;
  for (const FaceGroup& f : faces) os << " '" << f.name << "'";
  throw InputError("mesh has no face group '" + name + "'; available:" + os.str());
}

std::vector<std::array<int, 10>> SolidMesh::tets_vtk_order() const {
  std::vector<std::array<int, 10>> out(tets.size());
  for (std::size_t e = 0; e < tets.size(); ++e) {
    if (order == 1) {
      out[e] = tets[e];
    } else {
      for (int i = 0; i < 10; ++i) out[e][i] = tets[e][kGmshToVtkTet10[i]];
    }
  }
  return out;
}

double scaled_jacobian(const SolidMesh& mesh, std::size_t e) {
  const auto& t = mesh.tets[e];
  if (mesh.order == 1) {
    Mat3 J;
    for (int k = 0; k < 3; ++k) J.col(k) = mesh.nodes[t[k + 1]] - mesh.nodes[t[0]];
    return J.determinant() > 0 ? 1.0 : -1.0;
  }
  Eigen::Matrix<double, 3, 10> X;
  for (int a = 0; a < 10; ++a) X.col(a) = mesh.nodes[t[a]];
  double vol = 0, dmin = std::numeric_limits<double>::infinity();
  for (const auto& p : sample_points()) {
    const double d = (X * dshape_gmsh(p[0], p[1], p[2])).determinant();
    vol += p[3] * d;
    dmin = std::min(dmin, d);
  }
  return vol > 0 ? dmin / (6 * vol) : -1.0;
}

double min_scaled_jacobian(const SolidMesh& mesh) {
  double worst = std::numeric_limits<double>::infinity();
  for (std::size_t e = 0; e < mesh.tets.size(); ++e)
    worst = std::min(worst, scaled_jacobian(mesh, e));
  return worst;
}

int straighten_invalid_elements(SolidMesh& mesh, double threshold) {
  if (mesh.order != 2) return 0;
  static const int edge[6][2] = {{0, 1}, {1, 2}, {2, 0}, {3, 0}, {3, 2}, {3, 1}};  // gmsh
  std::vector<char> done(mesh.tets.size(), 0);
  int n = 0;
  for (int pass = 0; pass < 10; ++pass) {
    bool changed = false;
    for (std::size_t e = 0; e < mesh.tets.size(); ++e) {
      if (scaled_jacobian(mesh, e) > threshold) continue;
      const auto& t = mesh.tets[e];
      for (int k = 0; k < 6; ++k)
        mesh.nodes[t[4 + k]] = 0.5 * (mesh.nodes[t[edge[k][0]]] + mesh.nodes[t[edge[k][1]]]);
      if (!done[e]) ++n;
      done[e] = 1;
      changed = true;
    }
    if (!changed) break;
  }
  mesh.n_straightened_elements += n;
  return n;
}

double mesh_volume(const SolidMesh& mesh) {
  double v = 0;
  Eigen::Matrix<double, 3, 10> X;
  for (const auto& t : mesh.tets) {
    if (mesh.order == 1) {
      Mat3 J;
      for (int k = 0; k < 3; ++k) J.col(k) = mesh.nodes[t[k + 1]] - mesh.nodes[t[0]];
      v += J.determinant() / 6;
      continue;
    }
    for (int a = 0; a < 10; ++a) X.col(a) = mesh.nodes[t[a]];
    for (int g = 0; g < 4; ++g) {
      const auto& p = sample_points()[g];
      v += p[3] * (X * dshape_gmsh(p[0], p[1], p[2])).determinant();
    }
  }
  return v;
}

}  // namespace stiffx::meshes
