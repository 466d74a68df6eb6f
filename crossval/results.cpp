#include "crossval/results.hpp"

#include <cmath>
#include <sstream>

namespace stiffx::crossval {

std::vector<LabelledCheck> CaseRun::labelled_checks() const {
  std::vector<LabelledCheck> out;
  for (const auto& p : poses)
    for (const auto& r : p.checks) {
      const ModelResult& m = p.model(r.spec->model);
      out.push_back(
          {&r, p.index == 0 ? "" : " @ " + p.placement.pose_name, m.available() ? m.seconds : 0.0});
    }
  for (const auto& v : variants)
    for (const auto& l : v.run->labelled_checks())
      out.push_back({l.result, " [" + v.spec->name + "]" + l.where, l.model_seconds});
  return out;
}

std::vector<const CheckResult*> CaseRun::all_checks() const {
  std::vector<const CheckResult*> out;
  for (const auto& l : labelled_checks()) out.push_back(l.result);
  return out;
}

const char* to_string(AttributionSource s) {
  switch (s) {
    case AttributionSource::link_shear:
      return "link shear";
    case AttributionSource::joint_compliance:
      return "joint compliance";
    case AttributionSource::platform_flexibility:
      return "platform flexibility";
    case AttributionSource::face_couplings:
      return "joint-face couplings (RBE2 → RBE3)";
  }
  return "?";
}

bool in_analytic_model(AttributionSource s, bool analytic_shear) {
  switch (s) {
    case AttributionSource::link_shear:
      return analytic_shear;
    case AttributionSource::joint_compliance:
      return true;
    case AttributionSource::platform_flexibility:
    case AttributionSource::face_couplings:
      break;
  }
  return false;
}

bool evaluate_self_checks(SelfChecks& s) {
  std::ostringstream why;
  auto over = [&](double v, double bound, const char* what) {
    if (std::isnan(v) || v <= bound) return;
    why << (why.tellp() > 0 ? "; " : "") << what << " " << v << " exceeds " << bound;
  };
  over(s.twist_path, SelfChecks::kBoundTwistPath, "twist-path vs wrench-path K deviation");
  over(s.asymmetry, SelfChecks::kBoundAsymmetry, "relative asymmetry");
  over(s.inverse, SelfChecks::kBoundInverse, "max |K C - I|");
  over(s.backward_error, SelfChecks::kBoundBackwardError, "backward error of the solve");
  s.failure = why.str();
  return s.failure.empty();
}

double evaluate(const Quantity& q, const PoseRun& pose, ModelKind m) {
  const ModelResult& r = pose.model(m);
  return evaluate(q, r.K, r.C, pose.load, pose.placement.coordinates);
}

}  // namespace stiffx::crossval
