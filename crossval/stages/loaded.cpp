#include "crossval/stages/loaded.hpp"

#include <algorithm>
#include <sstream>

#include "analytic/euler_buckling.hpp"
#include "analytic/loaded_stiffness.hpp"
#include "core/errors.hpp"
#include "crossval/analytic_builder.hpp"
#include "crossval/built_models.hpp"
#include "fem/buckling.hpp"

namespace stiffx::crossval {
namespace {

analytic::LoadFollowing following(const LoadedSpec& s) {
  return s.following == LoadedSpec::Following::follower ? analytic::LoadFollowing::follower
                                                        : analytic::LoadFollowing::dead;
}

// The follower term [0 [f]×; 0 [m]×] (analytic/loaded_stiffness.hpp, "Follower load"), written
// here for the beam model so the FE side does not borrow analytic/'s.
Mat6 follower_term(const Wrench& w) {
  auto sk = [](const Vec3& v) {
    Mat3 S;
    S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
    return S;
  };
  Mat6 K = Mat6::Zero();
  K.topRightCorner<3, 3>() = sk(w.head<3>());
  K.bottomRightCorner<3, 3>() = sk(w.tail<3>());
  return K;
}

// Every limb transmits a single wrench: the two-force closed form may apply (it checks the
// wrench lies along the end joints itself).
bool single_wrench_limbs(const analytic::ScrewModel& m) {
  const analytic::ScrewModelData d = analytic::compute_screw_model(m);
  return std::all_of(d.limbs.begin(), d.limbs.end(),
                     [](const analytic::LimbWrenchBasis& b) { return b.wrenches.cols() == 1; });
}

// The Euler margins of the two-force legs (Engesser's shear correction: the beam model is
// Timoshenko, so the margin compared with it carries shear too).
std::vector<LegMargin> leg_margins(const Case& c, const Placement& pl,
                                   const std::vector<double>& t) {
  std::vector<LegMargin> out;
  AnalyticOptions shear;
  shear.shear = true;
  for (std::size_t i = 0; i < pl.limbs.size() && i < t.size(); ++i) {
    const analytic::LegBuckling b =
        analytic::leg_buckling(elastic_limb(c, pl.limbs[i], shear), t[i], true);
    out.push_back({pl.limbs[i].spec->name, t[i], b.euler_load, b.critical_load, b.margin});
  }
  return out;
}

}  // namespace

LoadedModel analytic_loaded_state(const Case& c, const Placement& pl, const LoadedSpec& spec) {
  LoadedModel m;
  try {
    AnalyticOptions ao;
    ao.shear = c.analytic.shear;
    analytic::ScrewModel sm;
    sm.reference_point = pl.reference_point;
    for (const PlacedLimb& l : pl.limbs) sm.limbs.push_back(elastic_limb(c, l, ao));
    analytic::LoadedStiffness r;
    bool two_force = false;
    std::string why_general = "a limb transmits more than one wrench";
    if (single_wrench_limbs(sm)) {
      try {
        r = analytic::loaded_stiffness_two_force(sm, spec.wrench, following(spec));
        two_force = true;
      } catch (const InputError& e) {
        why_general = e.what();
      }
    }
    if (!two_force) r = analytic::loaded_stiffness_general(sm, spec.wrench, following(spec));
    m.method = two_force ? "two-force closed form (string + rigid-arm terms)"
                         : "general route, serial-chain Hessian (" + why_general + ")";
    m.K = r.K;
    m.K_t = r.K_t;
    m.delta = r.K_t - r.K;
    m.limb_forces = r.axial_forces;
    m.limb_wrenches = r.limb_wrenches;
    if (two_force) m.legs = leg_margins(c, pl, r.axial_forces);
    m.status = ModelStatus::success();
  } catch (const Error& e) {
    m = LoadedModel{};
    m.status = ModelStatus::failed("analytic loaded state refused: " + with_places(c, e.what()));
  }
  return m;
}

namespace {

// The FE part both FE models share: compute_buckling with the preload at the reference node, the
// platform's K and K_t (plus the follower term), K_t − K and the method.
LoadedModel fe_loaded_state(const fem::Model& model, int reference_node, const LoadedSpec& spec,
                            const Wrench& preload, fem::BucklingData& d) {
  LoadedModel m;
  fem::BucklingLoad load;
  load.reference_node = reference_node;
  load.reference_wrench = preload;
  load.gravity = spec.gravity;
  fem::BucklingOptions o;
  o.n_modes = spec.buckling_modes;
  fem::compute_buckling(model, load, o, d);
  m.K = d.K_platform;
  m.K_t = d.K_t_platform;
  if (spec.following == LoadedSpec::Following::follower) m.K_t += follower_term(preload);
  m.delta = m.K_t - m.K;
  m.method = "fem::compute_buckling: K + K_G condensed onto the platform node, Lanczos buckling";
  if (spec.following == LoadedSpec::Following::follower)
    m.method += " (the buckling factors are the dead load's: a follower load is not conservative)";
  return m;
}

// Per model node, its limb (the limb of the first solid element holding it; −1: none).
std::vector<int> solid_node_limbs(const SolidModel& sm) {
  std::vector<int> limb(sm.model.nodes.size(), -1);
  for (std::size_t e = 0; e < sm.model.solids.size() && e < sm.solid_limb.size(); ++e) {
    const fem::SolidElement& el = sm.model.solids[e];
    for (int a = 0; a < fem::n_solid_nodes(el.type); ++a) {
      int& l = limb[static_cast<std::size_t>(el.nodes[static_cast<std::size_t>(a)])];
      if (l < 0) l = sm.solid_limb[e];
    }
  }
  return limb;
}

// Each limb's share of mode k's Σ|φ|² over the solid (3-dof) nodes.
std::vector<double> limb_shares(const std::vector<int>& limb, const fem::BucklingData& d,
                                std::size_t n_limbs, Eigen::Index k) {
  std::vector<double> share(n_limbs, 0.0);
  double total = 0;
  for (std::size_t n = 0; n < limb.size(); ++n) {
    if (limb[n] < 0 || d.statics.dofs.n_node_dofs[n] != 3) continue;
    const double s = d.modes.col(k).segment(d.statics.dofs.first_dof[n], 3).squaredNorm();
    share[static_cast<std::size_t>(limb[n])] += s;
    total += s;
  }
  if (total > 0)
    for (double& s : share) s /= total;
  return share;
}

}  // namespace

LoadedModel beam_loaded_state(const Case& c, const BeamModel& bm, const LoadedSpec& spec,
                              const Wrench& preload) {
  fem::BucklingData d;
  LoadedModel m = fe_loaded_state(bm.model, bm.reference_node, spec, preload, d);
  m.limb_forces.assign(c.limbs.size(), 0.0);
  std::vector<bool> seen(c.limbs.size(), false);
  // Each limb's first element (at its base): N averaged over its two ends (tension > 0).
  for (std::size_t e = 0; e < bm.beam_limb.size() && e < d.section_forces.size(); ++e) {
    const int l = bm.beam_limb[e];
    if (l < 0 || seen[static_cast<std::size_t>(l)]) continue;
    seen[static_cast<std::size_t>(l)] = true;
    m.limb_forces[static_cast<std::size_t>(l)] =
        0.5 * (d.section_forces[e].at_a[0] + d.section_forces[e].at_b[0]);
  }
  for (std::size_t k = 0; k < d.load_factors.size(); ++k) {
    BucklingModeResult b;
    b.load_factor = d.load_factors[k];
    const int e = k < d.dominant_beam.size() ? d.dominant_beam[k] : -1;
    if (e >= 0 && static_cast<std::size_t>(e) < bm.beam_limb.size()) {
      const int l = bm.beam_limb[static_cast<std::size_t>(e)];
      b.limb = l >= 0 ? c.limbs[static_cast<std::size_t>(l)].name : "platform spider";
      b.segment = l >= 0 ? bm.beam_segment[static_cast<std::size_t>(e)] : -1;
      b.energy_share = d.beam_energy_fraction(e, static_cast<Eigen::Index>(k));
    }
    m.buckling.push_back(b);
  }
  m.status = ModelStatus::success();
  return m;
}

LoadedModel solid_loaded_state(const Case& c, const SolidModel& sm, const LoadedSpec& spec,
                               const Wrench& preload) {
  fem::BucklingData d;
  LoadedModel m = fe_loaded_state(sm.model, sm.reference_node, spec, preload, d);
  m.method +=
      "; tet10 stress stiffness K_σ and the RBE2 end faces' arm terms; each mode named by the "
      "limb whose solid nodes carry the largest share of Σ|φ|² (the solid path does not split a "
      "mode's energy by element, so it names no segment)";
  const std::vector<int> limb = solid_node_limbs(sm);
  for (std::size_t k = 0; k < d.load_factors.size(); ++k) {
    const std::vector<double> share =
        limb_shares(limb, d, c.limbs.size(), static_cast<Eigen::Index>(k));
    BucklingModeResult b;
    b.load_factor = d.load_factors[k];
    const auto top = std::max_element(share.begin(), share.end());
    if (top != share.end() && *top > 0) {
      b.limb = c.limbs[static_cast<std::size_t>(top - share.begin())].name;
      b.energy_share = *top;
    }
    m.buckling.push_back(b);
  }
  m.status = ModelStatus::success();
  return m;
}

void compute_loaded_state(const Case& c, const RunOptions& opt, PoseRun& pose) {
  opt.report("loaded state (tangent stiffness and buckling)");
  auto out = std::make_shared<PoseLoaded>();
  out->preload = c.loaded.wrench;
  out->follower = c.loaded.following == LoadedSpec::Following::follower;
  out->gravity = c.loaded.gravity;
  for (const LimbSpec& l : c.limbs) out->limbs.push_back(l.name);
  if (pose.analytic) out->analytic = analytic_loaded_state(c, pose.placement, c.loaded);
  if (pose.beam_model) {
    try {
      out->beam = beam_loaded_state(c, *pose.beam_model, c.loaded, c.loaded.wrench);
    } catch (const Error& e) {
      out->beam = LoadedModel{};
      out->beam.status =
          ModelStatus::failed("beam loaded state refused: " + with_places(c, e.what()));
    }
  }
  if (pose.solid_model) {
    try {
      out->solid = solid_loaded_state(c, *pose.solid_model, c.loaded, c.loaded.wrench);
    } catch (const Error& e) {
      out->solid = LoadedModel{};
      out->solid.status =
          ModelStatus::failed("solid loaded state refused: " + with_places(c, e.what()));
    }
  } else if (opt.wants(ModelKind::solid)) {
    out->solid.status = ModelStatus::failed("the solid model was not built");
  }
  if (out->analytic.status.ok() && out->beam.status.ok())
    out->change_deviation = relative_deviation(out->beam.delta, out->analytic.delta);
  if (out->analytic.status.ok() && out->solid.status.ok())
    out->solid_change_deviation = relative_deviation(out->solid.delta, out->analytic.delta);
  pose.loaded = std::move(out);
}

}  // namespace stiffx::crossval
