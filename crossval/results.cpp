#include "crossval/results.hpp"

namespace stiffx::crossval {

std::vector<const CheckResult*> CaseRun::all_checks() const {
  std::vector<const CheckResult*> out;
  for (const auto& p : poses)
    for (const auto& r : p.checks) out.push_back(&r);
  return out;
}

double evaluate(const Quantity& q, const PoseRun& pose, ModelKind m) {
  const ModelResult& r = pose.model(m);
  return evaluate(q, r.K, r.C, pose.load, pose.placement.coordinates);
}

}  // namespace stiffx::crossval
