#include "analytic/mechanism_diagnosis.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "core/errors.hpp"

namespace stiffx::analytic {

void check_not_mechanism(const std::vector<ElasticLimb>& limbs,
                         const std::vector<LimbWrenchBasis>& bases) {
  STIFFX_CHECK(
      limbs.size() == bases.size(), InputError,
      "check_not_mechanism: " << limbs.size() << " limbs but " << bases.size() << " wrench bases");
  // Moments are scaled by the largest leg length so that the rank test is dimensionless.
  double L = 0;
  for (const auto& l : limbs) L = std::max(L, l.length);
  STIFFX_CHECK(L > 0 && std::isfinite(L), InputError,
               "check_not_mechanism: the limbs' characteristic lengths must be finite and one of "
               "them > 0 (largest is "
                   << L << " m)");
  Eigen::Index n_w = 0;
  for (const auto& b : bases) n_w += b.wrenches.cols();
  MatX Ws(6, n_w);
  Eigen::Index col = 0;
  for (const auto& b : bases) {
    Ws.middleCols(col, b.wrenches.cols()) = b.wrenches;
    col += b.wrenches.cols();
  }
  Mat6 S = Mat6::Identity();
  S.bottomRightCorner<3, 3>() *= L;  // twist scaling: (v; ω L)
  Eigen::JacobiSVD<MatX> svd(Ws.transpose() * S.inverse(), Eigen::ComputeFullV);
  const auto& sv = svd.singularValues();
  const int n_sv = static_cast<int>(sv.size());
  // 1e-9 of the largest: the transmitted wrenches are orthonormal bases of exact null spaces, so
  // a spanning set has its smallest singular value at O(1) of the largest unless the pose itself
  // is within ~1e-9 of a singularity.
  if (n_sv == 6 && sv[n_sv - 1] >= 1e-9 * sv[0]) return;

  // The free platform twist t: every limb follows it with its passive joints (t = T q); the
  // joints with non-zero rate are the ones the motion uses.
  const Twist t = S.inverse() * svd.matrixV().col(5);
  std::ostringstream os;
  os << "mechanism: the platform can move along the twist (v; ω) = (" << t.transpose()
     << ") about the reference point without straining any link; joints that move:";
  for (std::size_t li = 0; li < limbs.size(); ++li) {
    const LimbWrenchBasis& b = bases[li];
    const Eigen::Index n = b.passive_twists.cols();
    if (n == 0) continue;
    const VecX q = b.passive_twists.completeOrthogonalDecomposition().solve(t);
    std::string last;
    for (Eigen::Index k = 0; k < n; ++k) {
      const std::string& name = limbs[li].joints[static_cast<std::size_t>(b.twist_joint[k])].name;
      // 1e-6 of the largest rate: rates of joints the motion does not use are round-off.
      if (std::abs(q[k]) > 1e-6 * q.cwiseAbs().maxCoeff() && name != last) {
        last = name;
        os << " '" << last << "'";
      }
    }
  }
  throw SingularStiffness(os.str());
}

}  // namespace stiffx::analytic
