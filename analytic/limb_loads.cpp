#include "analytic/limb_loads.hpp"

#include "analytic/limb_compliance.hpp"
#include "core/errors.hpp"

namespace stiffx::analytic {

LimbLoads compute_limb_loads(const ScrewModel& model, const Wrench& applied) {
  STIFFX_CHECK(applied.allFinite(), InputError, "applied wrench is not finite");
  LimbLoads out;
  out.model = compute_screw_model(model);  // refuses a mechanism by name
  const Mat6& K = out.model.K;
  const Eigen::LDLT<Mat6> ldlt(K);
  STIFFX_CHECK(ldlt.info() == Eigen::Success && ldlt.isPositive(), SolverError,
               "loaded stiffness: K is not positive definite");
  out.displacement = ldlt.solve(applied);
  // The residual of a 6×6 SPD solve is round-off times cond(K); 1e-9 relative is far above it
  // for any stiffness the mechanism check lets through.
  STIFFX_CHECK((K * out.displacement - applied).norm() <= 1e-9 * (applied.norm() + 1e-300) ||
                   applied.isZero(),
               SolverError, "loaded stiffness: K δx = w solved with a large residual");
  for (std::size_t i = 0; i < model.limbs.size(); ++i) {
    const MatX& W = out.model.limbs[i].wrenches;
    if (W.cols() == 0) {
      out.limb_wrenches.push_back(Wrench::Zero());
      continue;
    }
    const MatX M = limb_compliance(model.limbs[i], W, model.reference_point);
    const VecX lambda = M.ldlt().solve(W.transpose() * out.displacement);
    out.limb_wrenches.push_back(W * lambda);
  }
  return out;
}

}  // namespace stiffx::analytic
