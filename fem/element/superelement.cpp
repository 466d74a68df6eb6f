#include "fem/element/superelement.hpp"

#include <algorithm>
#include <cmath>

#include "core/errors.hpp"
#include "core/spatial.hpp"

namespace stiffx::fem {

MatX superelement_global_stiffness(const SuperElement& s) {
  const int n = static_cast<int>(2 * s.nodes.size());
  STIFFX_CHECK(s.K_local.rows() == 3 * n && s.K_local.cols() == 3 * n, InputError,
               "superelement '" << s.name << "': K is " << s.K_local.rows() << "x"
                                << s.K_local.cols() << " for " << s.nodes.size() << " nodes");
  // Q is block diagonal: K_base(I, J) = R K_local(I, J) Rᵀ block by block (3×3 blocks).
  const Mat3& R = s.R_base_local;
  MatX K(3 * n, 3 * n);
  for (int J = 0; J < n; ++J)
    for (int I = 0; I < n; ++I)
      K.block<3, 3>(3 * I, 3 * J) = R * s.K_local.block<3, 3>(3 * I, 3 * J) * R.transpose();
  return K;
}

Mat6 rigid_transfer(const Vec3& r) {
  Mat6 P = Mat6::Identity();
  P.block<3, 3>(0, 3) = -skew(r);
  return P;
}

MatX two_node_stiffness_from_cantilever(const Mat6& K_cantilever, const Vec3& r_ab) {
  Eigen::Matrix<double, 6, 12> G;
  G.leftCols<6>() = -rigid_transfer(r_ab);
  G.rightCols<6>().setIdentity();
  MatX K = G.transpose() * K_cantilever * G;
  return 0.5 * (K + K.transpose());
}

RigidBodyCheck check_rigid_body_modes(const MatX& K, double L, double tolerance) {
  STIFFX_CHECK(K.rows() == K.cols() && K.rows() % 6 == 0 && L > 0, InputError,
               "rigid-body check: K is " << K.rows() << "x" << K.cols() << ", L = " << L);
  RigidBodyCheck c;
  const double kmax = K.cwiseAbs().maxCoeff();
  c.asymmetry = kmax > 0 ? (K - K.transpose()).cwiseAbs().maxCoeff() / kmax : 0.0;
  VecX s = VecX::Ones(K.rows());
  for (Eigen::Index i = 0; i < K.rows(); ++i)
    if (i % 6 >= 3) s(i) = 1.0 / L;
  const MatX Ks = s.asDiagonal() * (0.5 * (K + K.transpose())) * s.asDiagonal();
  Eigen::SelfAdjointEigenSolver<MatX> eig(Ks, Eigen::EigenvaluesOnly);
  const VecX& ev = eig.eigenvalues();  // ascending
  const double lmax = std::max(ev.cwiseAbs().maxCoeff(), 1e-300);
  c.smallest_ratio = ev(0) / lmax;
  for (Eigen::Index i = 0; i < ev.size(); ++i)
    if (std::abs(ev(i)) <= tolerance * lmax) ++c.n_zero_modes;
  c.smallest_nonzero = c.n_zero_modes < ev.size() ? ev(c.n_zero_modes) / lmax : 0.0;
  return c;
}

}  // namespace stiffx::fem
