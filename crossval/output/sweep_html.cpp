#include "crossval/output/sweep_html.hpp"

#include <ostream>
#include <sstream>

#include "crossval/output/format.hpp"
#include "crossval/output/sweep_maps.hpp"
#include "crossval/output/sweep_svg.hpp"

namespace stiffx::crossval {

namespace {

// A model's name as a std::string (to_string gives a C string), for concatenation.
std::string mname(ModelKind m) {
  return to_string(m);
}

// The profile of a design × trajectory sweep: per model the path averages at each design value
// and their RVR (Gu 2020 Figs 11–13, eq 43), and a line plot of each index over the design axis.
void html_profile(std::ostream& os, const SweepRun& r) {
  const SweepAxis& ax = r.spec->axes[0];
  os << "<h2>Path averages along the trajectory against " << html_escape(ax.name) << " ["
     << html_escape(ax.unit)
     << "] (Gu 2020 Figs 11–13, eqs 41–45) and their RVR (eq 43)</h2><table><tr><th>model</th><th>"
     << html_escape(ax.name)
     << "</th><th>ASI [m/N]</th><th>CSI [m/N]</th><th>TLSI [N/m]</th><th>TASI [N·m/rad]</th>"
        "<th>KSI</th></tr>";
  for (ModelKind m : requested_models(r)) {
    const SweepProfile p = sweep_profile(r, m);
    for (std::size_t i = 0; i < p.at.size(); ++i) {
      const SweepIntegrals& g = p.at[i];
      os << "<tr><td>" << mname(m) << "</td><td>" << fmt(ax.shown[i]) << "</td><td>" << fmt(g.asi)
         << "</td><td>" << fmt(g.csi) << "</td><td>" << fmt(g.tlsi) << "</td><td>" << fmt(g.tasi)
         << "</td><td>" << fmt(g.ksi) << "</td></tr>";
    }
    os << "<tr><th>" << mname(m) << "</th><th>RVR [%]</th><th>" << fmt(p.rvr_asi) << "</th><th>"
       << fmt(p.rvr_csi) << "</th><th>" << fmt(p.rvr_tlsi) << "</th><th>" << fmt(p.rvr_tasi)
       << "</th><th>" << fmt(p.rvr_ksi) << "</th></tr>";
  }
  os << "</table><div class='maps'>";
  for (int i = 0; i < kProfileQuantityCount; ++i) {
    const auto q = static_cast<ProfileQuantity>(i);
    std::vector<std::pair<std::string, std::vector<double>>> series;
    for (ModelKind m : requested_models(r)) {
      std::vector<double> v;
      for (const SweepIntegrals& g : sweep_profile(r, m).at) v.push_back(profile_value(g, q));
      series.emplace_back(mname(m), v);
    }
    os << line_svg(*r.spec, series, to_string(q));
  }
  os << "</div>";
}

// The page's head and the one-paragraph summary: how many points, how many unreached, and how many
// each model made available.
void html_head_summary(std::ostream& os, const SweepRun& r) {
  const SweepSpec& s = *r.spec;
  const std::string title = r.c->name + " — sweep " + s.name;
  os << "<!DOCTYPE html><html><head><meta charset='utf-8'><title>" << html_escape(title)
     << "</title><style>body{font-family:sans-serif;max-width:1200px;margin:auto}"
        "table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:2px 6px;"
        "font-size:13px}.fail{color:#b00}.pass{color:#070}.maps{display:flex;flex-wrap:wrap}"
        "</style></head><body><h1>"
     << html_escape(title) << "</h1><p>" << html_escape(s.title) << "</p>";
  int unreachable = 0;
  for (const auto& p : r.points) unreachable += p.placed ? 0 : 1;
  os << "<p>" << to_string(s.kind) << " sweep of " << s.points.size() << " points";
  if (!s.design_parameter.empty()) os << " over the " << html_escape(s.design_parameter);
  os << "; " << unreachable << " not reached.";
  for (ModelKind m : requested_models(r)) {
    int ok = 0;
    for (const auto& p : r.points) ok += p.model(m).available() ? 1 : 0;
    os << " " << mname(m) << ": " << ok << " available.";
  }
  os << "</p>";
}

// The table of the paper's claims, one row per check, with the known contradictions marked.
void html_checks(std::ostream& os, const SweepRun& r) {
  if (!r.checks.empty()) {
    os << "<h2>Checks of the paper's claims</h2><table><tr><th>check</th><th>claim</th><th>model "
          "/ quantity</th><th>statistic</th><th>criterion</th><th>result</th><th>where</th>"
          "<th>why</th></tr>";
    for (const auto& c : r.checks) {
      const auto& k = *c.spec;
      os << "<tr><td>" << html_escape(k.name) << "</td><td>" << html_escape(k.claim) << "</td><td>"
         << to_string(k.model) << " " << html_escape(k.quantity.name) << " (" << to_string(k.kind)
         << ")</td><td>" << (c.evaluated ? fmt(c.value, 4) : "-") << "</td><td>"
         << (k.expected_deviation ? "known contradiction, in [" + fmt(k.deviation_low) + ", " +
                                        fmt(k.deviation_high) + "]"
                                  : "≤ " + fmt(k.tolerance))
         << "</td><td class='" << (c.failed() ? "fail" : "pass") << "'>"
         << (c.skipped  ? "SKIP"
             : c.passed ? (k.expected_deviation ? "KNOWN" : "PASS")
                        : "FAIL")
         << "</td><td>" << html_escape(c.detail) << "</td><td>" << html_escape(k.why)
         << "</td></tr>";
    }
    os << "</table>";
  }
}

// The workspace integrals of every requested model (Gu 2020 eqs 41–42).
void html_integrals(std::ostream& os, const SweepRun& r) {
  os << "<h2>Workspace integrals (Gu 2020 eqs 41–42, d_c = 1 m)</h2><table><tr><th>model</th>"
        "<th>points</th><th>ASI</th><th>CSI</th><th>TLSI</th><th>TASI</th><th>KSI</th><th>how</th>"
        "</tr>";
  for (ModelKind m : requested_models(r)) {
    const SweepIntegrals g = sweep_integrals(r, m);
    os << "<tr><td>" << mname(m) << "</td><td>" << g.n_points << "</td><td>" << fmt(g.asi)
       << "</td><td>" << fmt(g.csi) << "</td><td>" << fmt(g.tlsi) << "</td><td>" << fmt(g.tasi)
       << "</td><td>" << fmt(g.ksi) << "</td><td>" << html_escape(g.how) << "</td></tr>";
  }
  os << "</table>";
}

// The maps (heatmaps for 2-axis grids, line plots otherwise) of every plotted column and the
// relative deviations between model pairs.
void html_column_maps(std::ostream& os, const SweepRun& r, const std::vector<std::string>& cols,
                      bool grid2, const std::vector<ModelKind>& models,
                      const std::vector<std::pair<ModelKind, ModelKind>>& pairs) {
  const SweepSpec& s = *r.spec;
  for (const std::string& cname : cols) {
    const std::size_t col = column_index(cname);
    const SweepColumn& cd = sweep_columns()[col];
    os << "<h3>" << html_escape(cname) << " [" << html_escape(cd.unit)
       << "]</h3><div class='maps'>";
    const auto dev_of = [&](ModelKind m, ModelKind ref) {
      return deviation_map(column_map(r, m, col), column_map(r, ref, col));
    };
    if (grid2) {
      for (ModelKind m : models)
        os << heatmap_svg(s, column_map(r, m, col), mname(m) + " " + cname, false);
      for (const auto& [m, ref] : pairs)
        os << heatmap_svg(s, dev_of(m, ref),
                          "(" + mname(m) + " − " + mname(ref) + ") / |" + mname(ref) + "| " + cname,
                          true);
    } else {
      std::vector<std::pair<std::string, std::vector<double>>> series;
      for (ModelKind m : models) series.push_back({mname(m), column_map(r, m, col)});
      os << line_svg(s, series, cname);
      if (!pairs.empty()) {
        std::vector<std::pair<std::string, std::vector<double>>> dev;
        for (const auto& [m, ref] : pairs)
          dev.push_back({mname(m) + " vs " + mname(ref), dev_of(m, ref)});
        os << line_svg(s, dev, "relative deviations, " + cname);
      }
    }
    os << "</div>";
  }
}

// The points that need a look (unreached, near-singular or a model unavailable), the first 200.
void html_odd_points(std::ostream& os, const SweepRun& r, const std::vector<ModelKind>& models) {
  std::vector<const SweepPoint*> odd;
  for (const auto& p : r.points) {
    bool bad = !p.placed || p.near_singular;
    for (ModelKind m : models) bad = bad || !p.model(m).available();
    if (bad) odd.push_back(&p);
  }
  if (!odd.empty()) {
    os << "<h2>Points not reached, near a singularity, or with a model "
          "unavailable</h2><table><tr><th>point</th><th>pose"
          "</th>";
    for (ModelKind m : models) os << "<th>" << mname(m) << "</th>";
    os << "</tr>";
    for (std::size_t i = 0; i < odd.size() && i < 200; ++i) {
      os << "<tr><td>" << odd[i]->index << "</td><td>" << html_escape(odd[i]->status) << "</td>";
      for (ModelKind m : models)
        os << "<td>" << html_escape(odd[i]->model(m).status.text()) << "</td>";
      os << "</tr>";
    }
    os << "</table>";
    if (odd.size() > 200) os << "<p>… " << odd.size() - 200 << " more in sweep.csv</p>";
  }
}

}  // namespace

std::string sweep_html(const SweepRun& r) {
  const SweepSpec& s = *r.spec;
  std::ostringstream os;
  html_head_summary(os, r);
  html_checks(os, r);
  html_integrals(os, r);
  if (s.has_profile()) html_profile(os, r);
  const auto cols = plotted_columns(r);
  const bool grid2 = s.axes.size() == 2;
  const std::vector<ModelKind> models = requested_models(r);
  const auto pairs = deviation_pairs(r);
  html_column_maps(os, r, cols, grid2, models, pairs);
  html_odd_points(os, r, models);
  os << "</body></html>\n";
  return os.str();
}

}  // namespace stiffx::crossval
