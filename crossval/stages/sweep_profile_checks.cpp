#include "crossval/stages/sweep_profile_checks.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>
#include <sstream>

namespace stiffx::crossval {

bool same_file(const std::string& a, const std::string& b) {
  std::error_code e1, e2;
  const auto ca = std::filesystem::weakly_canonical(a, e1);
  const auto cb = std::filesystem::weakly_canonical(b, e2);
  return e1 || e2 ? a == b : ca == cb;
}

namespace {

bool close(double x, double y, double scale) {
  return std::abs(x - y) <= 1e-9 * std::max(scale, 1e-3);
}

}  // namespace

std::optional<std::string> points_differ(const SweepSpec& a, const SweepSpec& b) {
  if (a.axes.size() != b.axes.size() || a.points.size() != b.points.size())
    return "sweep '" + b.name + "' has " + std::to_string(b.axes.size()) + " axes and " +
           std::to_string(b.points.size()) + " points, not " + std::to_string(a.axes.size()) +
           " and " + std::to_string(a.points.size());
  for (std::size_t i = 0; i < a.axes.size(); ++i) {
    const SweepAxis &x = a.axes[i], &y = b.axes[i];
    double span = 0;
    for (double v : x.values) span = std::max(span, std::abs(v));
    bool same = x.name == y.name && x.values.size() == y.values.size();
    for (std::size_t k = 0; same && k < x.values.size(); ++k)
      same = close(x.values[k], y.values[k], span);
    if (x.name != y.name)
      return "sweep '" + b.name + "' has axis " + y.name + " where this one has " + x.name;
    if (!same) return "sweep '" + b.name + "' has other values on axis " + x.name;
  }
  for (std::size_t i = 0; i < a.points.size(); ++i) {
    const SweepPointSpec &p = a.points[i], &q = b.points[i];
    if (p.grid != q.grid) return "point " + std::to_string(i) + " sits elsewhere on the grid";
    if (!p.pose || !q.pose) continue;
    for (const auto& [k, v] : p.pose->given) {
      const auto it = q.pose->given.find(k);
      if (it != q.pose->given.end() && !close(v, it->second, std::max(std::abs(v), 1e-3)))
        return "point " + std::to_string(i) + " is at another pose (" + k + ")";
    }
  }
  return std::nullopt;
}

namespace {

// The profile quantity of the check along the design axis.
std::vector<double> profile_series(const SweepRun& r, ProfileQuantity pq, ModelKind m) {
  std::vector<double> q;
  for (const SweepIntegrals& g : sweep_profile(r, m).at) q.push_back(profile_value(g, pq));
  return q;
}

std::string at_value(const SweepAxis& ax, std::size_t i) {
  std::ostringstream os;
  os << ax.name << " = " << ax.shown[i] << " " << ax.unit;
  return os.str();
}

// The statistic of a turning_point check: the distance from `at` to the nearest interior
// extremum (a change of sign of the slope between neighbours), or the axis span without one.
double turning_point(const std::vector<double>& q, const SweepAxis& ax, double at,
                     std::ostringstream& detail) {
  double best = -1;
  std::size_t where = 0;
  for (std::size_t i = 1; i + 1 < q.size(); ++i) {
    const double before = q[i] - q[i - 1], after = q[i + 1] - q[i];
    if (!(before * after < 0)) continue;
    const double d = std::abs(ax.values[i] - at);
    if (best < 0 || d < best) {
      best = d;
      where = i;
    }
  }
  if (best >= 0) {
    detail << "nearest turning point at " << at_value(ax, where) << " (" << q[where] << ")";
    return best;
  }
  detail << "no turning point: monotone over " << ax.name << " = " << ax.shown.front() << " .. "
         << ax.shown.back() << " " << ax.unit << " (" << q.front() << " .. " << q.back()
         << "); the statistic is the swept span";
  return std::abs(ax.values.back() - ax.values.front());
}

// The statistic of a monotonic check: the largest step against the expected direction, relative
// to the profile's magnitude (0 when monotone).
double monotonic_stat(const std::vector<double>& q, const SweepAxis& ax, const SweepCheckSpec& k,
                      double scale, std::ostringstream& detail) {
  double stat = 0;
  std::size_t worst = 0;
  for (std::size_t i = 0; i + 1 < q.size(); ++i) {
    const double against = -k.direction * (q[i + 1] - q[i]) / scale;
    if (against > stat) {
      stat = against;
      worst = i;
    }
  }
  detail << k.quantity.name << " " << q.front() << " .. " << q.back() << "; "
         << (stat > 0 ? "largest step against the trend from " + at_value(ax, worst)
                      : std::string("monotone"));
  return stat;
}

// The statistic of an extreme_at check: the distance from the claimed design value to the
// profile's maximum (or minimum).
double extreme_at_stat(const std::vector<double>& q, const SweepAxis& ax, const SweepCheckSpec& k,
                       std::ostringstream& detail) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < q.size(); ++i)
    if (k.maximum ? q[i] > q[best] : q[i] < q[best]) best = i;
  detail << (k.maximum ? "max " : "min ") << q[best] << " at " << at_value(ax, best);
  return std::abs(ax.values[best] - k.at[0]);
}

// The statistic of an rvr check: the RVR itself, its ratio to a second quantity's, or its relative
// distance to the paper's value; nullopt (with out.detail set) when undefined.
std::optional<double> rvr_stat(const SweepRun& r, const SweepCheckSpec& k, SweepCheckResult& out,
                               std::ostringstream& detail) {
  const SweepProfile p = sweep_profile(r, k.model);
  double stat = rvr_of(p, *k.quantity.profile);
  detail << "RVR " << k.quantity.name << " " << stat << " %";
  if (!k.quantity2.empty()) {
    const double r2 = rvr_of(p, *k.quantity2.profile);
    detail << ", RVR " << k.quantity2.name << " " << r2 << " %";
    if (!(r2 > 0)) {
      out.detail = detail.str() + ": the ratio is undefined";
      return std::nullopt;
    }
    stat /= r2;
  } else if (k.paper) {
    detail << ", the paper's " << *k.paper << " %; statistic |RVR - paper| / paper";
    stat = std::abs(stat - *k.paper) / *k.paper;
  }
  if (!std::isfinite(stat)) {
    out.detail = detail.str() + ": undefined";
    return std::nullopt;
  }
  return stat;
}

// The statistic of a less_than_other check: the largest ratio of this profile to the other
// sweep's; nullopt (with out.detail set) when the other sweep is missing or does not match.
std::optional<double> less_than_other_stat(const std::vector<double>& q, const SweepAxis& ax,
                                           const SweepCheckSpec& k,
                                           const std::vector<const SweepRun*>& others,
                                           SweepCheckResult& out, std::ostringstream& detail) {
  const SweepRun* o = nullptr;
  for (const SweepRun* x : others)
    if (x->spec->name == k.other_sweep && same_file(x->c->file, k.other_file)) o = x;
  if (!o || !o->complete() || !o->spec->has_profile() || o->spec->axes[0].values != ax.values) {
    out.detail = "sweep '" + k.other_sweep + "' of " + k.other_file +
                 (o ? " has not the same design values" : " was not run");
    return std::nullopt;
  }
  const std::vector<double> q2 = profile_series(*o, *k.quantity.profile, k.model);
  double stat = 0;
  bool first = true;
  std::size_t worst = 0;
  for (std::size_t i = 0; i < q.size(); ++i) {
    if (!std::isfinite(q2[i]) || q2[i] == 0) {
      out.detail =
          "the other sweep's " + k.quantity.name + " is not available at " + at_value(ax, i);
      return std::nullopt;
    }
    if (first || q[i] / q2[i] > stat) {
      stat = q[i] / q2[i];
      worst = i;
      first = false;
    }
  }
  detail << "largest ratio to " << o->c->name << " at " << at_value(ax, worst) << " (" << q[worst]
         << " / " << q2[worst] << ")";
  return stat;
}

}  // namespace

void evaluate_profile_check(const SweepRun& r, SweepCheckResult& out,
                            const std::vector<const SweepRun*>& others) {
  const SweepCheckSpec& k = *out.spec;
  const SweepAxis& ax = r.spec->axes[0];
  using K = SweepCheckSpec::Kind;
  const std::vector<double> q = profile_series(r, *k.quantity.profile, k.model);
  for (std::size_t i = 0; i < q.size(); ++i)
    if (!std::isfinite(q[i])) {
      out.detail = k.quantity.name + " of model " + to_string(k.model) + " is not available at " +
                   at_value(ax, i);
      return;
    }
  if (q.size() < 2) {
    out.detail = "a profile needs at least two design values";
    return;
  }
  double scale = 0;
  for (double v : q) scale = std::max(scale, std::abs(v));
  std::ostringstream detail;
  double stat = 0;
  switch (k.kind) {
    case K::monotonic:
      stat = monotonic_stat(q, ax, k, scale, detail);
      break;
    case K::extreme_at:
      stat = extreme_at_stat(q, ax, k, detail);
      break;
    case K::rvr: {
      const std::optional<double> s = rvr_stat(r, k, out, detail);
      if (!s) return;
      stat = *s;
      break;
    }
    case K::turning_point:
      stat = turning_point(q, ax, k.at[0], detail);
      break;
    case K::less_than_other: {
      const std::optional<double> s = less_than_other_stat(q, ax, k, others, out, detail);
      if (!s) return;
      stat = *s;
      break;
    }
    default:
      out.detail = "not a profile check kind";
      return;
  }
  out.settle(stat, detail.str());
}

}  // namespace stiffx::crossval
