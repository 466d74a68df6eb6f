#include "crossval/output/timings_json.hpp"

namespace stiffx::crossval {
namespace {

using nlohmann::json;

json model_seconds(const PoseRun& pose) {
  json m = json::object();
  for (ModelKind k : kModelKinds)
    if (pose.model(k).available()) m[to_string(k)] = pose.model(k).seconds;
  return m;
}

// The modal analysis's wall time per model (first pose only), apart from its results.
json modal_seconds(const PoseRun& pose) {
  json m = json::object();
  if (!pose.modal) return m;
  for (ModelKind k : kModelKinds)
    if (pose.modal->model(k).available) m[to_string(k)] = pose.modal->model(k).seconds;
  return m;
}

// The Sturm count's wall time per FE model (first pose only). It is kept out of results.json,
// which holds only computed values so that two runs of one case write it byte for byte the same.
json sturm_seconds(const PoseRun& pose) {
  json m = json::object();
  if (!pose.modal) return m;
  for (ModelKind k : kModelKinds)
    if (pose.modal->model(k).sturm.computed) m[to_string(k)] = pose.modal->model(k).sturm.seconds;
  return m;
}

}  // namespace

json timings_json(const CaseRun& run) {
  json j;
  j["case"] = run.c->name;
  j["seconds"] = run.seconds;
  json poses = json::array();
  for (const auto& p : run.poses) {
    json levels = json::array();
    for (const auto& l : p.convergence.levels) levels.push_back(l.seconds);
    poses.push_back({{"pose", p.placement.pose_name},
                     {"models", model_seconds(p)},
                     {"modal", modal_seconds(p)},
                     {"sturm", sturm_seconds(p)},
                     {"convergence_levels", levels}});
  }
  j["poses"] = poses;
  json variants = json::array();
  for (const auto& v : run.variants)
    variants.push_back({{"name", v.spec->name},
                        {"seconds", v.run->seconds},
                        {"models", model_seconds(v.run->first())}});
  j["variants"] = variants;
  return j;
}

}  // namespace stiffx::crossval
