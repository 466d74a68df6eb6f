#include "crossval/output/loaded_report.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/dof_names.hpp"
#include "crossval/output/format.hpp"
#include "crossval/output/report_tables.hpp"

namespace stiffx::crossval {
namespace {

std::string preload_text(const PoseLoaded& l) {
  std::string w;
  for (int i = 0; i < 6; ++i)
    w += std::string(i ? ", " : "") + kLoadNames[i] + " = " + fmt(l.preload[i]) +
         (i < 3 ? " N" : " N·m");
  std::string s = "Preload held at the reference point (base frame): " + w + "; " +
                  (l.follower ? "a follower load (fixed in the platform frame)"
                              : "a dead load (fixed in the base frame)") +
                  ".";
  if (!l.gravity.isZero())
    s += " Gravity [" + fmt(l.gravity[0]) + ", " + fmt(l.gravity[1]) + ", " + fmt(l.gravity[2]) +
         "] m/s² loads the beam model's links with their own weight (the analytic model has "
         "massless limbs).";
  return s +
         " K_t = ∂w/∂δx: w the wrench that holds the platform at the pose x, δx = (δp, δθ), "
         "R' = exp([δθ]×) R. A dead moment m makes K_t non-symmetric: its antisymmetric part "
         "is −½[m]× in the rotation block.";
}

std::string cell(double v) {
  return std::isfinite(v) ? fmt(v, 5) : std::string("—");
}

// Per limb: the analytic leg force, the beam model's axial force and the Euler check.
Table forces_table(const PoseLoaded& l) {
  Table t;
  t.head = {"limb", "analytic t [N]", "beam N [N]", "P_E [N]", "P_cr (shear) [N]", "Euler margin"};
  for (std::size_t i = 0; i < l.limbs.size(); ++i) {
    auto at = [i](const std::vector<double>& v) {
      return i < v.size() ? v[i] : std::numeric_limits<double>::quiet_NaN();
    };
    const LegMargin* g = i < l.analytic.legs.size() ? &l.analytic.legs[i] : nullptr;
    t.rows.push_back(
        {l.limbs[i], cell(at(l.analytic.limb_forces)), cell(at(l.beam.limb_forces)),
         g ? cell(g->euler_load) : "—", g ? cell(g->critical_load) : "—",
         g ? (g->margin == std::numeric_limits<double>::infinity() ? "tension" : cell(g->margin))
           : "—"});
  }
  return t;
}

// (beam − analytic) / max |ΔK_analytic|, entry by entry: relative to the change's scale, since
// the change has no natural diagonal scale (it is not definite).
Table change_deviation_table(const Mat6& beam, const Mat6& an) {
  Table t;
  t.head = {""};
  for (auto n : kDofNames) t.head.push_back(n);
  const double scale = an.cwiseAbs().maxCoeff();
  for (int i = 0; i < 6; ++i) {
    std::vector<std::string> r{kDofNames[i]};
    for (int j = 0; j < 6; ++j) r.push_back(fmt((beam(i, j) - an(i, j)) / scale, 2));
    t.rows.push_back(r);
  }
  return t;
}

Table buckling_table(const LoadedModel& b, bool solid = false) {
  Table t;
  t.head = {"mode", "load factor λ", "limb", "segment",
            solid ? "share of the solid nodes' Σ|φ|²" : "energy share of its element"};
  for (std::size_t k = 0; k < b.buckling.size(); ++k) {
    const BucklingModeResult& m = b.buckling[k];
    t.rows.push_back({std::to_string(k + 1), fmt(m.load_factor, 6), m.limb.empty() ? "—" : m.limb,
                      m.segment >= 0 ? std::to_string(m.segment + 1) : "—", pct(m.energy_share)});
  }
  return t;
}

void model_part(Document& d, const LoadedModel& m, const std::string& name, int h) {
  d.heading(h, name + " model");
  if (!m.status.ok()) {
    d.paragraph(m.status.text() + ".");
    return;
  }
  d.paragraph("Method: " + m.method + ". K_t − K (base frame, about the reference point):");
  d.table(matrix_table(m.delta));
  d.paragraph("Symmetric part ½(K_t + K_tᵀ) of K_t:");
  d.table(matrix_table(0.5 * (m.K_t + m.K_t.transpose())));
  d.paragraph("Antisymmetric part ½(K_t − K_tᵀ) of K_t:");
  d.table(matrix_table(0.5 * (m.K_t - m.K_t.transpose())));
}

// The lowest buckling factor against the most compressed leg's Euler margin.
std::string buckling_text(const PoseLoaded& l) {
  std::string s =
      "Linear buckling, (K + λ K_G) φ = 0 about the unbuckled state, is an upper bound for "
      "snap-through: it ignores the pre-buckling deflection and imperfections, so the real "
      "limit load can be lower. A leg of round sections buckles at one load in both bending "
      "planes, so its factor appears twice. ";
  double margin = std::numeric_limits<double>::infinity();
  std::string leg;
  for (const LegMargin& g : l.analytic.legs)
    if (g.margin < margin) {
      margin = g.margin;
      leg = g.limb;
    }
  if (std::isfinite(margin))
    s += "Lowest analytic Euler margin (pinned-pinned leg, Engesser's shear correction): " +
         fmt(margin, 5) + " (" + leg + ").";
  if (l.beam.status.ok() && !l.beam.buckling.empty() && std::isfinite(margin))
    s += " Lowest beam load factor / that margin = " +
         fmt(l.beam.buckling.front().load_factor / margin, 6) + ".";
  if (l.solid.status.ok() && !l.solid.buckling.empty() && std::isfinite(margin))
    s += " Lowest solid load factor / that margin = " +
         fmt(l.solid.buckling.front().load_factor / margin, 6) + ".";
  return s;
}

// The solid model beside the others (only when it was requested), its change against analytic.
void solid_part(Document& d, const PoseLoaded& l, int h) {
  model_part(d, l.solid, "Solid", h);
  if (!l.analytic.status.ok() || !l.solid.status.ok()) return;
  d.paragraph("Solid against analytic change of K, ‖ΔK_solid − ΔK_analytic‖ / ‖ΔK_analytic‖ = " +
              fmt(l.solid_change_deviation, 3) +
              " (Frobenius; beam: " + fmt(l.change_deviation, 3) +
              "); entry by entry, (solid − analytic) / max |ΔK_analytic|:");
  d.table(change_deviation_table(l.solid.delta, l.analytic.delta));
}

}  // namespace

void loaded_section(Document& d, const PoseRun& pose, int level) {
  if (!pose.loaded) return;
  const PoseLoaded& l = *pose.loaded;
  d.heading(level, "Loaded state");
  d.paragraph(preload_text(l));
  d.paragraph("Limb forces (tension > 0) and the analytic Euler check of each two-force leg:");
  d.table(forces_table(l));
  model_part(d, l.analytic, "Analytic", level + 1);
  model_part(d, l.beam, "Beam", level + 1);
  if (l.analytic.status.ok() && l.beam.status.ok()) {
    d.paragraph("Beam against analytic change of K, ‖ΔK_beam − ΔK_analytic‖ / ‖ΔK_analytic‖ = " +
                fmt(l.change_deviation, 3) +
                " (Frobenius); entry by entry, (beam − analytic) / max |ΔK_analytic|:");
    d.table(change_deviation_table(l.beam.delta, l.analytic.delta));
  }
  const bool solid = l.solid.status.state() != ModelStatus::State::not_requested;
  if (solid) solid_part(d, l, level + 1);
  d.heading(level + 1, "Buckling");
  d.paragraph(buckling_text(l));
  if (l.beam.status.ok()) d.table(buckling_table(l.beam));
  if (solid && l.solid.status.ok()) {
    d.paragraph("Solid model's modes:");
    d.table(buckling_table(l.solid, true));
  }
}

}  // namespace stiffx::crossval
