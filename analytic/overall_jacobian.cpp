#include "analytic/overall_jacobian.hpp"

#include "core/errors.hpp"

namespace stiffx::analytic {

MatX jacobian_matrix(const OverallJacobian& J) {
  MatX M(static_cast<Eigen::Index>(J.rows.size()), 6);
  for (std::size_t i = 0; i < J.rows.size(); ++i) {
    M.row(static_cast<Eigen::Index>(i)) = J.rows[i].wrench.transpose();
  }
  return M;
}

VecX chain_stiffness(const OverallJacobian& J) {
  VecX k(static_cast<Eigen::Index>(J.rows.size()));
  for (std::size_t i = 0; i < J.rows.size(); ++i) {
    STIFFX_CHECK(J.rows[i].stiffness > 0, Error,
                 "overall Jacobian row '" << J.rows[i].label << "' has non-positive stiffness "
                                          << J.rows[i].stiffness);
    k(static_cast<Eigen::Index>(i)) = J.rows[i].stiffness;
  }
  return k;
}

Mat6 overall_stiffness(const OverallJacobian& J) {
  const MatX Jm = jacobian_matrix(J);
  const VecX k = chain_stiffness(J);
  return Jm.transpose() * k.asDiagonal() * Jm;
}

}  // namespace stiffx::analytic
