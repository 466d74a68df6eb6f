// stiffx_beam_examples — beam FE against closed forms.
//
// Description: solves a few beam models with the FE core (Timoshenko beams, joint connectors,
// rigid couplings, CHOLMOD) and prints each FE result beside its closed form:
//   1. cantilevers (circle, rectangle): tip deflection PL³/3EI + PL/κGA, rotation ML/EI,
//      axial PL/EA, torsion TL/GJ;
//   2. a fixed-base portal frame: sway P h³ (2+3k) / (12 E I_c (1+6k)) (slope-deflection);
//   3. a Gough–Stewart 6-SPS platform (beam legs, actuated prismatic joints, spherical joints,
//      rigid base and platform): K = Σ kᵢ jᵢ jᵢᵀ, with the legs' idle spins suppressed.
// Sample run:  build/release/fem/stiffx_beam_examples [--vtu DIR]
// Expected result: every row within its tolerance; exit status 0 (1 if a row fails, 2 on error).
#include <cmath>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "core/spatial.hpp"
#include "fem/apps/example_models.hpp"
#include "fem/io/vtk.hpp"
#include "fem/platform_stiffness.hpp"

using namespace stiffx;
using namespace stiffx::fem;

namespace {

struct Row {
  std::string example, quantity, unit;
  double fe, closed_form, tolerance;
};

double tip_value(const Model& m, int tip, int load_dof, int out_dof, double load) {
  PlatformStiffnessData data;
  PlatformStiffnessOptions opt;
  opt.twist_path = false;
  compute_platform_stiffness(m, tip, opt, data);
  return data.C(out_dof, load_dof) * load;
}

void cantilevers(std::vector<Row>& rows) {
  const Material steel = Material::from_E_nu("steel", 210e9, 0.3, 7850);
  const double L = 0.5;
  struct S {
    const char* name;
    Section s;
  };
  for (const S& sc : {S{"circle d=0.1", Section::circle(0.1, 0.3)},
                      S{"rectangle 0.06x0.1", Section::rectangle(0.06, 0.1, 0.3)}}) {
    for (int n_el : {1, 10}) {
      Model m;
      const int root = m.add_node(Vec3::Zero()), tip = m.add_node(Vec3(L, 0, 0));
      m.add_material(steel);
      m.add_section(sc.s);
      m.add_beam_chain(root, tip, n_el, 0, 0, Vec3::UnitY());
      m.add_clamp("root", root);
      const std::string ex =
          std::string("cantilever ") + sc.name + ", " + std::to_string(n_el) + " el";
      const Section& s = sc.s;
      const double P = 1e3, M = 500, T = 300, E = steel.E, G = steel.G;
      rows.push_back({ex, "tip uy under Fy", "m", tip_value(m, tip, 1, 1, P),
                      P * L * L * L / (3 * E * s.Iz) + P * L / (s.ky * G * s.A), 1e-10});
      rows.push_back({ex, "tip uz under Fz", "m", tip_value(m, tip, 2, 2, P),
                      P * L * L * L / (3 * E * s.Iy) + P * L / (s.kz * G * s.A), 1e-10});
      rows.push_back(
          {ex, "tip θz under Mz", "rad", tip_value(m, tip, 5, 5, M), M * L / (E * s.Iz), 1e-10});
      rows.push_back(
          {ex, "tip ux under Fx", "m", tip_value(m, tip, 0, 0, P), P * L / (E * s.A), 1e-10});
      rows.push_back(
          {ex, "tip θx under Mx", "rad", tip_value(m, tip, 3, 3, T), T * L / (G * s.J), 1e-10});
    }
  }
}

void portal(std::vector<Row>& rows) {
  const Material steel = Material::from_E_nu("steel", 210e9, 0.3, 7850);
  const double h = 3, span = 4, P = 1e4, Ic = 8e-5, Ib = 2e-4, A = 100;
  // Shear-rigid, nearly inextensible members: the closed form neglects axial strain, O(I/Ah²).
  const auto b = examples::portal_frame(h, span, steel, Section::general(A, Ic, Ic, 1e-4, 0, 0),
                                        Section::general(A, Ib, Ib, 1e-4, 0, 0), 4);
  const double k = (Ib / span) / (Ic / h);
  rows.push_back({"portal frame h=3 L=4 (E-B, A=100)", "sway under P=10 kN", "m",
                  tip_value(b.model, b.reference_node, 0, 0, P),
                  P * h * h * h * (2 + 3 * k) / (12 * steel.E * Ic * (1 + 6 * k)), 3e-6});
}

void gough_stewart(std::vector<Row>& rows, const std::string& vtu_dir) {
  const Material steel = Material::from_E_nu("steel", 210e9, 0.3, 7850);
  const Section s = Section::circle(0.03, 0.3);
  const double k_act = 5e7;
  const auto b = examples::gough_stewart(0.5, 0.3, 0.6, steel, s, k_act, 2);
  PlatformStiffnessData data;
  compute_platform_stiffness(b.model, b.reference_node, {}, data);
  const Vec3 P = b.model.nodes[b.reference_node].x;
  Mat6 K = Mat6::Zero();
  for (int i = 0; i < 6; ++i) {
    const Vec3 pb = b.model.nodes[b.base_points[i]].x, pp = b.model.nodes[b.platform_points[i]].x;
    const double Lg = (pp - pb).norm();
    const Vec3 si = (pp - pb) / Lg;
    Vec6 j;
    j << si, (pp - P).cross(si);
    K += j * j.transpose() / (Lg / (steel.E * s.A) + 1 / k_act);
  }
  const char* names[6] = {"K_xx", "K_yy", "K_zz", "K_θxθx", "K_θyθy", "K_θzθz"};
  const char* units[6] = {"N/m", "N/m", "N/m", "N·m/rad", "N·m/rad", "N·m/rad"};
  const std::string ex = "Gough-Stewart 6-SPS (" + std::to_string(data.mechanisms.idle.size()) +
                         " idle spins suppressed)";
  for (int i = 0; i < 6; ++i) rows.push_back({ex, names[i], units[i], data.K(i, i), K(i, i), 1e-9});
  rows.push_back({ex, "unit-twist path K_zz", "N/m", data.K_twist(2, 2), K(2, 2), 1e-9});
  if (!vtu_dir.empty()) {
    std::vector<PvdEntry> entries;
    for (int lc = 0; lc < 6; ++lc) {
      const std::string f = "gough_stewart_" + std::to_string(lc) + ".vtu";
      write_vtu(vtu_dir + "/" + f, b.model, data.dofs, data.displacements.col(lc));
      entries.push_back({static_cast<double>(lc), 0, f, "load case " + std::to_string(lc)});
    }
    write_pvd(vtu_dir + "/gough_stewart.pvd", entries);
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::string vtu_dir;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--vtu" && i + 1 < argc) {
      vtu_dir = argv[++i];
    } else {
      std::fprintf(stderr, "usage: %s [--vtu DIR]\n", argv[0]);
      return 2;
    }
  }
  try {
    std::vector<Row> rows;
    cantilevers(rows);
    portal(rows);
    gough_stewart(rows, vtu_dir);
    std::printf("%-44s %-22s %-8s %14s %14s %10s %8s\n", "example", "quantity", "unit", "FE",
                "closed form", "rel. dev", "ok");
    int n_fail = 0;
    for (const Row& r : rows) {
      const double dev = std::abs(r.fe - r.closed_form) / std::abs(r.closed_form);
      const bool ok = dev <= r.tolerance;
      n_fail += !ok;
      std::printf("%-44s %-22s %-8s %14.6e %14.6e %10.2e %8s\n", r.example.c_str(),
                  r.quantity.c_str(), r.unit.c_str(), r.fe, r.closed_form, dev, ok ? "yes" : "NO");
    }
    std::printf("%zu rows, %d outside tolerance\n", rows.size(), n_fail);
    return n_fail == 0 ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "stiffx_beam_examples: %s\n", e.what());
    return 2;
  }
}
