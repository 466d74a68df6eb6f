#include "analytic/screw_model.hpp"

#include "analytic/limb_compliance.hpp"
#include "analytic/limb_eigen_rows.hpp"
#include "analytic/mechanism_diagnosis.hpp"

namespace stiffx::analytic {

ScrewModelData compute_screw_model(const ScrewModel& model) {
  ScrewModelData d;
  d.jacobian.reference_point = model.reference_point;
  for (const ElasticLimb& limb : model.limbs) {
    d.limbs.push_back(compute_limb_wrench_basis(limb, model.reference_point, model.rel_tol));
    const LimbWrenchBasis& b = d.limbs.back();
    if (b.wrenches.cols() == 0) continue;
    const MatX M = limb_compliance(limb, b.wrenches, model.reference_point);
    for (LimbWrench& row : limb_eigen_rows(limb, b, M)) d.jacobian.rows.push_back(std::move(row));
  }
  d.K = overall_stiffness(d.jacobian);
  check_not_mechanism(model.limbs, d.limbs);
  return d;
}

}  // namespace stiffx::analytic
