#include "crossval/sweep_results.hpp"

#include <cmath>
#include <limits>

#include "analytic/indices.hpp"
#include "core/errors.hpp"

namespace stiffx::crossval {

void SweepCheckResult::settle(double statistic, std::string where) {
  evaluated = true;
  value = statistic;
  detail = std::move(where);
  passed = spec->expected_deviation
               ? (statistic >= spec->deviation_low && statistic <= spec->deviation_high)
               : statistic <= spec->tolerance;
}

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const char* kDof[6] = {"1", "2", "3", "4", "5", "6"};
const char* kStiffUnit[6] = {"N/m", "N/m", "N/m", "N*m/rad", "N*m/rad", "N*m/rad"};
const char* kDefUnit[6] = {"m", "m", "m", "rad", "rad", "rad"};
}  // namespace

std::vector<ModelKind> requested_models(const SweepRun& r) {
  std::vector<ModelKind> out;
  for (ModelKind m : kModelKinds)
    if (r.models[index_of(m)]) out.push_back(m);
  return out;
}

const std::vector<SweepColumn>& sweep_columns() {
  static const std::vector<SweepColumn> cols = [] {
    std::vector<SweepColumn> c;
    for (int i = 0; i < 6; ++i) c.push_back({std::string("K") + kDof[i] + kDof[i], kStiffUnit[i]});
    for (int i = 0; i < 6; ++i)
      c.push_back({std::string("invC") + kDof[i] + kDof[i], kStiffUnit[i]});
    // The index columns, named by SweepIndex (crossval/sweep_spec.hpp), in its order.
    static const char* const units[kSweepIndexCount] = {
        "mixed (SI)",     "mixed (SI)", "N/m", "N/m",     "N*m/rad",
        "N*m/rad",        "-",          "N/m", "N*m/rad", "m/N (d_c = 1 m)",
        "m/N (d_c = 1 m)"};
    for (int i = 0; i < kSweepIndexCount; ++i)
      c.push_back({to_string(static_cast<SweepIndex>(i)), units[i]});
    for (int i = 0; i < 6; ++i) c.push_back({std::string("d") + kDof[i], kDefUnit[i]});
    return c;
  }();
  return cols;
}

std::vector<double> sweep_values(const SweepPoint& p, ModelKind m) {
  std::vector<double> v(sweep_columns().size(), kNaN);
  const SweepModelValue& r = p.model(m);
  if (!r.available()) return v;
  std::size_t k = 0;
  for (int i = 0; i < 6; ++i) v[k++] = r.K(i, i);
  for (int i = 0; i < 6; ++i) v[k++] = 1.0 / r.C(i, i);
  try {
    // d_c = 1 m: Gu 2020's characteristic length is not printed; RVRs do not depend on it.
    const analytic::StiffnessIndices ix = analytic::compute_indices(r.K, 1.0);
    v[k++] = ix.eigenvalues[0];
    v[k++] = ix.eigenvalues[5];
    v[k++] = ix.translational_eigenvalues[0];
    v[k++] = ix.translational_eigenvalues[2];
    v[k++] = ix.rotational_eigenvalues[0];
    v[k++] = ix.rotational_eigenvalues[2];
    v[k++] = ix.ksi;
    v[k++] = ix.tlsi;
    v[k++] = ix.tasi;
    v[k++] = ix.active_measure;
    v[k++] = ix.constraint_measure;
  } catch (const Error&) {
    k += 11;  // K not positive definite: the indices stay NaN
  }
  const Vec6 d = r.C * p.load;
  for (int i = 0; i < 6; ++i) v[k++] = d[i];
  return v;
}

double sweep_quantity(const Quantity& q, const SweepPoint& p, ModelKind m) {
  const SweepModelValue& r = p.model(m);
  if (!r.available()) return kNaN;
  return evaluate(q, r.K, r.C, p.load, p.coordinates);
}

// The index columns follow the 12 K_ii and 1/C_ii columns of sweep_columns(), in SweepIndex order.
constexpr std::size_t kFirstIndexColumn = 12;

double sweep_index(SweepIndex i, const SweepPoint& p, ModelKind m) {
  return sweep_values(p, m)[kFirstIndexColumn + static_cast<std::size_t>(i)];
}

double sweep_value(const SweepQuantity& q, const SweepPoint& p, ModelKind m) {
  if (q.profile) return kNaN;
  return q.index ? sweep_index(*q.index, p, m) : sweep_quantity(q.q, p, m);
}

namespace {

// The integrals of model m over `points`: the path average in arc length when `path` and the
// points span a path, else the mean over the points.
SweepIntegrals integrals_over(const std::vector<const SweepPoint*>& points, ModelKind m,
                              bool path) {
  SweepIntegrals s;
  std::vector<Mat6> Ks;
  std::vector<Vec3> pts;
  std::vector<double> tl, ta, ks;
  for (const SweepPoint* p : points) {
    const SweepModelValue& v = p->model(m);
    if (!v.available()) continue;
    try {
      const analytic::StiffnessIndices ix = analytic::compute_indices(v.K, 1.0);
      Ks.push_back(v.K);
      pts.push_back(p->coordinates.head<3>());
      tl.push_back(ix.tlsi);
      ta.push_back(ix.tasi);
      ks.push_back(ix.ksi);
    } catch (const Error&) {
    }
  }
  s.n_points = static_cast<int>(Ks.size());
  if (Ks.empty()) {
    s.asi = s.csi = s.tlsi = s.tasi = s.ksi = kNaN;
    return s;
  }
  path = path && Ks.size() >= 2;
  if (path) {
    double length = 0;
    for (std::size_t i = 1; i < pts.size(); ++i) length += (pts[i] - pts[i - 1]).norm();
    path = length > 0;
  }
  if (path) {
    s.how = "path average (arc length, trapezoidal; Gu 2020 eqs 41-42)";
    s.asi = analytic::asi(Ks, pts, 1.0);
    s.csi = analytic::csi(Ks, pts, 1.0);
    s.tlsi = analytic::path_average(tl, pts);
    s.tasi = analytic::path_average(ta, pts);
    s.ksi = analytic::path_average(ks, pts);
  } else {
    s.how = "mean over the points";
    double a = 0, c = 0, t1 = 0, t2 = 0, k = 0;
    for (std::size_t i = 0; i < Ks.size(); ++i) {
      a += analytic::active_compliance_measure(Ks[i], 1.0);
      c += analytic::constraint_compliance_measure(Ks[i], 1.0);
      t1 += tl[i];
      t2 += ta[i];
      k += ks[i];
    }
    const double n = static_cast<double>(Ks.size());
    s.asi = a / n;
    s.csi = c / n;
    s.tlsi = t1 / n;
    s.tasi = t2 / n;
    s.ksi = k / n;
  }
  return s;
}

double rvr_or_nan(const std::vector<double>& v) {
  for (double x : v)
    if (!(std::isfinite(x) && x > 0)) return kNaN;
  return analytic::rvr_percent(v);
}

}  // namespace

SweepIntegrals sweep_integrals(const SweepRun& r, ModelKind m) {
  std::vector<const SweepPoint*> all;
  for (const auto& p : r.points) all.push_back(&p);
  return integrals_over(all, m, r.spec->kind == SweepSpec::Kind::trajectory);
}

SweepProfile sweep_profile(const SweepRun& r, ModelKind m) {
  const SweepSpec& s = *r.spec;
  STIFFX_CHECK(s.has_profile(), InputError,
               "sweep '" << s.name << "' has no profile (a design sweep with a trajectory)");
  const std::size_t n = s.axes[0].values.size(), n_t = s.axes[1].values.size();
  std::vector<std::vector<const SweepPoint*>> by_value(n);
  for (const auto& p : r.points)
    by_value[static_cast<std::size_t>(s.points.at(static_cast<std::size_t>(p.index)).grid[0])]
        .push_back(&p);
  SweepProfile out;
  std::vector<double> a, c, tl, ta, k;
  for (const auto& pts : by_value) {
    SweepIntegrals g = integrals_over(pts, m, true);
    if (static_cast<std::size_t>(g.n_points) != n_t) {
      g.asi = g.csi = g.tlsi = g.tasi = g.ksi = kNaN;
      g.how = "not every point of the trajectory has the model";
    }
    a.push_back(g.asi);
    c.push_back(g.csi);
    tl.push_back(g.tlsi);
    ta.push_back(g.tasi);
    k.push_back(g.ksi);
    out.at.push_back(g);
  }
  out.rvr_asi = rvr_or_nan(a);
  out.rvr_csi = rvr_or_nan(c);
  out.rvr_tlsi = rvr_or_nan(tl);
  out.rvr_tasi = rvr_or_nan(ta);
  out.rvr_ksi = rvr_or_nan(k);
  return out;
}

double profile_value(const SweepIntegrals& g, ProfileQuantity q) {
  switch (q) {
    case ProfileQuantity::asi:
      return g.asi;
    case ProfileQuantity::csi:
      return g.csi;
    case ProfileQuantity::tlsi:
      return g.tlsi;
    case ProfileQuantity::tasi:
      return g.tasi;
    case ProfileQuantity::ksi:
      return g.ksi;
  }
  return kNaN;
}

double rvr_of(const SweepProfile& p, ProfileQuantity q) {
  switch (q) {
    case ProfileQuantity::asi:
      return p.rvr_asi;
    case ProfileQuantity::csi:
      return p.rvr_csi;
    case ProfileQuantity::tlsi:
      return p.rvr_tlsi;
    case ProfileQuantity::tasi:
      return p.rvr_tasi;
    case ProfileQuantity::ksi:
      return p.rvr_ksi;
  }
  return kNaN;
}

}  // namespace stiffx::crossval
