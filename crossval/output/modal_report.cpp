#include "crossval/output/modal_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/dof_names.hpp"
#include "crossval/output/format.hpp"

namespace stiffx::crossval {
namespace {

/// The FE platform mode (0-based) of `k` that pairs best with analytic mode j, or −1. Limb modes
/// are left out: their platform twist is tiny and its direction says nothing about the pairing.
int paired_mode(const PoseModal& pm, ModelKind k, int j) {
  const MatX& mac = pm.mac_with_analytic[index_of(k)];
  int best = -1;
  for (int i = 0; i < mac.rows(); ++i)
    if (pm.model(k).modes[i].platform_mode && pm.model(k).modes[i].analytic_pair == j &&
        (best < 0 || mac(i, j) > mac(best, j)))
      best = i;
  return best;
}

std::string mode_cell(const ModeResult& m) {
  return fmt(m.frequency_hz, 5) + (m.platform_mode ? "" : " (limb)");
}

// A MAC to three decimals (1.000 for a matching subspace).
std::string mac_text(double mac) {
  char b[16];
  std::snprintf(b, sizeof b, "%.3f", mac);
  return b;
}

// "—" for a limb mode (no MAC below the platform-energy floor), else "analytic mode (MAC)"; the
// MAC of a cluster is its subspace MAC.
std::string mac_cell(const ModeResult& r) {
  if (!r.platform_mode || r.analytic_pair < 0) return "\u2014";
  return std::to_string(r.analytic_pair + 1) + " (" + mac_text(r.analytic_mac) + ")";
}

// "k–l" for a mode in a cluster of several (1-based modes), empty for a single mode.
std::string cluster_cell(const ModelModes& mm, const ModeResult& r) {
  if (r.cluster < 0) return "";
  const ModeCluster& c = mm.clusters[r.cluster];
  if (c.count == 1) return "";
  return std::to_string(c.first + 1) + "\u2013" + std::to_string(c.first + c.count);
}

std::string sturm_text(const ModelModes& mm) {
  const SturmSummary& s = mm.sturm;
  if (!s.computed) return "Sturm count: not computed.";
  std::string t = "Sturm count: K \u2212 \u03c3M at \u03c3 = " + fmt(s.sigma, 6) +
                  " rad\u00b2/s\u00b2 has " + std::to_string(s.negative) +
                  " negative pivots (eigenvalues below \u03c3), " + std::to_string(s.found) +
                  " modes found below it";
  if (s.cut_cluster_partners > 0)
    t += "; " + std::to_string(s.cut_cluster_partners) +
         " partner(s) of the last mode within 1e-6 of it, not asked for";
  return t + (s.passed ? ": no mode missed." : ": FAILED, a mode was missed.");
}

}  // namespace

std::string effective_mass_svg(const ModelModes& m, const Mat6& Mp) {
  (void)Mp;
  Vec6 total = Vec6::Zero();
  for (const ModeResult& r : m.modes) total += r.effective_mass;
  const int n = static_cast<int>(m.modes.size());
  const double row = 22, left = 120, W = 640, bar_w = (W - left - 20) / 6.0;
  const double H = 40 + row * n;
  std::ostringstream os;
  os << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H
     << "\" role=\"img\" aria-label=\"effective modal masses\">\n";
  for (int j = 0; j < 6; ++j)
    os << "<text x=\"" << left + j * bar_w + 4 << "\" y=\"16\" font-size=\"12\" "
       << "font-family=\"sans-serif\">" << kDofNames[j] << "</text>\n";
  for (int i = 0; i < n; ++i) {
    const ModeResult& r = m.modes[i];
    const double y = 26 + i * row;
    os << "<text x=\"4\" y=\"" << y + 13 << "\" font-size=\"12\" font-family=\"sans-serif\">"
       << i + 1 << ": " << fmt(r.frequency_hz, 4) << " Hz</text>\n";
    for (int j = 0; j < 6; ++j) {
      // Fraction of the effective mass the computed modes hold in this direction.
      const double f = total(j) > 0 ? r.effective_mass(j) / total(j) : 0.0;
      os << "<rect x=\"" << left + j * bar_w << "\" y=\"" << y << "\" width=\""
         << std::max(0.5, f * (bar_w - 6)) << "\" height=\"" << row - 6 << "\" fill=\""
         << (r.platform_mode ? "#1f77b4" : "#ff7f0e") << "\"><title>" << kDofNames[j] << ": "
         << fmt(r.effective_mass(j), 4) << " (" << pct(f) << ")</title></rect>\n";
    }
  }
  os << "</svg>\n";
  return os.str();
}

namespace {

// The section's preamble: what each model's modes are, the platform mass and its source, and the
// limb point masses only the FE models carry.
void modal_intro(Document& d, const PoseModal& pm) {
  d.paragraph(
      "Analytic: the rigid platform on the limbs' static stiffness, eig(K, M_platform), massless "
      "limbs (6 modes). Beam and solid: the FE models with the materials' densities and the "
      "platform's rigid mass at its reference node, the " +
      std::to_string(pm.n_modes) +
      " lowest modes (shift-invert Lanczos on one Cholesky factor; each mode's relative residual "
      "\u2016K\u03c6 \u2212 \u03bbM\u03c6\u2016 / (\u03bb\u2016M\u03c6\u2016) is gated at "
      "1e-6 and a Sturm count checks that no mode below the last was missed). A mode is a "
      "platform mode when the platform holds at least half of its kinetic energy, else a limb "
      "mode (greyed, no MAC). FE modes are paired with the analytic ones by the MAC of their "
      "platform twists (weighted by the platform mass); modes within 1e-4 in frequency form a "
      "cluster, paired as one subspace (subspace MAC: the smallest cos\u00b2 of the principal "
      "angles). Rayleigh: the analytic estimate with each leg's kinetic-energy share (m_leg/3 for "
      "a uniform leg pinned at its base) lumped at its platform joint" +
      (pm.rayleigh.available ? " (" + fmt(pm.rayleigh.added_mass_kg, 4) + " kg in all)" : "") +
      ". Platform mass about the reference point: " + fmt(pm.platform_mass(0, 0), 5) +
      " kg; mass source: " + (pm.mass_source.empty() ? "not stated" : pm.mass_source) + ".");
  if (!pm.limb_point_masses.empty()) {
    std::string list;
    for (const std::string& s : pm.limb_point_masses) list += (list.empty() ? "" : "; ") + s;
    d.paragraph("Point masses on limb joints (" + fmt(pm.limb_point_mass, 5) +
                " kg in all), in the FE models only, at each joint's outboard node (the side "
                "toward the platform): " +
                list + ". The analytic model's rigid platform does not carry them.");
  }
}

// The analytic modes side by side with the FE platform modes each pairs with by MAC.
void paired_modes_table(Document& d, const PoseModal& pm) {
  const ModelModes& an = pm.model(ModelKind::analytic);
  Table t;
  const RayleighEstimate& ray = pm.rayleigh;
  t.head = {"analytic mode",          "analytic [Hz]",     "+ Rayleigh leg mass [Hz]",
            "beam [Hz] (mode, MAC)",  "beam vs analytic",  "beam vs Rayleigh",
            "solid [Hz] (mode, MAC)", "solid vs analytic", "solid vs Rayleigh"};
  for (int j = 0; an.available && j < 6; ++j) {
    std::vector<std::string> r{std::to_string(j + 1), fmt(an.modes[j].frequency_hz, 5),
                               ray.available ? fmt(ray.frequency_hz(j), 5) : "n/a"};
    for (ModelKind k : {ModelKind::beam, ModelKind::solid}) {
      const ModelModes& mm = pm.model(k);
      const int i = mm.available ? paired_mode(pm, k, j) : -1;
      if (i < 0) {
        r.push_back(mm.available ? "no platform mode among the computed ones" : "n/a");
        r.push_back("");
        r.push_back("");
      } else {
        r.push_back(mode_cell(mm.modes[i]) + " (" + std::to_string(i + 1) + ", " +
                    mac_text(mm.modes[i].analytic_mac) + ")");
        r.push_back(signed_pct(mm.modes[i].frequency_hz, an.modes[j].frequency_hz));
        r.push_back(ray.available ? signed_pct(mm.modes[i].frequency_hz, ray.frequency_hz(j)) : "");
      }
    }
    t.rows.push_back(r);
  }
  if (an.available) {
    d.table(t);
  } else {
    d.paragraph("Analytic modes not available: " + an.status);
  }
}

// One FE model's modes in full: frequencies and kinds, the MAC matrix against the analytic modes,
// and the effective modal masses (table and bars).
void fe_model_modes(Document& d, const PoseModal& pm, ModelKind k, int h) {
  const ModelModes& mm = pm.model(k);
  d.heading(h + 1, std::string(to_string(k)) + " model modes");
  if (!mm.available) {
    d.paragraph("not available: " + mm.status);
    return;
  }
  d.paragraph("Total mass " + fmt(mm.total_mass, 5) + " kg, " + std::to_string(mm.n_reduced_dofs) +
              " reduced dofs, " + fmt(mm.seconds, 3) + " s" +
              (mm.condensed ? " (condensed exactly onto the dofs that carry mass)" : "") + ".");
  Table m;
  m.head = {"mode",    "f [Hz]",         "kind",          "platform energy",
            "cluster", "analytic (MAC)", "rel. residual", "backward error"};
  for (std::size_t i = 0; i < mm.modes.size(); ++i) {
    const ModeResult& r = mm.modes[i];
    m.rows.push_back({std::to_string(i + 1), fmt(r.frequency_hz, 5),
                      r.platform_mode ? "platform" : "limb", pct(r.platform_energy),
                      cluster_cell(mm, r), mac_cell(r), fmt(r.relative_residual, 2),
                      fmt(r.residual, 2)});
    m.muted.push_back(!r.platform_mode);
  }
  d.table(m);
  d.paragraph(sturm_text(mm));
  const MatX& mac = pm.mac_with_analytic[index_of(k)];
  if (mac.size() > 0) {
    Table x;
    x.head = {"MAC: " + std::string(to_string(k)) + " mode \\ analytic mode"};
    for (int j = 0; j < mac.cols(); ++j) x.head.push_back(std::to_string(j + 1));
    for (int i = 0; i < mac.rows(); ++i) {
      std::vector<std::string> r{std::to_string(i + 1)};
      for (int j = 0; j < mac.cols(); ++j) r.push_back(fmt(mac(i, j), 2));
      x.rows.push_back(r);
      x.muted.push_back(!mm.modes[i].platform_mode);  // a limb mode's MACs mean nothing
    }
    d.table(x);
  }
  Table e;
  e.head = {"mode", "m_eff x [kg]", "y", "z", "θx [kg·m²]", "θy", "θz"};
  for (std::size_t i = 0; i < mm.modes.size(); ++i) {
    std::vector<std::string> r{std::to_string(i + 1)};
    for (int j = 0; j < 6; ++j) r.push_back(fmt(mm.modes[i].effective_mass(j), 3));
    e.rows.push_back(r);
  }
  d.paragraph("Effective modal masses about the reference point (base frame):");
  d.table(e);
  d.svg(effective_mass_svg(mm, pm.platform_mass));
}

}  // namespace

void modal_section(Document& d, const PoseRun& pose, int h) {
  if (!pose.modal) return;
  const PoseModal& pm = *pose.modal;
  d.heading(h, "Natural modes");
  modal_intro(d, pm);
  paired_modes_table(d, pm);
  for (ModelKind k : {ModelKind::beam, ModelKind::solid}) fe_model_modes(d, pm, k, h);
}

}  // namespace stiffx::crossval
