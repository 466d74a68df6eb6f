#include "crossval/stages/sweep.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <functional>
#include <iomanip>
#include <limits>
#include <mutex>
#include <optional>
#include <sstream>
#include <thread>

#include "core/errors.hpp"
#include "crossval/condensed_builder.hpp"
#include "crossval/stages/models.hpp"
#include "crossval/stages/place.hpp"
#include "crossval/stages/sweep_profile_checks.hpp"
#include "crossval/sweep_part.hpp"
#include "fem/platform_stiffness.hpp"

namespace stiffx::crossval {

RunOptions sweep_run_options(const SweepOptions& o) {
  RunOptions ro;
  ro.models = o.models;
  ro.mesh_level = o.mesh_level;
  ro.attribution = false;
  ro.coupling_attribution = false;
  ro.convergence_levels = 0;
  ro.keep_solid_model = false;
  ro.max_solid_memory_bytes = o.max_solid_memory_bytes;
  return ro;
}

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

SweepModelValue value_of(const ModelResult& m) {
  SweepModelValue v;
  v.status = m.status;
  if (m.available() || m.self_checks.failure.size() > 0) {
    v.K = m.K;
    v.C = m.C;
  }
  return v;
}

// Runs one model stage; a stiffx::Error (a singular model, a solver failure) becomes the
// model's status at this point instead of ending the sweep.
template <class F>
void guarded(PoseRun& pose, ModelKind m, F&& stage) {
  try {
    stage();
  } catch (const SingularStiffness& e) {
    pose.model(m).status = ModelStatus::failed(std::string("singular here: ") + e.what());
  } catch (const Error& e) {
    pose.model(m).status = ModelStatus::failed(std::string("failed here: ") + e.what());
  }
}

// Condition number of D K D, D = diag(1, 1, 1, 1/r, 1/r, 1/r), r the largest distance of a
// platform point from the reference point (so a rotation's stiffness counts as the translation
// stiffness at the platform's rim); +inf when K is not positive definite.
double dimensionless_condition(const Case& c, const Mat6& K) {
  double r = 0;
  for (const auto& [name, x] : c.platform_points) r = std::max(r, (x - c.reference_point).norm());
  if (!(r > 0)) r = 1;
  Vec6 d;
  d << 1, 1, 1, 1 / r, 1 / r, 1 / r;
  const Mat6 Kd = d.asDiagonal() * (0.5 * (K + K.transpose())) * d.asDiagonal();
  const Eigen::SelfAdjointEigenSolver<Mat6> eig(Kd, Eigen::EigenvaluesOnly);
  const double lo = eig.eigenvalues().minCoeff(), hi = eig.eigenvalues().maxCoeff();
  return lo > 0 ? hi / lo : std::numeric_limits<double>::infinity();
}

}  // namespace

SweepPoint evaluate_sweep_pose(const Case& c, const PoseSpec& spec, int index,
                               const SweepOptions& o, const RunOptions& ro, SweepWorkspaces& ws) {
  SweepPoint p;
  p.index = index;
  PoseRun pose;
  try {
    pose = place_pose(c, spec, index, ro);
  } catch (const Error& e) {
    p.status = std::string("unreachable: ") + e.what();
    for (ModelKind m : kModelKinds)
      if (o.models[index_of(m)]) p.model(m).status = ModelStatus::failed("pose not reached");
    return p;
  }
  p.placed = true;
  p.status = "ok";
  p.coordinates = pose.placement.coordinates;
  p.load = pose.load;
  if (ro.wants(ModelKind::analytic))
    guarded(pose, ModelKind::analytic, [&] { compute_analytic_model(c, ro, pose); });
  if (ro.wants(ModelKind::paper_method))
    guarded(pose, ModelKind::paper_method, [&] { compute_paper_method_model(c, ro, pose); });
  std::optional<fem::PlatformStiffnessData> fresh;  // a workspace of this pose's own, unless reused
  const auto workspace = [&](fem::PlatformStiffnessData& kept) -> fem::PlatformStiffnessData& {
    return o.reuse_workspace ? kept : fresh.emplace();
  };
  if (ro.wants(ModelKind::beam))
    guarded(pose, ModelKind::beam,
            [&] { compute_beam_model(c, ro, pose, workspace(ws.beam), o.twist_path_check); });
  if (ro.wants(ModelKind::solid)) {
    // gmsh keeps global state and is not thread-safe: one solid model (mesh and solve) at a
    // time; its CHOLMOD factorization uses the BLAS threads instead.
    static std::mutex solid_mutex;
    std::lock_guard<std::mutex> lock(solid_mutex);
    guarded(pose, ModelKind::solid, [&] { compute_solid_model(c, ro, pose); });
  }
  if (ro.wants(ModelKind::solid_condensed))
    guarded(pose, ModelKind::solid_condensed, [&] {
      compute_solid_condensed_model(c, ro, pose, *ws.cache, workspace(ws.condensed),
                                    o.twist_path_check);
    });
  for (ModelKind m : kModelKinds)
    if (o.models[index_of(m)]) p.model(m) = value_of(pose.model(m));
  return p;
}

namespace {

SweepPoint evaluate_point(const Case& base, const SweepSpec& s, int index, const SweepOptions& o,
                          const RunOptions& ro, SweepWorkspaces& ws) {
  const SweepPointSpec& ps = s.points.at(static_cast<std::size_t>(index));
  const Case& c = ps.design >= 0 ? *s.design_cases.at(static_cast<std::size_t>(ps.design)) : base;
  SweepPoint p = evaluate_sweep_pose(c, *ps.pose, index, o, ro, ws);
  const SweepModelValue& exact = p.model(ModelKind::analytic);
  if (s.singularity_condition > 0 && p.placed && o.models[index_of(ModelKind::analytic)] &&
      exact.available()) {
    p.condition = dimensionless_condition(c, exact.K);
    if (!(p.condition <= s.singularity_condition)) {
      p.near_singular = true;
      std::ostringstream os;
      os << "near a singularity: condition number " << std::setprecision(4) << p.condition
         << " of the exact model's dimensionless stiffness (above " << s.singularity_condition
         << ")";
      p.status = os.str();
    }
  }
  return p;
}

}  // namespace

SweepRun run_sweep(const Case& c, const SweepSpec& s, const SweepOptions& opt) {
  STIFFX_CHECK(opt.n_shards >= 1 && opt.shard >= 0 && opt.shard < opt.n_shards, InputError,
               "shard " << opt.shard << "/" << opt.n_shards << " is not i/N with 0 <= i < N");
  const double t0 = wall_seconds();
  SweepRun r;
  r.c = &c;
  r.spec = &s;
  r.models = opt.models;
  r.shard = opt.shard;
  r.n_shards = opt.n_shards;
  r.mesh_level = opt.mesh_level;
  std::vector<int> mine;
  for (int i = 0; i < static_cast<int>(s.points.size()); ++i)
    if (i % opt.n_shards == opt.shard) mine.push_back(i);
  r.points.resize(mine.size());
  int n_threads = opt.n_threads > 0
                      ? opt.n_threads
                      : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  n_threads = std::max(1, std::min<int>(n_threads, static_cast<int>(mine.size())));
  r.n_threads = n_threads;
  const RunOptions ro = sweep_run_options(opt);
  // Each point is written to its own slot by whichever worker takes it: the order of the results
  // does not depend on the threads, and each point's numbers depend only on the point (a reused
  // symbolic analysis is the one a fresh workspace would compute for the same pattern).
  std::atomic<std::size_t> next{0};
  std::atomic<int> done{0};
  std::mutex progress_mutex;
  std::vector<std::exception_ptr> errors(static_cast<std::size_t>(n_threads));
  // One cache of condensed segments for the whole sweep (each segment meshed and condensed
  // once, whichever worker first needs it).
  SuperElementCache own_cache;
  SuperElementCache& cache = opt.condensed_cache ? *opt.condensed_cache : own_cache;
  auto worker = [&](int t) {
    try {
      // OpenBLAS left on one thread between the small factorizations (run_sweep restores it).
      SweepWorkspaces ws{sweep_workspace(), sweep_workspace()};
      ws.cache = &cache;
      for (std::size_t k = next++; k < mine.size(); k = next++) {
        r.points[k] = evaluate_point(c, s, mine[k], opt, ro, ws);
        const int d = ++done;
        if (opt.progress) {
          std::lock_guard<std::mutex> lock(progress_mutex);
          opt.progress(d, static_cast<int>(mine.size()));
        }
      }
    } catch (...) {
      errors[static_cast<std::size_t>(t)] = std::current_exception();
      next = mine.size();
    }
  };
  if (n_threads == 1) {
    worker(0);
  } else {
    std::vector<std::thread> pool;
    for (int t = 0; t < n_threads; ++t) pool.emplace_back(worker, t);
    for (auto& th : pool) th.join();
  }
  fem::restore_blas_threads();
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
  r.seconds = wall_seconds() - t0;
  if (r.complete()) evaluate_sweep_checks(r);
  return r;
}

namespace {

// Position of a point on the axes (SI), from its grid indices.
std::vector<double> location(const SweepSpec& s, const SweepPointSpec& p) {
  std::vector<double> x;
  for (std::size_t a = 0; a < s.axes.size(); ++a)
    x.push_back(s.axes[a].values[static_cast<std::size_t>(p.grid[a])]);
  return x;
}

std::string describe(const SweepSpec& s, const std::vector<int>& grid) {
  std::ostringstream os;
  for (std::size_t a = 0; a < s.axes.size(); ++a)
    os << (a ? ", " : "") << s.axes[a].name << " = "
       << s.axes[a].shown[static_cast<std::size_t>(grid[a])] << " " << s.axes[a].unit;
  return os.str();
}

// The point at grid indices `g`, or -1.
int point_at(const SweepSpec& s, const std::vector<int>& g) {
  // Grid points are row-major over the axes; other sweeps have one axis with one point each.
  if (s.axes.size() == 1) return g[0];
  const int n1 = static_cast<int>(s.axes[1].values.size());
  return g[0] * n1 + g[1];
}

// Index of the value -v on an axis (within 1e-9 of the axis span), or -1.
int mirror_index(const SweepAxis& ax, int i) {
  const double v = ax.values[static_cast<std::size_t>(i)];
  double span = 0;
  for (double w : ax.values) span = std::max(span, std::abs(w));
  for (std::size_t k = 0; k < ax.values.size(); ++k)
    if (std::abs(ax.values[k] + v) <= 1e-9 * std::max(span, 1e-300)) return static_cast<int>(k);
  return -1;
}

// The check's first (second) quantity of model m at point p.
double first_of(const SweepCheckSpec& k, const SweepPoint& p, ModelKind m) {
  return sweep_value(k.quantity, p, m);
}
double second_of(const SweepCheckSpec& k, const SweepPoint& p, ModelKind m) {
  return sweep_value(k.quantity2, p, m);
}

// A point check's map: the check, its run and the quantity at every point (NaN where the model
// is missing), with the largest |q| for relative statistics. Each kind below sets `stat` and
// writes where it was attained to `detail`, or returns why it cannot be evaluated.
struct CheckMap {
  const SweepRun& r;
  const SweepSpec& s;
  const SweepCheckSpec& k;
  std::vector<double> q;
  double scale = 0;
};
using Verdict = std::optional<std::string>;  // the reason a check could not be evaluated

// The largest q[i] / other(i) over the points where both are finite and other(i) ≠ 0, into
// stat; its point, or nothing when no point has both.
std::optional<std::size_t> largest_ratio(const CheckMap& m,
                                         const std::function<double(std::size_t)>& other,
                                         double& stat) {
  std::optional<std::size_t> worst;
  for (std::size_t i = 0; i < m.r.points.size(); ++i) {
    const double q2 = other(i);
    if (!std::isfinite(m.q[i]) || !std::isfinite(q2) || q2 == 0) continue;
    const double ratio = m.q[i] / q2;
    if (!worst || ratio > stat) {
      stat = ratio;
      worst = i;
    }
  }
  return worst;
}

Verdict symmetric_stat(const CheckMap& m, double& stat, std::ostringstream& detail) {
  const SweepSpec& s = m.s;
  std::size_t a = 0;
  while (s.axes[a].name != m.k.axis) ++a;
  int n_pairs = 0;
  std::vector<int> worst;
  for (std::size_t i = 0; i < m.r.points.size(); ++i) {
    std::vector<int> g = s.points[i].grid;
    const int mi = mirror_index(s.axes[a], g[a]);
    if (mi < 0) continue;
    g[a] = mi;
    const int j = point_at(s, g);
    if (!std::isfinite(m.q[i]) || !std::isfinite(m.q[static_cast<std::size_t>(j)])) continue;
    ++n_pairs;
    const double d = std::abs(m.q[i] - m.q[static_cast<std::size_t>(j)]) / m.scale;
    if (d >= stat) {
      stat = d;
      worst = s.points[i].grid;
    }
  }
  if (n_pairs == 0) return "no mirrored pairs on axis " + m.k.axis;
  detail << n_pairs << " mirrored pairs about " << m.k.axis << " = 0; largest difference at "
         << describe(s, worst);
  return std::nullopt;
}

Verdict extreme_at_stat(const CheckMap& m, double& stat, std::ostringstream& detail) {
  const SweepCheckSpec& k = m.k;
  std::size_t best = 0;
  bool first = true;
  for (std::size_t i = 0; i < m.q.size(); ++i) {
    if (!std::isfinite(m.q[i])) continue;
    if (first || (k.maximum ? m.q[i] > m.q[best] : m.q[i] < m.q[best])) best = i;
    first = false;
  }
  const std::vector<double> x = location(m.s, m.s.points[best]);
  double d2 = 0;
  for (std::size_t a = 0; a < x.size(); ++a) d2 += (x[a] - k.at[a]) * (x[a] - k.at[a]);
  stat = std::sqrt(d2);
  detail << (k.maximum ? "max" : "min") << " " << m.q[best] << " at "
         << describe(m.s, m.s.points[best].grid);
  return std::nullopt;
}

Verdict monotonic_stat(const CheckMap& m, double& stat, std::ostringstream& detail) {
  const SweepSpec& s = m.s;
  std::size_t a = 0;
  while (s.axes[a].name != m.k.axis) ++a;
  std::vector<int> worst;
  for (std::size_t i = 0; i < m.r.points.size(); ++i) {
    std::vector<int> g = s.points[i].grid;
    if (g[a] + 1 >= static_cast<int>(s.axes[a].values.size())) continue;
    ++g[a];
    const int j = point_at(s, g);
    if (!std::isfinite(m.q[i]) || !std::isfinite(m.q[static_cast<std::size_t>(j)])) continue;
    const double against = -m.k.direction * (m.q[static_cast<std::size_t>(j)] - m.q[i]) / m.scale;
    if (against > stat) {
      stat = against;
      worst = s.points[i].grid;
    }
  }
  detail << (stat > 0 ? "largest step against the trend from " + describe(s, worst)
                      : std::string("monotone"));
  return std::nullopt;
}

Verdict max_deviation_stat(const CheckMap& m, double& stat, std::ostringstream& detail) {
  int n = 0;
  std::size_t worst = 0;
  for (std::size_t i = 0; i < m.r.points.size(); ++i) {
    const double ref = first_of(m.k, m.r.points[i], *m.k.ref_model);
    if (!std::isfinite(m.q[i]) || !std::isfinite(ref)) continue;
    ++n;
    const double d = relative_deviation(m.q[i], ref);
    if (d >= stat) {
      stat = d;
      worst = i;
    }
  }
  if (n == 0) return std::string("no point has both models");
  detail << n << " points; largest at " << describe(m.s, m.s.points[worst].grid);
  return std::nullopt;
}

Verdict equal_quantities_stat(const CheckMap& m, double& stat, std::ostringstream& detail) {
  std::size_t worst = 0;
  for (std::size_t i = 0; i < m.r.points.size(); ++i) {
    const double q2 = second_of(m.k, m.r.points[i], m.k.model);
    if (!std::isfinite(m.q[i]) || !std::isfinite(q2)) continue;
    const double d = std::abs(m.q[i] - q2) / m.scale;
    if (d >= stat) {
      stat = d;
      worst = i;
    }
  }
  detail << "largest difference at " << describe(m.s, m.s.points[worst].grid);
  return std::nullopt;
}

Verdict less_than_other_stat(const CheckMap& m, const std::vector<const SweepRun*>& others,
                             double& stat, std::ostringstream& detail) {
  const SweepCheckSpec& k = m.k;
  const SweepRun* o = nullptr;
  for (const SweepRun* x : others)
    if (x->spec->name == k.other_sweep && same_file(x->c->file, k.other_file)) o = x;
  if (!o) return "sweep '" + k.other_sweep + "' of " + k.other_file + " was not run";
  if (!o->complete()) return "the other sweep is not complete";
  if (const auto why = points_differ(m.s, *o->spec)) return "not over the same points: " + *why;
  const auto worst = largest_ratio(
      m, [&](std::size_t i) { return first_of(k, o->points[i], k.model); }, stat);
  if (!worst) return std::string("no point has the model in both sweeps");
  detail << "largest ratio to " << o->c->name << " at " << describe(m.s, m.s.points[*worst].grid);
  return std::nullopt;
}

Verdict less_than_stat(const CheckMap& m, double& stat, std::ostringstream& detail) {
  const SweepCheckSpec& k = m.k;
  const auto worst = largest_ratio(
      m, [&](std::size_t i) { return second_of(k, m.r.points[i], k.model); }, stat);
  if (!worst) return std::string("no point has both quantities");
  detail << "largest ratio " << k.quantity.name << " / " << k.quantity2.name << " at "
         << describe(m.s, m.s.points[*worst].grid);
  return std::nullopt;
}

void evaluate_check(const SweepRun& r, SweepCheckResult& out,
                    const std::vector<const SweepRun*>& others) {
  const SweepCheckSpec& k = *out.spec;
  using K = SweepCheckSpec::Kind;
  CheckMap m{r, *r.spec, k, std::vector<double>(r.points.size(), kNaN), 0};
  int n_ok = 0;
  for (std::size_t i = 0; i < r.points.size(); ++i) {
    m.q[i] = first_of(k, r.points[i], k.model);
    if (std::isfinite(m.q[i])) {
      m.scale = std::max(m.scale, std::abs(m.q[i]));
      ++n_ok;
    }
  }
  if (n_ok < 2) {
    out.detail = std::string("fewer than two points have model ") + to_string(k.model);
    return;
  }
  std::ostringstream detail;
  double stat = 0;
  Verdict failed;
  switch (k.kind) {
    case K::symmetric:
      failed = symmetric_stat(m, stat, detail);
      break;
    case K::extreme_at:
      failed = extreme_at_stat(m, stat, detail);
      break;
    case K::monotonic:
      failed = monotonic_stat(m, stat, detail);
      break;
    case K::max_deviation:
      failed = max_deviation_stat(m, stat, detail);
      break;
    case K::equal_quantities:
      failed = equal_quantities_stat(m, stat, detail);
      break;
    case K::less_than_other:
      failed = less_than_other_stat(m, others, stat, detail);
      break;
    case K::less_than:
      failed = less_than_stat(m, stat, detail);
      break;
    case K::rvr:
    case K::turning_point:  // profile checks only (stages/sweep_profile_checks.cpp)
      failed = "a profile check kind on a point quantity";
      break;
  }
  if (failed) {
    out.detail = *failed;
    return;
  }
  out.settle(stat, detail.str());
}

}  // namespace

void evaluate_sweep_checks(SweepRun& r, const std::vector<const SweepRun*>& others) {
  r.checks.clear();
  for (const SweepCheckSpec& k : r.spec->checks) {
    SweepCheckResult out;
    out.spec = &k;
    // A model the check needs that this sweep did not compute: SKIP, not FAIL.
    std::optional<ModelKind> missing;
    for (const std::optional<ModelKind>& m : {std::optional<ModelKind>(k.model), k.ref_model})
      if (m && !missing && !r.models[index_of(*m)]) missing = m;
    if (missing) {
      out.skipped = true;
      out.detail = std::string("model '") + to_string(*missing) + "' not requested";
      r.checks.push_back(out);
      continue;
    }
    if (k.over_profile)
      evaluate_profile_check(r, out, others);
    else
      evaluate_check(r, out, others);
    r.checks.push_back(out);
  }
}

SweepRun merge_sweeps(std::vector<SweepRun> parts, const std::vector<const SweepRun*>& others) {
  SweepRun r = join_sweep_parts(std::move(parts));
  evaluate_sweep_checks(r, others);
  return r;
}

}  // namespace stiffx::crossval
