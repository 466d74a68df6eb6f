#include "crossval/run.hpp"

#include <chrono>
#include <cmath>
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
          row.applicable = true;
        }
        run.attribution.push_back(row);
      }
      AttributionRow plat;
      plat.source = "platform flexibility";
      plat.note = "the platform is rigid in this case (a meshed platform is not built yet)";
      run.attribution.push_back(plat);
      AttributionRow coup;
      coup.source = "joint-face couplings";
      coup.note = "only the solid model has couplings; it is not built in this version";
      run.attribution.push_back(coup);
    }
  }
  if (wants(opt, "solid")) {
    auto& m = run.models["solid"];
    try {
      progress(opt, "solid FE model");
      const double t = now();
      SolidOptions so;
      so.level = opt.mesh_level;
      const SolidModel sm = build_solid_model(c, pl, so);
      fem::PlatformStiffnessData data;
      const SolidResult sr = solve_solid(sm, data);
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
