// The `loaded` block (docs/case-format.md, "The loaded state"): the preload under which the
// tangent stiffness K_t and the linear buckling loads are computed (issue #19).
#include "crossval/schema/blocks.hpp"
#include "crossval/schema/limits.hpp"

namespace stiffx::crossval::schema {

const BlockDecl& loaded_block() {
  static const BlockDecl b{
      "loaded",
      "The loaded state: a preload held at the reference point, the tangent stiffness K_t = "
      "dw/dx under it and its linear buckling load factors.",
      {{"wrench", ValueType::vector6, Need::required, "force, force*length", "finite, not all zero",
        "the preload [Fx Fy Fz Mx My Mz] about the reference point, base frame"},
       {"following", ValueType::choice, Need::optional, "", "dead, follower",
        "dead: fixed in the base frame (default); follower: turns with the platform"},
       {"buckling_modes", ValueType::integer, Need::optional, "-",
        "1 .. " + std::to_string(kMaxBucklingModes),
        "lowest buckling load factors of the beam model (default 3)"},
       {"gravity", ValueType::point, Need::optional, "m/s^2 (always)",
        "each component within +-" + g(kMaxGravity) + " m/s^2",
        "self-weight of the beam model's links (their density); the analytic model has none"}}};
  return b;
}

LoadedSpec parse_loaded(const Field& f, const Units& u) {
  LoadedSpec s;
  s.given = true;
  s.src = f.src();
  f.keys(loaded_block());
  s.wrench = f["wrench"].vec6();
  s.wrench.head<3>() *= u.force;
  s.wrench.tail<3>() *= u.force * u.length;
  // A zero preload has no loaded state: K_t = K and no buckling load exists.
  if (s.wrench.isZero(0.0))
    f["wrench"].fail("expected a preload with at least one non-zero component");
  if (f.has("following")) {
    const std::string w = f["following"].str();
    if (w == "dead")
      s.following = LoadedSpec::Following::dead;
    else if (w == "follower")
      s.following = LoadedSpec::Following::follower;
    else
      f["following"].fail("expected one of dead, follower, found '" + w + "'");
  }
  if (f.has("buckling_modes")) {
    s.buckling_modes = f["buckling_modes"].integer();
    if (s.buckling_modes < 1 || s.buckling_modes > kMaxBucklingModes)
      f["buckling_modes"].fail("expected 1 .. " + std::to_string(kMaxBucklingModes) +
                               " buckling modes, found " + std::to_string(s.buckling_modes));
  }
  if (f.has("gravity")) {
    const Field gf = f["gravity"];
    s.gravity = gf.vec3();  // always m/s²
    for (int i = 0; i < 3; ++i)
      if (!(std::abs(s.gravity[i]) <= kMaxGravity))
        gf.at(i).fail("expected a gravity component within +-" + g(kMaxGravity) + " m/s^2, found " +
                      g(s.gravity[i]));
  }
  return s;
}

}  // namespace stiffx::crossval::schema
