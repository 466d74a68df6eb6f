#include "analytic/loaded_stiffness.hpp"

#include <cmath>

#include "analytic/chain_hessian.hpp"
#include "analytic/limb_loads.hpp"
#include "analytic/screw.hpp"
#include "core/errors.hpp"
#include "core/spatial.hpp"

namespace stiffx::analytic {

namespace {

/// The two-force leg of limb i, its tension from the wrench it carries; throws if it is not one.
TwoForceLeg two_force_leg(const ElasticLimb& limb, const LimbWrenchBasis& basis, const Wrench& w,
                          const Vec3& P) {
  STIFFX_CHECK(limb.joints.size() >= 2, InputError,
               "limb '" << limb.name << "': a two-force leg needs a base and a platform joint");
  TwoForceLeg leg{limb.joints.front().point, limb.joints.back().point, 0};
  const Vec3 d = leg.platform_point - leg.base_point;
  STIFFX_CHECK(d.norm() > 0, InputError, "limb '" << limb.name << "': zero leg length");
  const Wrench s = wrench_along_line(leg.platform_point, d, 0, P);
  // A one-dimensional system along the line: the basis column is ±s/|s| to SVD round-off.
  const bool one_force = basis.wrenches.cols() == 1 &&
                         std::abs(std::abs(basis.wrenches.col(0).dot(s)) / s.norm() - 1) < 1e-9;
  STIFFX_CHECK(one_force, InputError,
               "limb '" << limb.name << "' is not a two-force leg (its wrench system is not the "
                        << "one force along its end joints): use loaded_stiffness_general");
  leg.axial_force = w.head<3>().dot(d.normalized());
  return leg;
}

/// K, intensities, displacement and K_load; K_G and K_t are left to the route.
LoadedStiffness start(const LimbLoads& loads, const Wrench& applied, LoadFollowing load) {
  LoadedStiffness out;
  out.K = loads.model.K;
  out.limb_wrenches = loads.limb_wrenches;
  out.displacement = loads.displacement;
  if (load == LoadFollowing::follower) out.K_load = follower_load_term(applied);
  return out;
}

}  // namespace

Mat6 two_force_string_term(const TwoForceLeg& leg, const Vec3& P) {
  const Vec3 d = leg.platform_point - leg.base_point;
  const double L = d.norm();
  const Vec3 u = d / L;
  const Mat3 N = (Mat3::Identity() - u * u.transpose()) * (leg.axial_force / L);
  Eigen::Matrix<double, 3, 6> T;  // velocity of A under the platform twist at P
  T << Mat3::Identity(), -skew(leg.platform_point - P);
  Eigen::Matrix<double, 6, 3> S;  // a force at A as a wrench about P
  S << Mat3::Identity(), skew(leg.platform_point - P);
  return S * N * T;
}

Mat6 two_force_arm_term(const TwoForceLeg& leg, const Vec3& P) {
  const Vec3 u = (leg.platform_point - leg.base_point).normalized();
  Mat6 K = Mat6::Zero();
  K.bottomRightCorner<3, 3>() = leg.axial_force * skew(u) * skew(leg.platform_point - P);
  return K;
}

Mat6 follower_load_term(const Wrench& applied) {
  Mat6 K = Mat6::Zero();
  K.topRightCorner<3, 3>() = skew(applied.head<3>());
  K.bottomRightCorner<3, 3>() = skew(applied.tail<3>());
  return K;
}

LoadedStiffness loaded_stiffness_two_force(const ScrewModel& model, const Wrench& applied,
                                           LoadFollowing load) {
  const LimbLoads loads = compute_limb_loads(model, applied);
  LoadedStiffness out = start(loads, applied, load);
  for (std::size_t i = 0; i < model.limbs.size(); ++i) {
    const TwoForceLeg leg = two_force_leg(model.limbs[i], loads.model.limbs[i],
                                          loads.limb_wrenches[i], model.reference_point);
    out.axial_forces.push_back(leg.axial_force);
    out.K_string += two_force_string_term(leg, model.reference_point);
    out.K_arm += two_force_arm_term(leg, model.reference_point);
  }
  out.K_G = out.K_string + out.K_arm;
  out.K_t = out.K + out.K_G + out.K_load;
  return out;
}

LoadedStiffness loaded_stiffness_general(const ScrewModel& model, const Wrench& applied,
                                         LoadFollowing load) {
  const LimbLoads loads = compute_limb_loads(model, applied);
  LoadedStiffness out = start(loads, applied, load);
  for (std::size_t i = 0; i < model.limbs.size(); ++i)
    out.K_G +=
        limb_geometric_stiffness(model.limbs[i], model.reference_point, loads.limb_wrenches[i]);
  out.K_t = out.K + out.K_G + out.K_load;
  return out;
}

}  // namespace stiffx::analytic
