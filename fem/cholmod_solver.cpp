#include "fem/cholmod_solver.hpp"

#include "core/errors.hpp"

namespace stiffx::fem {

struct CholmodSolver::Impl {
  CholmodStats stats;
};

CholmodSolver::CholmodSolver() : impl_(std::make_unique<Impl>()) {}
CholmodSolver::~CholmodSolver() = default;
CholmodSolver::CholmodSolver(CholmodSolver&&) noexcept = default;
CholmodSolver& CholmodSolver::operator=(CholmodSolver&&) noexcept = default;
void CholmodSolver::analyze(const SparseMatrix&) {
  throw Error("CholmodSolver: not implemented");
}
void CholmodSolver::factorize(const SparseMatrix&) {
  throw Error("CholmodSolver: not implemented");
}
MatX CholmodSolver::solve(const MatX&) {
  throw Error("CholmodSolver: not implemented");
}
bool CholmodSolver::has_pattern_of(const SparseMatrix&) const {
  return false;
}
bool CholmodSolver::factorized() const {
  return false;
}
const CholmodStats& CholmodSolver::stats() const {
  return impl_->stats;
}

}  // namespace stiffx::fem
