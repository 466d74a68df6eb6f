#include "analytic/limb_wrench_basis.hpp"

#include <sstream>

#include "analytic/screw.hpp"
#include "core/errors.hpp"

namespace stiffx::analytic {

namespace {
/// The one path from a twist system to its reciprocal wrenches: reciprocal_wrenches with its
/// ambiguous-rank guard, the limb named in the error.
ReciprocalBasis reciprocal_of(const MatX& twists, const ElasticLimb& limb, const char* which,
                              double rel_tol) {
  try {
    return reciprocal_wrenches(twists, rel_tol);
  } catch (const SolverError& e) {
    std::ostringstream os;
    os << "limb '" << limb.name << "', " << which << " twists: " << e.what();
    throw SolverError(os.str());
  }
}
}  // namespace

LimbWrenchBasis compute_limb_wrench_basis(const ElasticLimb& limb, const Vec3& reference,
                                          double rel_tol) {
  LimbWrenchBasis b;
  std::vector<MatX> parts;
  int n = 0;
  for (const auto& j : limb.joints) {
    parts.push_back(passive_twists(j, reference));
    n += static_cast<int>(parts.back().cols());
  }
  b.passive_twists.resize(6, n);
  int col = 0;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    b.passive_twists.middleCols(col, parts[k].cols()) = parts[k];
    for (Eigen::Index c = 0; c < parts[k].cols(); ++c) b.twist_joint.push_back(static_cast<int>(k));
    col += static_cast<int>(parts[k].cols());
  }

  std::vector<Twist> act;
  for (std::size_t k = 0; k < limb.joints.size(); ++k) {
    const ElasticJoint& j = limb.joints[k];
    if (j.actuated_component < 0) continue;
    STIFFX_CHECK(
        j.actuated_component < 6 && !j.free[static_cast<std::size_t>(j.actuated_component)],
        InputError,
        "limb '" << limb.name << "', joint '" << j.name << "': actuated component "
                 << j.actuated_component << " must be one of the 6 and not free");
    act.push_back(actuated_twist(j, reference));
    b.actuated_joint.push_back(static_cast<int>(k));
  }
  b.actuated_twists.resize(6, static_cast<Eigen::Index>(act.size()));
  for (std::size_t k = 0; k < act.size(); ++k)
    b.actuated_twists.col(static_cast<Eigen::Index>(k)) = act[k];

  // Transmitted wrenches: reciprocal (w·t = 0 in (f; m)·(v; ω) ordering) to every passive twist.
  b.wrenches = reciprocal_of(b.passive_twists, limb, "passive", rel_tol).basis;
  // Constraint wrenches are reciprocal to the actuated twists as well.
  MatX all(6, b.passive_twists.cols() + b.actuated_twists.cols());
  all << b.passive_twists, b.actuated_twists;
  b.n_constraints = 6 - reciprocal_of(all, limb, "passive and actuated", rel_tol).rank;
  return b;
}

}  // namespace stiffx::analytic
