#include "analytic/limb_compliance.hpp"

#include <cstddef>

namespace stiffx::analytic {

namespace {
/// Components (f; m) of each column of W in frame R about point X: 6 × m.
MatX local_forces(const MatX& W, const Vec3& reference, const Vec3& X, const Mat3& R) {
  MatX Q(6, W.cols());
  for (Eigen::Index a = 0; a < W.cols(); ++a) {
    const Vec3 f = W.col(a).head<3>();
    const Vec3 mo = W.col(a).tail<3>() + (reference - X).cross(f);
    Q.col(a) << R.transpose() * f, R.transpose() * mo;
  }
  return Q;
}
}  // namespace

MatX limb_compliance(const ElasticLimb& limb, const MatX& W, const Vec3& reference) {
  const Eigen::Index m = W.cols();
  MatX M = MatX::Zero(m, m);
  for (const auto& seg : limb.segments) {
    const double length = (seg.end - seg.start).norm();
    // Internal forces are linear along the segment, so the quadratic energy density is
    // integrated exactly by Simpson's rule.
    const double wts[3] = {1.0 / 6, 4.0 / 6, 1.0 / 6};
    for (int g = 0; g < 3; ++g) {
      const Vec3 s = seg.start + 0.5 * g * (seg.end - seg.start);
      const MatX Q = local_forces(W, reference, s, seg.section_frame);
      M += wts[g] * length * Q.transpose() * seg.compliance.asDiagonal() * Q;
    }
  }
  for (const auto& j : limb.joints) {
    Vec6 comp = Vec6::Zero();
    for (int k = 0; k < 6; ++k)
      if (!j.free[static_cast<std::size_t>(k)] && j.springs[k] > 0) comp[k] = 1 / j.springs[k];
    if (j.actuated_component >= 0 && j.actuator_stiffness > 0)
      comp[j.actuated_component] = 1 / j.actuator_stiffness;
    if (comp.isZero()) continue;
    const MatX Q = local_forces(W, reference, j.point, j.frame);
    M += Q.transpose() * comp.asDiagonal() * Q;
  }
  return M;
}

}  // namespace stiffx::analytic
