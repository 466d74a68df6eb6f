#include "crossval/run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <regex>
#include <sstream>

#include "core/errors.hpp"
#include "crossval/solid_builder.hpp"

namespace stiffx::crossval {
namespace {

double now() {
  using clock = std::chrono::steady_clock;
  return std::chrono::duration<double>(clock::now().time_since_epoch()).count();
}

Mat6 inverse_spd(const Mat6& K) {
  Eigen::LDLT<Mat6> ldlt(K);
  Mat6 C = ldlt.solve(Mat6::Identity());
  return 0.5 * (C + C.transpose());
}

void progress(const RunOptions& o, const std::string& s) {
  if (o.progress) o.progress(s);
}

// Representative element size (V / N)^(1/3) of a solid model [m], V from the corner
// tetrahedra (Celik et al. 2008, eq. 1; only ratios between levels enter the GCI).
double effective_size(const SolidModel& sm) {
  double V = 0;
  for (const auto& e : sm.model.solids) {
    const Vec3& a = sm.model.nodes[e.nodes[0]].x;
    const Vec3 b = sm.model.nodes[e.nodes[1]].x - a, c = sm.model.nodes[e.nodes[2]].x - a,
               d = sm.model.nodes[e.nodes[3]].x - a;
    V += std::abs(b.dot(c.cross(d))) / 6;
  }
  return sm.n_elements > 0 ? std::cbrt(V / sm.n_elements) : 0;
}

bool wants(const RunOptions& o, const std::string& m) {
  for (const auto& x : o.models)
    if (x == m) return true;
  return false;
}

}  // namespace

double relative_deviation(double v, double r) {
  if (std::abs(r) < 1e-300) return std::abs(v - r);
  return std::abs(v - r) / std::abs(r);
}

ConvergenceEstimate richardson_gci(const double h[3], const double phi[3], double formal_order) {
  // Celik et al. 2008: 1 = finest, 3 = coarsest.
  ConvergenceEstimate e;
  const double h1 = h[2], h2 = h[1], h3 = h[0];
  const double f1 = phi[2], f2 = phi[1], f3 = phi[0];
  e.r21 = h2 / h1;
  e.r32 = h3 / h2;
  const double e21 = f2 - f1, e32 = f3 - f2;
  e.e_a21 = std::abs(e21 / f1);
  if (!(e.r21 > 1 && e.r32 > 1)) {
    e.note = "refinement ratios not > 1";
    return e;
  }
  if (std::abs(e21) <= 1e-12 * std::abs(f1) || std::abs(e32) <= 1e-12 * std::abs(f1)) {
    e.note = "changes at round-off level";
    return e;
  }
  const double ratio = e32 / e21;
  const double s = ratio > 0 ? 1.0 : -1.0;
  double p = std::abs(std::log(std::abs(ratio))) / std::log(e.r21);
  for (int it = 0; it < 200; ++it) {
    const double q = std::log((std::pow(e.r21, p) - s) / (std::pow(e.r32, p) - s));
    const double pn = std::abs(std::log(std::abs(ratio)) + q) / std::log(e.r21);
    if (!std::isfinite(pn)) break;
    const bool done = std::abs(pn - p) < 1e-12 * std::max(1.0, p);
    p = pn;
    if (done) break;
  }
  e.order = p;
  const double rp = std::pow(e.r21, p);
  e.extrapolated = (rp * f1 - f2) / (rp - 1);
  e.p_gci = std::min(p, formal_order);
  e.gci_fine = 1.25 * e.e_a21 / (std::pow(e.r21, e.p_gci) - 1);
  e.valid = s > 0 && std::isfinite(p) && p > 0;
  e.note = s < 0              ? "oscillatory (ε32/ε21 < 0): GCI not reliable"
           : p > formal_order ? "monotone; p above the formal order: coarsest level "
                                "pre-asymptotic, GCI uses the formal order"
                              : "monotone";
  return e;
}

Quantity parse_quantity(const std::string& s) {
  static const std::regex mat(R"(^\s*(K|C)\[\s*([1-6])\s*,\s*([1-6])\s*\]\s*$)");
  static const std::regex inv(R"(^\s*1/C\[\s*([1-6])\s*,\s*([1-6])\s*\]\s*$)");
  static const std::regex defl(R"(^\s*d\[\s*([1-6])\s*\]\s*$)");
  static const std::regex pose(R"(^\s*pose\[\s*([1-6])\s*\]\s*$)");
  std::smatch m;
  Quantity q;
  if (std::regex_match(s, m, mat)) {
    q.kind = m[1] == "K" ? Quantity::Kind::K : Quantity::Kind::C;
    q.i = std::stoi(m[2]) - 1;
    q.j = std::stoi(m[3]) - 1;
  } else if (std::regex_match(s, m, inv)) {
    q.kind = Quantity::Kind::inv_C;
    q.i = std::stoi(m[1]) - 1;
    q.j = std::stoi(m[2]) - 1;
    if (q.i != q.j) throw InputError("1/C[i,j] needs i == j, got '" + s + "'");
  } else if (std::regex_match(s, m, defl)) {
    q.kind = Quantity::Kind::d;
    q.i = std::stoi(m[1]) - 1;
  } else if (std::regex_match(s, m, pose)) {
    q.kind = Quantity::Kind::pose;
    q.i = std::stoi(m[1]) - 1;
  } else if (s == "|dt|") {
    q.kind = Quantity::Kind::d_trans_norm;
  } else if (s == "|dr|") {
    q.kind = Quantity::Kind::d_rot_norm;
  } else {
    throw InputError(
        "malformed quantity '" + s +
        "' (expected K[i,j], C[i,j], 1/C[i,i], d[i], pose[i], |dt| or |dr|, i, j in 1..6)");
  }
  return q;
}

double evaluate(const Quantity& q, const ModelResult& m, const Wrench& load) {
  const Twist d = m.C * load;
  switch (q.kind) {
    case Quantity::Kind::K:
      return m.K(q.i, q.j);
    case Quantity::Kind::C:
      return m.C(q.i, q.j);
    case Quantity::Kind::inv_C:
      return 1 / m.C(q.i, q.i);
    case Quantity::Kind::d:
      return d[q.i];
    case Quantity::Kind::d_trans_norm:
      return d.head<3>().norm();
    case Quantity::Kind::d_rot_norm:
      return d.tail<3>().norm();
    case Quantity::Kind::pose:
      return m.pose[q.i];
  }
  return 0;
}

std::string unit_of(const Quantity& q) {
  auto blk = [](int i) { return i < 3 ? 0 : 1; };
  switch (q.kind) {
    case Quantity::Kind::K:
    case Quantity::Kind::inv_C: {
      const int a = blk(q.i), b = blk(q.j);
      if (a == 0 && b == 0) return "N/m";
      if (a == 1 && b == 1) return "N*m/rad";
      return "N/rad";
    }
    case Quantity::Kind::C: {
      const int a = blk(q.i), b = blk(q.j);
      if (a == 0 && b == 0) return "m/N";
      if (a == 1 && b == 1) return "rad/(N*m)";
      return "rad/N";
    }
    case Quantity::Kind::d:
      return q.i < 3 ? "m" : "rad";
    case Quantity::Kind::d_trans_norm:
      return "m";
    case Quantity::Kind::d_rot_norm:
      return "rad";
    case Quantity::Kind::pose:
      return q.i < 3 ? "m" : "rad";
  }
  return "";
}

CaseRun run_case(const Case& c, const RunOptions& opt) {
  const double t0 = now();
  CaseRun run;
  run.c = &c;
  for (const char* m : {"analytic", "beam", "solid"}) {
    run.models[m].name = m;
    run.models[m].status = "not requested";
  }
  progress(opt, "solving pose '" + c.poses.front().name + "'");
  run.placement = solve_pose(c, c.poses.front());
  const Placement& pl = run.placement;
  for (auto& [name, m] : run.models) m.pose = pl.coordinates;

  // Applied wrench about the reference point: the case wrench plus platform gravity.
  run.load = c.load.wrench;
  if (c.load.platform_mass > 0) {
    const Vec3 f = c.load.platform_mass * c.load.gravity;
    const Vec3 com = pl.T_base_platform.apply(c.load.platform_com);
    run.load.head<3>() += f;
    run.load.tail<3>() += (com - pl.reference_point).cross(f);
  }

  if (wants(opt, "analytic")) {
    progress(opt, "analytic model");
    const double t = now();
    AnalyticOptions ao;
    ao.shear = c.analytic.params.count("shear") && c.analytic.params.at("shear") != 0;
    run.analytic = build_analytic(c, pl, ao);
    auto& m = run.models["analytic"];
    m.available = true;
    m.status = "ok";
    m.K = run.analytic->K;
    m.C = inverse_spd(m.K);
    m.seconds = now() - t;
    m.mesh = "screw-theory limb wrench systems (" +
             std::to_string(run.analytic->jacobian.rows.size()) + " Jacobian rows)";
    m.notes.push_back(ao.shear ? "links: Timoshenko (shear included)"
                               : "links: Euler-Bernoulli (shear neglected, as in the papers)");
  }

  const int n_el = opt.mesh_level == "quick"  ? std::max(2, c.mesh.beam_elements_per_segment / 2)
                   : opt.mesh_level == "fine" ? 2 * c.mesh.beam_elements_per_segment
                                              : c.mesh.beam_elements_per_segment;
  if (wants(opt, "beam")) {
    progress(opt, "beam FE model");
    const double t = now();
    BeamOptions bo;
    bo.elements_per_segment = n_el;
    run.beam_model = build_beam_model(c, pl, bo);
    fem::PlatformStiffnessData data;
    run.beam = solve_beam(*run.beam_model, data);
    auto& m = run.models["beam"];
    m.available = true;
    m.status = "ok";
    m.K = run.beam->K;
    m.C = run.beam->C;
    m.n_dofs = run.beam->n_dofs;
    m.seconds = now() - t;
    m.mesh = std::to_string(n_el) + " Timoshenko elements per segment, " +
             std::to_string(run.beam_model->model.beams.size()) + " beams, " +
             std::to_string(run.beam_model->model.connectors.size()) + " connectors";
    for (const auto& s : run.beam->idle_modes) m.notes.push_back("idle mode suppressed: " + s);

    if (opt.attribution) {
      struct Var {
        const char* source;
        bool shear, springs;
      };
      bool has_springs = false;
      for (const auto& l : c.limbs)
        for (const auto& j : l.joints)
          for (int k = 0; k < 6; ++k) has_springs = has_springs || j.springs[k] > 0;
      const Var vars[] = {{"link shear", false, true}, {"joint compliance", true, false}};
      for (const auto& v : vars) {
        AttributionRow row;
        row.source = v.source;
        if (!v.springs && !has_springs) {
          row.note = "the case has no finite joint stiffness";
        } else {
          progress(opt, std::string("attribution: beam model without ") + v.source);
          BeamOptions b2 = bo;
          b2.shear = v.shear;
          b2.joint_springs = v.springs;
          BeamModel bm2 = build_beam_model(c, pl, b2);
          fem::PlatformStiffnessData d2;
          row.K = solve_beam(bm2, d2).K;
          row.K_on = run.beam->K;
          row.applicable = true;
        }
        run.attribution.push_back(row);
      }
      AttributionRow plat;
      plat.source = "platform flexibility";
      if (c.platform_spider_section.empty()) {
        plat.note =
            "not modelled: the platform is rigid in every model (the case gives no "
            "platform.flexibility)";
      } else {
        // The case's models keep the rigid platform; this row asks what a beam-spider platform
        // would change: "all on" = spider, "off" = the rigid platform of the beam model.
        progress(opt, "attribution: beam model with a beam-spider platform");
        BeamOptions b2 = bo;
        b2.platform_spider = true;
        const BeamModel bm2 = build_beam_model(c, pl, b2);
        fem::PlatformStiffnessData d2;
        plat.K_on = solve_beam(bm2, d2).K;
        plat.K = run.beam->K;
        plat.applicable = true;
        plat.note = "beam spider of section '" + c.platform_spider_section + "'";
      }
      run.attribution.push_back(plat);
    }
  }
  if (wants(opt, "solid")) {
    auto& m = run.models["solid"];
    try {
      progress(opt, "solid FE model (" + opt.mesh_level + " mesh)");
      const double t = now();
      SolidOptions so;
      so.level = opt.mesh_level;
      SolidModel sm = build_solid_model(c, pl, so);
      fem::PlatformStiffnessData data;
      SolidResult sr = solve_solid(sm, data);
      m.available = true;
      m.status = "ok";
      m.K = sr.K;
      m.C = sr.C;
      m.n_dofs = sr.n_dofs;
      m.seconds = now() - t;
      std::ostringstream mesh;
      mesh << sm.n_elements << " tet10 elements, " << sm.n_nodes << " nodes, h = " << sm.h_max
           << " m (" << sm.size_factor << " d), RBE2 end faces, " << sm.model.connectors.size()
           << " connectors";
      m.mesh = mesh.str();
      for (const auto& s : sr.idle_modes) m.notes.push_back("idle mode suppressed: " + s);
      if (sm.n_straightened_elements > 0)
        m.notes.push_back(std::to_string(sm.n_straightened_elements) +
                          " curved tet10 made straight-edged (invalid Jacobian)");

      // Mesh convergence study (its failure leaves the solid result standing).
      if (opt.convergence_levels >= 3) {
        try {
          for (int k = opt.convergence_levels - 1; k >= 0; --k) {
            ConvergenceLevel lv;
            lv.size_factor = sm.size_factor * std::pow(opt.convergence_ratio, k);
            if (k == 0) {
              lv.n_elements = sm.n_elements;
              lv.n_dofs = sr.n_dofs;
              lv.seconds = m.seconds;
              lv.h_eff = effective_size(sm);
              lv.K_ii = sr.K.diagonal();
              lv.K = sr.K;
              for (int i = 0; i < 6; ++i) lv.inv_C_ii[i] = 1 / sr.C(i, i);
            } else {
              std::ostringstream st;
              st << "convergence: solid model at h = " << lv.size_factor << " d";
              progress(opt, st.str());
              const double t2 = now();
              SolidOptions sf = so;
              sf.size_factor = lv.size_factor;
              const SolidModel smf = build_solid_model(c, pl, sf);
              fem::PlatformStiffnessData df;
              const SolidResult rf = solve_solid(smf, df);
              lv.n_elements = smf.n_elements;
              lv.n_dofs = rf.n_dofs;
              lv.seconds = now() - t2;
              lv.h_eff = effective_size(smf);
              lv.K_ii = rf.K.diagonal();
              lv.K = rf.K;
              for (int i = 0; i < 6; ++i) lv.inv_C_ii[i] = 1 / rf.C(i, i);
            }
            run.convergence.push_back(lv);
          }
          const std::size_t n = run.convergence.size();
          const auto& l3 = run.convergence[n - 3];
          const auto& l2 = run.convergence[n - 2];
          const auto& l1 = run.convergence[n - 1];
          const double h[3] = {l3.h_eff, l2.h_eff, l1.h_eff};
          for (int i = 0; i < 6; ++i) {
            const double phi[3] = {l3.K_ii[i], l2.K_ii[i], l1.K_ii[i]};
            run.convergence_K_ii.push_back(richardson_gci(h, phi));
          }
          std::ostringstream note;
          note << run.convergence.size() << " levels, target sizes h = f · d with f = ";
          for (std::size_t k = 0; k < n; ++k)
            note << (k ? ", " : "") << std::setprecision(4) << run.convergence[k].size_factor;
          note << " (ratio " << opt.convergence_ratio << "; the finest is the '" << opt.mesh_level
               << "' level of this run)";
          run.convergence_note = note.str();
        } catch (const Error& e) {
          run.convergence.clear();
          run.convergence_K_ii.clear();
          run.convergence_note = std::string("convergence study failed: ") + e.what();
        }
      } else {
        run.convergence_note = "not run (convergence_levels = 0 for this command)";
      }
      // Coupling row of the attribution: RBE2 against RBE3 end faces on one mesh, the run's
      // level coarsened once by the convergence ratio (its RBE2 solve is the convergence
      // study's second-finest level when that ran).
      if (opt.attribution && opt.coupling_attribution) {
        AttributionRow row;
        row.source = "joint-face couplings (RBE2 → RBE3)";
        row.model = "solid";
        try {
          SolidOptions s3 = so;
          s3.size_factor = sm.size_factor * opt.convergence_ratio;
          bool have_rbe2 = false;
          for (const auto& lv : run.convergence)
            if (std::abs(lv.size_factor - s3.size_factor) < 1e-9 * s3.size_factor) {
              row.K_on = lv.K;
              have_rbe2 = true;
            }
          if (!have_rbe2) {
            progress(opt, "attribution: solid model with RBE2 end faces, coarser mesh");
            const SolidModel sm2 = build_solid_model(c, pl, s3);
            fem::PlatformStiffnessData d2;
            row.K_on = solve_solid(sm2, d2).K;
          }
          progress(opt, "attribution: solid model with RBE3 end faces");
          s3.coupling = FaceCoupling::distributing;
          const SolidModel sm3 = build_solid_model(c, pl, s3);
          fem::PlatformStiffnessData d3;
          row.K = solve_solid(sm3, d3).K;
          row.applicable = true;
          std::ostringstream note;
          note << "h = " << std::setprecision(3) << s3.size_factor << " d";
          row.note = note.str();
        } catch (const Error& e) {
          row.note = std::string("RBE2/RBE3 solid models failed: ") + e.what();
        }
        run.attribution.push_back(row);
      }
      if (opt.keep_solid_model) {
        run.solid_model.emplace(std::move(sm));
        run.solid.emplace(std::move(sr));
      }
    } catch (const Error& e) {
      m.status = std::string("solid model not built: ") + e.what();
    }
  }

  // Checks.
  for (const auto& ch : c.checks) {
    CheckResult r;
    r.spec = &ch;
    const auto& m = run.models.at(ch.model);
    try {
      const Quantity q = parse_quantity(ch.quantity);
      if (!m.available) throw Error("model '" + ch.model + "' is not available: " + m.status);
      r.value = evaluate(q, m, run.load);
      if (!ch.ref_model.empty()) {
        const auto& rm = run.models.at(ch.ref_model);
        if (!rm.available)
          throw Error("reference model '" + ch.ref_model + "' is not available: " + rm.status);
        r.reference = evaluate(q, rm, run.load);
      } else if (!ch.ref_paper.empty()) {
        const auto dot = ch.ref_paper.rfind('.');
        const std::string name = ch.ref_paper.substr(0, dot), col = ch.ref_paper.substr(dot + 1);
        for (const auto& pv : c.paper)
          if (pv.name == name) r.reference = col == "fea" ? *pv.fea : *pv.analytic;
      } else {
        r.reference = *ch.ref_value;
      }
      r.deviation = relative_deviation(r.value, r.reference);
      r.passed = r.deviation <= ch.tolerance;
      r.evaluated = true;
    } catch (const Error& e) {
      r.message = e.what();
    }
    run.checks.push_back(r);
  }
  run.seconds = now() - t0;
  return run;
}

}  // namespace stiffx::crossval
