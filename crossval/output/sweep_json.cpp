#include "crossval/output/sweep_json.hpp"

#include <nlohmann/json.hpp>

#include <cmath>

#include "crossval/output/json_values.hpp"
#include "crossval/sweep_digest.hpp"
#include "crossval/sweep_part.hpp"

namespace stiffx::crossval {

namespace {

using json = nlohmann::json;

// What the run is: the fields SweepIdentity reads back (crossval/sweep_part.hpp), then the axes
// and the column names.
json identity_json(const SweepRun& r) {
  const SweepSpec& s = *r.spec;
  json j;
  j["format"] = kSweepFormat;
  j["stiffx_version"] = stiffx_version();
  j["stiffx_commit"] = stiffx_commit();
  j["case"] = r.c->name;
  j["case_file"] = r.c->file;
  j["case_digest"] = case_digest(*r.c);
  j["sweep"] = s.name;
  j["sweep_digest"] = sweep_digest(s);
  j["title"] = s.title;
  j["kind"] = to_string(s.kind);
  if (!s.design_parameter.empty()) j["design_parameter"] = s.design_parameter;
  // A sweep declared on the command line: its definitions, so that --merge can re-declare it.
  if (!r.c->defined_sweeps.empty()) j["defined_sweeps"] = r.c->defined_sweeps;
  j["mesh_level"] = to_string(r.mesh_level);
  j["shard"] = r.shard;
  j["n_shards"] = r.n_shards;
  j["n_points_total"] = s.points.size();
  j["values_checksum"] = values_checksum(r);
  json models = json::array();
  for (ModelKind m : requested_models(r)) models.push_back(to_string(m));
  j["models"] = models;
  json axes = json::array();
  for (const auto& ax : s.axes)
    axes.push_back({{"name", ax.name}, {"unit", ax.unit}, {"values", ax.shown}});
  j["axes"] = axes;
  json cols = json::array();
  for (const auto& c : sweep_columns()) cols.push_back({{"name", c.name}, {"unit", c.unit}});
  j["columns"] = cols;
  return j;
}

json point_json(const SweepRun& r, const SweepPoint& p) {
  const SweepSpec& s = *r.spec;
  json jp;
  jp["index"] = p.index;
  jp["grid"] = s.points[static_cast<std::size_t>(p.index)].grid;
  jp["placed"] = p.placed;
  jp["status"] = p.status;
  if (s.singularity_condition > 0) {
    jp["condition"] = number_json(p.condition);
    jp["near_singular"] = p.near_singular;
  }
  jp["coordinates"] = vector_json(p.coordinates);
  jp["load"] = vector_json(p.load);
  json jm = json::object();
  for (ModelKind m : requested_models(r)) {
    const SweepModelValue& v = p.model(m);
    json e;
    e["available"] = v.available();
    e["status"] = v.status.text();
    e["K"] = matrix_json(v.K);
    e["C"] = matrix_json(v.C);
    json ix = json::object();
    const auto vals = sweep_values(p, m);
    for (std::size_t c = 0; c < vals.size(); ++c)
      ix[sweep_columns()[c].name] = number_json(vals[c]);
    e["indices"] = ix;
    jm[to_string(m)] = e;
  }
  jp["models"] = jm;
  return jp;
}

// sweep.json's `profile` of a design × trajectory sweep: the path averages per design value and
// their RVR, per model.
json profile_json(const SweepRun& r) {
  const SweepSpec& s = *r.spec;
  json pr = json::object();
  for (ModelKind m : requested_models(r)) {
    const SweepProfile p = sweep_profile(r, m);
    json at = json::array();
    for (const SweepIntegrals& g : p.at)
      at.push_back({{"n_points", g.n_points},
                    {"asi", number_json(g.asi)},
                    {"csi", number_json(g.csi)},
                    {"tlsi", number_json(g.tlsi)},
                    {"tasi", number_json(g.tasi)},
                    {"ksi", number_json(g.ksi)}});
    pr[to_string(m)] = {{"at", at},
                        {"rvr_percent",
                         {{"asi", number_json(p.rvr_asi)},
                          {"csi", number_json(p.rvr_csi)},
                          {"tlsi", number_json(p.rvr_tlsi)},
                          {"tasi", number_json(p.rvr_tasi)},
                          {"ksi", number_json(p.rvr_ksi)}}}};
  }
  return {{"axis", s.axes[0].name}, {"values", s.axes[0].shown}, {"models", pr}};
}

json checks_json(const SweepRun& r) {
  json ch = json::array();
  for (const SweepCheckResult& c : r.checks) {
    const SweepCheckSpec& k = *c.spec;
    json e = {{"name", k.name},
              {"kind", to_string(k.kind)},
              {"claim", k.claim},
              {"model", to_string(k.model)},
              {"quantity", k.quantity.name},
              {"evaluated", c.evaluated},
              {"value", number_json(c.value)},
              {"passed", c.passed},
              {"expected_deviation", k.expected_deviation},
              {"detail", c.detail},
              {"why", k.why}};
    if (c.skipped) e["skipped"] = true;  // a model it needs was not requested
    if (k.expected_deviation)
      e["band"] = {k.deviation_low, k.deviation_high};
    else
      e["tolerance"] = k.tolerance;
    ch.push_back(e);
  }
  return ch;
}

}  // namespace

std::string sweep_json(const SweepRun& r) {
  json j = identity_json(r);
  json pts = json::array();
  for (const SweepPoint& p : r.points) pts.push_back(point_json(r, p));
  j["points"] = pts;
  if (r.complete()) {
    json in = json::object();
    for (ModelKind m : requested_models(r)) {
      const SweepIntegrals g = sweep_integrals(r, m);
      in[to_string(m)] = {{"n_points", g.n_points},      {"how", g.how},
                          {"asi", number_json(g.asi)},   {"csi", number_json(g.csi)},
                          {"tlsi", number_json(g.tlsi)}, {"tasi", number_json(g.tasi)},
                          {"ksi", number_json(g.ksi)}};
    }
    j["integrals"] = in;
    if (r.spec->has_profile()) j["profile"] = profile_json(r);
    j["checks"] = checks_json(r);
  }
  return j.dump(1) + "\n";
}

}  // namespace stiffx::crossval
