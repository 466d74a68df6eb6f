#include "crossval/output/sweep_csv.hpp"

#include <sstream>

#include "core/dof_names.hpp"
#include "crossval/output/format.hpp"

namespace stiffx::crossval {

namespace {

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string o = "\"";
  for (char ch : s) o += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return o + "\"";
}

}  // namespace

std::string sweep_csv(const SweepRun& r) {
  const SweepSpec& s = *r.spec;
  std::ostringstream os;
  os << "index";
  for (const auto& ax : s.axes) os << "," << csv_field(ax.name + " [" + ax.unit + "]");
  for (const char* k : kPoseCoordinateNames) os << ",pose_" << k;
  os << ",pose_status";
  const auto models = requested_models(r);
  for (ModelKind m : models) {
    os << "," << to_string(m) << "_status";
    for (const auto& col : sweep_columns()) os << "," << to_string(m) << "_" << col.name;
  }
  os << "\n";
  for (const SweepPoint& p : r.points) {
    const SweepPointSpec& ps = s.points[static_cast<std::size_t>(p.index)];
    os << p.index;
    for (std::size_t a = 0; a < s.axes.size(); ++a)
      os << "," << exact_text(s.axes[a].shown[static_cast<std::size_t>(ps.grid[a])]);
    for (int i = 0; i < 6; ++i) os << "," << (p.placed ? exact_text(p.coordinates[i]) : "nan");
    os << "," << csv_field(p.status);
    for (ModelKind m : models) {
      os << "," << csv_field(p.model(m).status.text());
      for (double v : sweep_values(p, m)) os << "," << exact_text(v);
    }
    os << "\n";
  }
  return os.str();
}

std::string sweep_profile_csv(const SweepRun& r) {
  const SweepAxis& ax = r.spec->axes.at(0);
  std::ostringstream os;
  os << "row," << csv_field(ax.name + " [" + ax.unit + "]")
     << ",model,trajectory_points,ASI [m/N],CSI [m/N],TLSI [N/m],TASI [N*m/rad],KSI [-]\n";
  for (ModelKind m : requested_models(r)) {
    const SweepProfile p = sweep_profile(r, m);
    for (std::size_t i = 0; i < p.at.size(); ++i) {
      const SweepIntegrals& g = p.at[i];
      os << "value," << exact_text(ax.shown[i]) << "," << to_string(m) << "," << g.n_points << ","
         << exact_text(g.asi) << "," << exact_text(g.csi) << "," << exact_text(g.tlsi) << ","
         << exact_text(g.tasi) << "," << exact_text(g.ksi) << "\n";
    }
    os << "rvr_percent,," << to_string(m) << ",," << exact_text(p.rvr_asi) << ","
       << exact_text(p.rvr_csi) << "," << exact_text(p.rvr_tlsi) << "," << exact_text(p.rvr_tasi)
       << "," << exact_text(p.rvr_ksi) << "\n";
  }
  return os.str();
}

}  // namespace stiffx::crossval
