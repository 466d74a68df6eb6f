#include "analytic/limb_eigen_rows.hpp"

#include <cmath>

#include "core/errors.hpp"

namespace stiffx::analytic {

std::vector<LimbWrench> limb_eigen_rows(const ElasticLimb& limb, const LimbWrenchBasis& basis,
                                        const MatX& M) {
  const MatX& W = basis.wrenches;
  STIFFX_CHECK(M.rows() == W.cols() && M.cols() == W.cols(), InputError,
               "limb '" << limb.name << "': compliance is " << M.rows() << "×" << M.cols()
                        << ", the wrench basis has " << W.cols() << " columns");
  std::vector<LimbWrench> rows;
  if (W.cols() == 0) return rows;
  Eigen::SelfAdjointEigenSolver<MatX> es(M);
  STIFFX_CHECK(es.info() == Eigen::Success && es.eigenvalues().minCoeff() > 0, SolverError,
               "limb '" << limb.name << "': compliance on its wrench system is not positive");
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    LimbWrench row;
    const Wrench w = W * es.eigenvectors().col(i);
    // |f| > 1e-9 of a unit-norm wrench: below it the force part is round-off of a pure couple.
    const double fn = w.head<3>().norm();
    const double scale = fn > 1e-9 ? fn : w.tail<3>().norm();
    row.wrench = w / scale;
    row.stiffness = scale * scale / es.eigenvalues()[i];
    row.label = limb.name + (fn > 1e-9 ? " force" : " couple");
    // A row does work on an actuated twist iff it carries actuation; 1e-6 of unit screws is far
    // above the reciprocity round-off (~1e-15) and far below any real actuation component.
    row.actuation = false;
    for (Eigen::Index a = 0; a < basis.actuated_twists.cols(); ++a)
      if (std::abs(basis.actuated_twists.col(a).dot(row.wrench)) > 1e-6) row.actuation = true;
    rows.push_back(row);
  }
  return rows;
}

}  // namespace stiffx::analytic
