#include "crossval/loaded_results.hpp"

#include <limits>

namespace stiffx::crossval {

double relative_deviation(const Mat6& A, const Mat6& B) {
  const double d = (A - B).norm(), n = B.norm();
  if (n > 0) return d / n;
  return d > 0 ? std::numeric_limits<double>::infinity() : 0.0;
}

Mat6 dead_moment_skew(const Vec3& m) {
  Mat6 S = Mat6::Zero();
  S.bottomRightCorner<3, 3>() << 0, -m.z(), m.y(), m.z(), 0, -m.x(), -m.y(), m.x(), 0;
  return -0.5 * S;
}

}  // namespace stiffx::crossval
