#include "analytic/gu2020_study.hpp"

#include <algorithm>
#include <cmath>

#include "analytic/indices.hpp"
#include "core/errors.hpp"

namespace stiffx::analytic::gu2020 {

Pose trajectory_eq39(double t) {
  STIFFX_CHECK(t >= 0 && t <= 2, InputError, "Gu 2020 eq 39: t = " << t << " outside [0, 2]");
  return Pose{-0.15 + 0.15 * t, 1.338 * std::sin(0.3957 * t - 1.9897), 0.0};
}

std::vector<double> trajectory_parameters(int n_samples) {
  STIFFX_CHECK(n_samples >= 2, InputError, "Gu 2020: need at least 2 trajectory samples");
  std::vector<double> t(static_cast<std::size_t>(n_samples));
  for (int i = 0; i < n_samples; ++i) t[i] = 2.0 * i / (n_samples - 1);
  return t;
}

Wrench unit_wrench() {
  return Wrench::Ones();
}

std::vector<TrajectorySample> compute_trajectory_study(const Gu2020Model& model, int n_samples,
                                                       const Wrench& F_E) {
  std::vector<TrajectorySample> out;
  for (double t : trajectory_parameters(n_samples)) {
    TrajectorySample s;
    s.t = t;
    s.pose = trajectory_eq39(t);
    const Gu2020Geometry geo = compute_geometry(model, s.pose);
    s.K = overall_stiffness(compute_overall_jacobian(model, geo));
    s.gravity = gravity_wrench(model, geo);
    const Mat6 C = compliance_of(s.K);
    s.deformation = C * F_E;
    s.deformation_with_gravity = C * (F_E + s.gravity);
    out.push_back(s);
  }
  return out;
}

std::array<DeformationStats, 6> summarize_deformation(const std::vector<TrajectorySample>& samples,
                                                      bool with_gravity) {
  STIFFX_CHECK(!samples.empty(), InputError, "Gu 2020: empty trajectory study");
  std::array<DeformationStats, 6> out{};
  const std::size_t n = samples.size();
  auto value = [&](std::size_t i, int k) {
    return std::abs(with_gravity ? samples[i].deformation_with_gravity(k)
                                 : samples[i].deformation(k));
  };
  for (int k = 0; k < 6; ++k) {
    DeformationStats& s = out[k];
    s.min_abs = value(0, k);
    s.x_at_min = samples[0].pose.x;
    double asym = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double v = value(i, k);
      s.mean_abs += v / static_cast<double>(n);
      if (v > s.max_abs) {
        s.max_abs = v;
        s.x_at_max = samples[i].pose.x;
      }
      if (v < s.min_abs) {
        s.min_abs = v;
        s.x_at_min = samples[i].pose.x;
      }
      asym = std::max(asym, std::abs(v - value(n - 1 - i, k)));
    }
    s.mirror_asymmetry = s.max_abs > 0 ? asym / s.max_abs : 0.0;
  }
  return out;
}

std::vector<double> default_stroke_sweep() {
  std::vector<double> L;
  for (int i = 0; i <= 15; ++i) L.push_back(0.30 + 0.02 * i);
  return L;
}

TrajectoryIndices compute_trajectory_indices(const Gu2020Model& model, int n_samples, double d_c) {
  std::vector<Vec3> pts;
  std::vector<double> am, cm, tl, ta, ks;
  for (double t : trajectory_parameters(n_samples)) {
    const Pose pose = trajectory_eq39(t);
    const StiffnessIndices ix = compute_indices(compute_stiffness(model, pose), d_c);
    pts.emplace_back(pose.x, pose.y, 0.0);
    am.push_back(ix.active_measure);
    cm.push_back(ix.constraint_measure);
    tl.push_back(ix.tlsi);
    ta.push_back(ix.tasi);
    ks.push_back(ix.ksi);
  }
  TrajectoryIndices r;
  r.stroke = model.params.cylinder.L;
  r.asi = path_average(am, pts);  // eq 41
  r.csi = path_average(cm, pts);  // eq 42
  r.tlsi = path_average(tl, pts);
  r.tasi = path_average(ta, pts);
  r.ksi = path_average(ks, pts);
  return r;
}

std::vector<TrajectoryIndices> sweep_cylinder_stroke(MechanismType type, const Gu2020Params& params,
                                                     const std::vector<double>& strokes,
                                                     int n_samples, double d_c) {
  std::vector<TrajectoryIndices> out;
  for (double L : strokes) {
    Gu2020Params p = params;
    p.cylinder = hydraulic_with_stroke(params.cylinder, L);
    out.push_back(compute_trajectory_indices(make_model(type, p), n_samples, d_c));
  }
  return out;
}

IndexRvr compute_index_rvr(const std::vector<TrajectoryIndices>& sweep) {
  STIFFX_CHECK(!sweep.empty(), InputError, "Gu 2020: empty sweep");
  std::vector<double> a, c, tl, ta, k;
  for (const TrajectoryIndices& s : sweep) {
    a.push_back(s.asi);
    c.push_back(s.csi);
    tl.push_back(s.tlsi);
    ta.push_back(s.tasi);
    k.push_back(s.ksi);
  }
  return IndexRvr{rvr_percent(a), rvr_percent(c), rvr_percent(tl), rvr_percent(ta), rvr_percent(k)};
}

}  // namespace stiffx::analytic::gu2020
