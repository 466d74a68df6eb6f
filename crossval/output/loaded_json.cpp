#include "crossval/output/loaded_json.hpp"

#include "crossval/output/json_values.hpp"

namespace stiffx::crossval {
namespace {

using nlohmann::json;

// `solid`: the modes' share is of the solid nodes' Σ|φ|², written as displacement_share.
json model_json(const LoadedModel& m, const std::vector<std::string>& limbs, bool solid = false) {
  json j;
  j["available"] = m.status.ok();
  j["status"] = m.status.text();
  if (!m.status.ok()) return j;
  j["method"] = m.method;
  j["K"] = matrix_json(m.K);
  j["K_t"] = matrix_json(m.K_t);
  j["K_t_minus_K"] = matrix_json(m.delta);
  j["K_t_symmetric"] = matrix_json(0.5 * (m.K_t + m.K_t.transpose()));
  j["K_t_antisymmetric"] = matrix_json(0.5 * (m.K_t - m.K_t.transpose()));
  json forces = json::array();
  for (std::size_t i = 0; i < m.limb_forces.size(); ++i)
    forces.push_back({{"limb", i < limbs.size() ? limbs[i] : ""},
                      {"axial_force", number_json(m.limb_forces[i])}});
  j["limb_forces"] = forces;
  json modes = json::array();
  for (const BucklingModeResult& b : m.buckling)
    modes.push_back({{"load_factor", number_json(b.load_factor)},
                     {"limb", b.limb},
                     {"segment", b.segment},
                     {solid ? "displacement_share" : "energy_share", number_json(b.energy_share)}});
  j["buckling"] = modes;
  json legs = json::array();
  for (const LegMargin& g : m.legs)
    legs.push_back({{"limb", g.limb},
                    {"axial_force", number_json(g.axial_force)},
                    {"euler_load", number_json(g.euler_load)},
                    {"critical_load", number_json(g.critical_load)},
                    {"margin", number_json(g.margin)}});
  j["euler_legs"] = legs;
  return j;
}

}  // namespace

json loaded_json(const PoseLoaded& l) {
  json j;
  j["convention"] =
      "K_t = dw/dx: w the wrench held at the reference point (base frame), x = (dp, dtheta), "
      "R' = exp([dtheta]x) R";
  j["preload"] = vector_json(l.preload);
  j["following"] = l.follower ? "follower" : "dead";
  j["gravity"] = {l.gravity[0], l.gravity[1], l.gravity[2]};
  j["analytic"] = model_json(l.analytic, l.limbs);
  j["beam"] = model_json(l.beam, l.limbs);
  j["change_deviation"] = number_json(l.change_deviation);
  // Only when the solid model was requested: a run without it writes the block as before.
  if (l.solid.status.state() != ModelStatus::State::not_requested) {
    j["solid"] = model_json(l.solid, l.limbs, true);
    j["solid_change_deviation"] = number_json(l.solid_change_deviation);
  }
  return j;
}

}  // namespace stiffx::crossval
