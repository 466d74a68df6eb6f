#pragma once
/// \file
/// Elimination of rigid components (supports, RBE2, RBE3, rigid connector components) by a
/// master/slave transformation u_full = T q. No penalty, no Lagrange multipliers: the reduced
/// stiffness Tᵀ K T stays symmetric positive definite for CHOLMOD (docs/architecture.md, "FE
/// modelling").
///
/// Every constraint is a linear multi-point constraint "full dof s = Σ_j c_j · full dof j". A
/// master may itself be a slave of another constraint; masters are resolved recursively when T
/// is built. A dof may be the slave of one constraint only; cycles are errors.
#include <Eigen/Sparse>
#include <cstdint>
#include <string>
#include <vector>

#include "fem/dof_map.hpp"
#include "fem/model.hpp"

namespace stiffx::fem {

using SparseMatrix = Eigen::SparseMatrix<double>;  ///< column-major, int indices
/// Upper triangle (row ≤ column) of a symmetric matrix: compressed columns, sorted rows, 64-bit
/// indices (= SuiteSparse_long on LP64), the layout CHOLMOD reads without a copy.
using UpperMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, std::int64_t>;
using Triplet = Eigen::Triplet<double>;

/// One term c · u_dof of a constraint's right-hand side.
struct MpcTerm {
  int dof = -1;     ///< full dof index
  double coef = 0;  ///< coefficient [unit of slave / unit of master, e.g. m/rad]
};

/// u_full[slave_dof] = Σ terms (an empty sum holds the dof at zero).
struct LinearConstraint {
  std::string name;  ///< owner (support, coupling or connector name), used in errors
  int slave_dof = -1;
  std::vector<MpcTerm> terms;
};

/// A suppressed idle mode (docs/architecture.md, "FE modelling"): the relative rotation about
/// `axis` of connector `connector` is made rigid. Produced by the mechanism diagnosis.
struct IdleModeSuppression {
  int connector = -1;        ///< index into Model::connectors
  int body = -1;             ///< body (diagnosis numbering) whose spin it suppresses
  Vec3 axis = Vec3::Zero();  ///< unit spin axis, base frame
  std::string description;   ///< human-readable, e.g. "leg L1 spin about S1–S2"
};

/// The set of all constraints of a model, in insertion order.
class ConstraintSet {
 public:
  /// \param n_full_dofs number of full dofs (DofMap::n_dofs)
  explicit ConstraintSet(int n_full_dofs = 0);

  /// Adds "u[slave_dof] = Σ terms". Throws InputError if slave_dof is out of range or already a
  /// slave (the message names both constraints), or a term's dof is out of range.
  void add(LinearConstraint c);

  /// Adds the rigid rows "G u = 0" of a connector-like constraint, choosing the slave dofs by QR
  /// with column pivoting among the independent dofs the rows involve. Already-eliminated dofs
  /// are substituted by their (recursively resolved) expressions first. The groups of
  /// `preferred_slaves` are tried in order (e.g. node b's 6 dofs, then node a's): within a group,
  /// QR with column pivoting of the rows (projected off the pivots already chosen) picks the
  /// best-conditioned dofs, so rotated joint frames work; dofs outside every group are used last.
  /// Rows made redundant by earlier constraints (consistent, since homogeneous) are dropped and
  /// listed in redundant_rows(). Throws InputError naming `name` if a row has a bad dof.
  /// \param rows each row: terms Σ c_j u_j = 0 (full dofs)
  void add_rigid_rows(const std::string& name, const std::vector<std::vector<MpcTerm>>& rows,
                      const std::vector<std::vector<int>>& preferred_slaves);

  /// Number of full dofs.
  int n_full_dofs() const { return n_full_; }
  /// Constraint index for which dof is a slave, or −1.
  int slave_constraint(int dof) const { return slave_of_[dof]; }
  /// All constraints, in insertion order.
  const std::vector<LinearConstraint>& constraints() const { return constraints_; }
  /// Rigid rows dropped as redundant (see add_rigid_rows), with their owner names.
  const std::vector<std::string>& redundant_rows() const { return redundant_; }

  /// Resolves u[dof] in terms of independent (non-slave) dofs only. Throws InputError on a
  /// cycle, naming the constraints on it.
  std::vector<MpcTerm> resolve(int dof) const;

 private:
  void resolve_into(int dof, double scale, std::vector<MpcTerm>& out,
                    std::vector<int>& stack) const;
  int n_full_ = 0;
  std::vector<LinearConstraint> constraints_;
  std::vector<int> slave_of_;
  std::vector<std::string> redundant_;
};

/// Adds u = 0 for every fixed dof of every support (for 3-DOF nodes only the first three flags
/// count).
void add_support_constraints(const Model& model, const DofMap& dofs, ConstraintSet& set);

/// Adds the RBE2 rows of every rigid coupling: u_s = u_r + θ_r × (x_s − x_r), θ_s = θ_r (6-DOF
/// slaves).
void add_rigid_coupling_constraints(const Model& model, const DofMap& dofs, ConstraintSet& set);

/// Adds the rigid components of every connector, plus the rotation rows of the suppressed idle
/// modes. Slave side: node b's dofs, then node a's, then whatever QR picks (see add_rigid_rows),
/// so rotated joint frames work.
void add_connector_constraints(const Model& model, const DofMap& dofs,
                               const std::vector<IdleModeSuppression>& idle, ConstraintSet& set);

/// All constraints of a model in the fixed order: supports, rigid couplings, distributing
/// couplings (fem/solid_assembly.hpp), connectors (with the idle suppressions).
ConstraintSet build_model_constraints(const Model& model, const DofMap& dofs,
                                      const std::vector<IdleModeSuppression>& idle = {});

/// The transformation u_full = T q.
struct Reduction {
  SparseMatrix T;                    ///< n_full × n_reduced
  std::vector<int> reduced_of_full;  ///< reduced index of an independent full dof, −1 for slaves
  std::vector<int> full_of_reduced;  ///< full dof of each reduced dof
  int n_full = 0;
  int n_reduced = 0;
};

/// Builds T from a constraint set: independent dofs map to themselves, each slave to its
/// resolved expression.
Reduction build_reduction(const ConstraintSet& set);

/// Reduced matrix Tᵀ K T (K: n_full × n_full symmetric).
SparseMatrix reduce_matrix(const Reduction& r, const SparseMatrix& K_full);

/// Per reduced dof: its node (the group METIS orders together, for the static and the modal
/// factorization alike), numbered over the nodes that keep at least one reduced dof.
std::vector<int> node_groups(const DofMap& dofs, const Reduction& r);

}  // namespace stiffx::fem
