#pragma once
// A structured, straight-edged tet10 mesh of a rectangular column [0,b]×[0,h]×[0,L] (shared by
// tests/fem/solid_buckling_test.cpp and bench/buckling): nx × ny × nz hexahedra, each split into
// the six Kuhn tetrahedra around its main diagonal (conforming: every face diagonal runs in the
// + direction), midside nodes at the edge midpoints. Clamped at z = 0 (every node of the face,
// three translations), a compressive force P along −z at z = L as the consistent load of a
// uniform traction: on a quadratic triangle of area A, corners 0 and midsides P·A/(3·bh).
#include <algorithm>
#include <array>
#include <map>
#include <vector>

#include "fem/model.hpp"
#include "fem/solid_assembly.hpp"

namespace stiffx::fem::testing {

struct StructuredColumn {
  Model model;
  VecX load;                                      ///< full dofs: the tip force P = 1 N
  std::vector<std::pair<int, Wrench>> tip_loads;  ///< the same as (node, wrench), for ccx
  int n_tets = 0;
};

inline StructuredColumn structured_column(double b, double h, double L, int nx, int ny, int nz,
                                          const Material& material, double P = 1.0) {
  StructuredColumn c;
  const int mx = 2 * nx + 1, my = 2 * ny + 1, mz = 2 * nz + 1;  // the doubled grid
  const auto id = [&](int i, int j, int k) { return i + mx * (j + my * k); };
  std::vector<Vec3> nodes(static_cast<std::size_t>(mx) * my * mz);
  for (int k = 0; k < mz; ++k)
    for (int j = 0; j < my; ++j)
      for (int i = 0; i < mx; ++i)
        nodes[id(i, j, k)] = Vec3(b * i / (2.0 * nx), h * j / (2.0 * ny), L * k / (2.0 * nz));
  static const int perm[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  static const int edge[6][2] = {{0, 1}, {1, 2}, {2, 0}, {0, 3}, {1, 3}, {2, 3}};
  std::vector<std::array<int, 10>> tets;
  tets.reserve(6 * static_cast<std::size_t>(nx) * ny * nz);
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        for (const auto& p : perm) {
          std::array<std::array<int, 3>, 4> v;  // doubled-grid indices of the corners
          v[0] = {2 * i, 2 * j, 2 * k};
          for (int s = 0; s < 3; ++s) {
            v[s + 1] = v[s];
            v[s + 1][p[s]] += 2;
          }
          const auto x = [&](int a) { return nodes[id(v[a][0], v[a][1], v[a][2])]; };
          Mat3 J;
          J << x(1) - x(0), x(2) - x(0), x(3) - x(0);
          if (J.determinant() < 0) std::swap(v[1], v[2]);  // right-handed node order
          std::array<int, 10> t{};
          for (int a = 0; a < 4; ++a) t[a] = id(v[a][0], v[a][1], v[a][2]);
          for (int e = 0; e < 6; ++e) {
            const auto& p0 = v[edge[e][0]];
            const auto& p1 = v[edge[e][1]];
            t[4 + e] = id((p0[0] + p1[0]) / 2, (p0[1] + p1[1]) / 2, (p0[2] + p1[2]) / 2);
          }
          tets.push_back(t);
        }
  const int mat = c.model.add_material(material);
  const int first = add_solid_mesh(c.model, nodes, tets, SolidType::tet10, mat);
  c.n_tets = static_cast<int>(tets.size());
  for (int j = 0; j < my; ++j)
    for (int i = 0; i < mx; ++i) {
      Support s;
      s.name = "clamp";
      s.node = first + id(i, j, 0);
      c.model.add_support(s);
    }
  // Tip traction: faces of the tets with their three corners on z = L.
  std::map<int, double> fz;
  static const int faces[4][6] = {
      {0, 1, 2, 4, 5, 6}, {0, 1, 3, 4, 8, 7}, {1, 2, 3, 5, 9, 8}, {0, 2, 3, 6, 9, 7}};
  for (const auto& t : tets)
    for (const auto& f : faces) {
      if (nodes[t[f[0]]].z() < L * (1 - 1e-12) || nodes[t[f[1]]].z() < L * (1 - 1e-12) ||
          nodes[t[f[2]]].z() < L * (1 - 1e-12))
        continue;
      const double A =
          0.5 * (nodes[t[f[1]]] - nodes[t[f[0]]]).cross(nodes[t[f[2]]] - nodes[t[f[0]]]).norm();
      for (int m = 3; m < 6; ++m) fz[first + t[f[m]]] -= P * A / (3 * b * h);
    }
  c.load = VecX::Zero(3 * static_cast<int>(c.model.nodes.size()));
  for (const auto& [n, f] : fz) {
    c.load(3 * n + 2) = f;
    Wrench w = Wrench::Zero();
    w(2) = f;
    c.tip_loads.push_back({n, w});
  }
  return c;
}

}  // namespace stiffx::fem::testing
