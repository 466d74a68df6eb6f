#include "crossval/output/modal_json.hpp"

namespace stiffx::crossval {

void add_modal_json(const PoseModal& pm, nlohmann::json& models) {
  using nlohmann::json;
  const auto v6 = [](const Vec6& v) { return std::vector<double>(v.data(), v.data() + 6); };
  for (ModelKind k : kModelKinds) {
    const ModelModes& mm = pm.model(k);
    json modal{{"available", mm.available},
               {"status", mm.status},
               {"total_mass", mm.total_mass},
               {"n_modes_asked", k == ModelKind::analytic ? 6 : pm.n_modes},
               {"mass_source", pm.mass_source},
               {"limb_point_masses", pm.limb_point_masses},
               {"limb_point_mass_kg", pm.limb_point_mass},
               {"condensed", mm.condensed}};
    json modes = json::array();
    for (const ModeResult& m : mm.modes)
      modes.push_back({{"frequency_hz", m.frequency_hz},
                       {"omega2", m.omega2},
                       {"platform_twist", v6(m.platform_twist)},
                       {"effective_mass", v6(m.effective_mass)},
                       {"residual", m.residual},
                       {"relative_residual", m.relative_residual},
                       {"cluster", m.cluster},
                       {"platform_energy", m.platform_energy},
                       {"kind", m.platform_mode ? "platform" : "limb"},
                       {"analytic_pair", m.analytic_pair},
                       {"analytic_mac", m.analytic_mac}});
    const MatX& mac = pm.mac_with_analytic[index_of(k)];
    json jm = json::array();
    for (int i = 0; i < mac.rows(); ++i) {
      json r = json::array();
      for (int j = 0; j < mac.cols(); ++j) r.push_back(mac(i, j));
      jm.push_back(r);
    }
    modal["mac_with_analytic"] = jm;
    json clusters = json::array();
    for (const ModeCluster& c : mm.clusters)
      clusters.push_back({{"first", c.first},
                          {"count", c.count},
                          {"n_platform", c.n_platform},
                          {"analytic_cluster", c.analytic_cluster},
                          {"subspace_mac", c.subspace_mac},
                          {"principal_cosines", c.cosines}});
    modal["clusters"] = clusters;
    modal["cluster_tolerance"] = kClusterTolerance;
    modal["platform_energy_floor"] = kPlatformEnergyFloor;
    if (k == ModelKind::beam || k == ModelKind::solid)
      modal["sturm"] = {{"computed", mm.sturm.computed},
                        {"sigma", mm.sturm.sigma},
                        {"negative_pivots", mm.sturm.negative},
                        {"found", mm.sturm.found},
                        {"cut_cluster_partners", mm.sturm.cut_cluster_partners},
                        {"passed", mm.sturm.passed}};
    if (k == ModelKind::analytic) {
      const RayleighEstimate& r = pm.rayleigh;
      modal["rayleigh"] = {{"available", r.available},
                           {"status", r.status},
                           {"added_mass_kg", r.added_mass_kg},
                           {"frequency_hz", v6(r.frequency_hz)},
                           {"omega2", v6(r.omega2)}};
    }
    models[to_string(k)]["modes"] = modes;
    models[to_string(k)]["modal"] = modal;
  }
}

}  // namespace stiffx::crossval
