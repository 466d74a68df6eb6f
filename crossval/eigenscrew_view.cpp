#include "crossval/eigenscrew_view.hpp"

#include <algorithm>

#include "analytic/screw.hpp"

namespace stiffx::crossval {

std::vector<EigenScrew> eigenscrews(const Mat6& K, const Vec3& ref) {
  Mat6 D = Mat6::Zero();
  D.topRightCorner<3, 3>().setIdentity();
  D.bottomLeftCorner<3, 3>().setIdentity();
  Eigen::EigenSolver<Mat6> es(D * K);
  std::vector<EigenScrew> out;
  const double scale = es.eigenvalues().cwiseAbs().maxCoeff();
  for (int i = 0; i < 6; ++i) {
    const auto lam = es.eigenvalues()[i];
    if (std::abs(lam.imag()) > 1e-8 * scale) continue;
    Twist t = es.eigenvectors().col(i).real();
    if (t.tail<3>().norm() < 1e-12 * t.head<3>().norm()) continue;  // pure translation
    const analytic::Screw s = analytic::screw_of_twist(t, ref);
    EigenScrew e;
    e.eigenvalue = lam.real();
    e.pitch = s.pitch;
    e.direction = s.direction;
    e.point = s.point;
    out.push_back(e);
  }
  std::sort(out.begin(), out.end(),
            [](const EigenScrew& a, const EigenScrew& b) { return a.eigenvalue < b.eigenvalue; });
  return out;
}

}  // namespace stiffx::crossval
