#include "crossval/results.hpp"

#include <cmath>
#include <sstream>

namespace stiffx::crossval {

std::vector<LabelledCheck> CaseRun::labelled_checks() const {
  std::vector<LabelledCheck> out;
  for (const auto& p : poses)
    for (const auto& r : p.checks)
      out.push_back({&r, p.index == 0 ? "" : " @ " + p.placement.pose_name});
  for (const auto& v : variants)
    for (const auto& l : v.run->labelled_checks())
      out.push_back({l.result, " [" + v.spec->name + "]" + l.where});
  return out;
}

std::vector<const CheckResult*> CaseRun::all_checks() const {
  std::vector<const CheckResult*> out;
  for (const auto& l : labelled_checks()) out.push_back(l.result);
  return out;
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
