#include "fem/constraints.hpp"

#include "core/errors.hpp"

namespace stiffx::fem {

ConstraintSet::ConstraintSet(int n) : n_full_(n), slave_of_(n, -1) {}
void ConstraintSet::add(LinearConstraint) {
  throw Error("ConstraintSet::add: not implemented");
}
void ConstraintSet::add_rigid_rows(const std::string&, const std::vector<std::vector<MpcTerm>>&,
                                   const std::vector<int>&) {
  throw Error("ConstraintSet::add_rigid_rows: not implemented");
}
std::vector<MpcTerm> ConstraintSet::resolve(int) const {
  throw Error("ConstraintSet::resolve: not implemented");
}
void ConstraintSet::resolve_into(int, double, std::vector<MpcTerm>&, std::vector<int>&) const {}
void add_support_constraints(const Model&, const DofMap&, ConstraintSet&) {
  throw Error("not implemented");
}
void add_rigid_coupling_constraints(const Model&, const DofMap&, ConstraintSet&) {
  throw Error("not implemented");
}
void add_connector_constraints(const Model&, const DofMap&, const std::vector<IdleModeSuppression>&,
                               ConstraintSet&) {
  throw Error("not implemented");
}
ConstraintSet build_model_constraints(const Model&, const DofMap&,
                                      const std::vector<IdleModeSuppression>&) {
  throw Error("not implemented");
}
Reduction build_reduction(const ConstraintSet&) {
  throw Error("not implemented");
}
SparseMatrix reduce_matrix(const Reduction&, const SparseMatrix&) {
  throw Error("not implemented");
}

}  // namespace stiffx::fem
