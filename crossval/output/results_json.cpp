#include "crossval/output/results_json.hpp"

#include <cmath>

#include "core/dof_names.hpp"
#include "crossval/output/json_values.hpp"
#include "crossval/output/loaded_json.hpp"
#include "crossval/output/modal_json.hpp"
#include "crossval/sweep_digest.hpp"

namespace stiffx::crossval {
namespace {

using nlohmann::json;

std::vector<double> vec(const Vec6& v) {
  return {v.data(), v.data() + 6};
}

// The backward error rounded up to one significant digit (1.04e-16 -> 2e-16). It is an
// order-of-magnitude diagnostic checked against 1e-8; its last bits depend on how many threads
// the BLAS used in CHOLMOD's solve (measured 1.0e-16 vs 1.5e-16, Stewart solid model), and
// results.json must not (docs/outputs.md).
double one_digit_up(double v) {
  if (!(v > 0) || !std::isfinite(v)) return v;
  const double p = std::pow(10.0, std::floor(std::log10(v)));
  return std::ceil(v / p * (1 - 1e-12)) * p;
}

json self_checks_json(const SelfChecks& s) {
  auto value = [](double v) { return std::isnan(v) ? json(nullptr) : json(v); };
  return {{"twist_path_deviation", value(s.twist_path)},
          {"asymmetry", s.asymmetry},
          {"inverse_error", s.inverse},
          {"backward_error", value(one_digit_up(s.backward_error))},
          {"bounds",
           {{"twist_path_deviation", SelfChecks::kBoundTwistPath},
            {"asymmetry", SelfChecks::kBoundAsymmetry},
            {"inverse_error", SelfChecks::kBoundInverse},
            {"backward_error", SelfChecks::kBoundBackwardError}}},
          {"passed", s.failure.empty()},
          {"failure", s.failure}};
}

json model_json(const ModelResult& mr, const Wrench& load) {
  json jm;
  jm["available"] = mr.available();
  jm["status"] = mr.status.text();
  if (mr.status.state() != ModelStatus::State::not_requested)
    jm["self_checks"] = self_checks_json(mr.self_checks);
  if (!mr.available()) return jm;
  jm["K"] = matrix_json(mr.K);
  jm["C"] = matrix_json(mr.C);
  jm["mesh"] = mr.mesh;
  jm["notes"] = mr.notes;
  if (mr.kind != ModelKind::analytic) jm["n_dofs"] = mr.n_dofs;
  Vec6 ic;
  for (int i = 0; i < 6; ++i) ic[i] = 1 / mr.C(i, i);
  jm["K_ii"] = vec(mr.K.diagonal());
  jm["inv_C_ii"] = vec(ic);
  if (!load.isZero()) jm["deflection"] = vec(mr.C * load);
  return jm;
}

json check_json(const CheckResult& r, const std::string& pose_name) {
  json jc;
  jc["name"] = r.spec->name;
  jc["pose"] = pose_name;
  jc["model"] = to_string(r.spec->model);
  jc["quantity"] = r.spec->quantity;
  if (r.spec->expected_deviation) {
    jc["kind"] = "expected_deviation";
    jc["expected_deviation"] = {r.spec->deviation_low, r.spec->deviation_high};
  } else {
    jc["kind"] = "agreement";
    jc["tolerance"] = r.spec->tolerance;
  }
  jc["why"] = r.spec->why;
  jc["evaluated"] = r.evaluated;
  jc["passed"] = r.passed;
  if (r.skipped) jc["skipped"] = true;  // a model it needs was not requested: never a failure
  if (r.evaluated) {
    jc["value"] = r.value;
    jc["reference"] = r.reference;
    jc["deviation"] = r.deviation;
    jc["signed_deviation"] = r.signed_deviation;
  } else {
    jc["value"] = nullptr;
    jc["message"] = r.message;
  }
  return jc;
}

json convergence_json(const ConvergenceStudy& st) {
  json conv;
  conv["note"] = st.note;
  json levels = json::array();
  for (const auto& l : st.levels)
    levels.push_back({{"size_factor", l.size_factor},
                      {"n_elements", l.n_elements},
                      {"n_dofs", l.n_dofs},
                      {"h_eff", l.h_eff},
                      {"K_ii", vec(l.K_ii)},
                      {"inv_C_ii", vec(l.inv_C_ii)}});
  conv["levels"] = levels;
  json est = json::array();
  for (const auto& e : st.K_ii)
    est.push_back({{"r21", e.r21},
                   {"r32", e.r32},
                   {"observed_order", e.order},
                   {"richardson", e.extrapolated},
                   {"gci_fine", e.gci_fine},
                   {"order_in_gci", e.p_gci},
                   {"reliable", e.valid},
                   {"note", e.note}});
  conv["K_ii"] = est;
  return conv;
}

}  // namespace

json pose_json(const PoseRun& pose) {
  const Placement& pl = pose.placement;
  json j;
  j["pose"] = {{"name", pl.pose_name},
               {"coordinates", vec(pl.coordinates)},
               {"coordinate_names", kPoseCoordinateNames},
               {"closure_residual", pl.closure_residual}};
  j["reference_point"] = {pl.reference_point[0], pl.reference_point[1], pl.reference_point[2]};
  j["load"] = vec(pose.load);
  json models = json::object();
  for (ModelKind m : kModelKinds) models[to_string(m)] = model_json(pose.model(m), pose.load);
  if (pose.modal) add_modal_json(*pose.modal, models);
  j["models"] = models;
  json checks = json::array();
  for (const auto& r : pose.checks) checks.push_back(check_json(r, pl.pose_name));
  j["checks"] = checks;
  json attr = json::array();
  for (const auto& a : pose.attribution) {
    json ja{{"source", to_string(a.source)},
            {"applicable", a.applicable},
            {"note", a.note},
            {"model", to_string(a.model)}};
    if (a.applicable) {
      ja["K"] = matrix_json(a.K);
      ja["K_all_on"] = matrix_json(a.K_on);
    }
    attr.push_back(ja);
  }
  j["attribution"] = attr;
  if (pose.paper_matrix.present) {
    const PaperMatrixAnalysis& a = pose.paper_matrix;
    auto arr = [](const std::array<double, 8>& v) { return json(v); };
    j["paper_matrix"] = {
        {"eigenvalues", vec(a.eigenvalues)},
        {"leading_minors", vec(a.leading_minors)},
        {"positive_definite", a.positive_definite},
        {"deflection", vec(a.deflection)},
        {"band",
         {{"components", {"dx", "dy", "dz", "dthx", "dthy", "dthz", "|dt|", "|dr|"}},
          {"samples", a.samples},
          {"p05", arr(a.band[0])},
          {"p50", arr(a.band[1])},
          {"p95", arr(a.band[2])},
          {"share_indefinite", a.share_indefinite}}}};
  }
  if (pose.loaded) j["loaded"] = loaded_json(*pose.loaded);
  return j;
}

json results_json(const CaseRun& run) {
  const Case& c = *run.c;
  json j;
  j["format"] = kResultsFormat;
  j["stiffx_version"] = stiffx_version();
  j["stiffx_commit"] = stiffx_commit();
  j["case"] = c.name;
  j["title"] = c.title;
  j["file"] = c.file;
  j["units"] = "SI: K blocks N/m, N/rad, N*m/rad; C = K^-1; order [x y z thx thy thz]";
  j["frame"] = "base";
  // The first pose's fields stay at the top level (the single-pose contract).
  const json first = pose_json(run.first());
  for (const char* k : {"pose", "reference_point", "load", "models", "attribution"})
    j[k] = first[k];
  json checks = json::array();
  for (const auto& p : run.poses)
    for (const auto& r : p.checks) checks.push_back(check_json(r, p.placement.pose_name));
  j["checks"] = checks;
  json paper = json::array();
  for (const auto& pv : c.paper) {
    json p{{"name", pv.name}, {"quantity", pv.quantity}, {"where", pv.where}};
    if (pv.analytic) p["analytic"] = *pv.analytic;
    if (pv.fea) p["fea"] = *pv.fea;
    paper.push_back(p);
  }
  j["paper"] = paper;
  j["solid_convergence"] = convergence_json(run.first().convergence);
  json poses = json::array();
  for (const auto& p : run.poses) poses.push_back(pose_json(p));
  j["poses"] = poses;
  json variants = json::array();
  for (const auto& v : run.variants) {
    json jv = pose_json(v.run->first());
    jv["name"] = v.spec->name;
    jv["description"] = v.spec->description;
    variants.push_back(jv);
  }
  j["variants"] = variants;
  return j;
}

}  // namespace stiffx::crossval
