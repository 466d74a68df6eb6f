#include "fem/buckling.hpp"

#include <Spectra/SymGEigsShiftSolver.h>
#include <Spectra/SymGEigsSolver.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/errors.hpp"
#include "core/spatial.hpp"
#include "fem/assembly.hpp"
#include "fem/element/beam_geometric_stiffness.hpp"
#include "fem/reduced_assembly.hpp"
#include "fem/solid_assembly.hpp"

namespace stiffx::fem {

namespace {

/// The offset loads of the analysis: the given ones and, under gravity, every nodal mass's weight
/// at its centre of mass.
std::vector<OffsetLoad> all_offset_loads(const Model& model, const BucklingLoad& load) {
  std::vector<OffsetLoad> out = load.offset_loads;
  if (!load.gravity.isZero(0))
    for (const NodalMass& m : model.masses)
      if (m.m > 0) out.push_back({m.node, m.c, m.m * load.gravity});
  for (const OffsetLoad& o : out)
    STIFFX_CHECK(o.node >= 0 && o.node < static_cast<int>(model.nodes.size()) &&
                     model.nodes[o.node].n_dofs == 6,
                 InputError, "buckling: offset load on node " << o.node << ", not a 6-DOF node");
  return out;
}

/// The full load vector f: nodal loads, the reference wrench, gravity and the offset loads'
/// force and moment at their node.
VecX full_load(const Model& model, const DofMap& dofs, const BucklingLoad& load,
               const std::vector<OffsetLoad>& offsets) {
  VecX f = VecX::Zero(dofs.n_dofs);
  if (load.nodal.size() > 0) {
    STIFFX_CHECK(load.nodal.size() == dofs.n_dofs, InputError,
                 "buckling: nodal load has " << load.nodal.size() << " entries, the model "
                                             << dofs.n_dofs << " dofs");
    f += load.nodal;
  }
  if (load.reference_node >= 0)
    f.segment<6>(dofs.first_dof[load.reference_node]) += load.reference_wrench;
  if (!load.gravity.isZero(0)) f += assemble_gravity_load(model, dofs, load.gravity);
  for (const OffsetLoad& o : offsets) {
    const int n0 = dofs.first_dof[o.node];
    f.segment<3>(n0) += o.force;
    f.segment<3>(n0 + 3) += o.offset.cross(o.force);
  }
  return f;
}

/// ½ (g dᵀ + d gᵀ) − (g·d) I: the Hessian of g·(exp([θ]×) d − d) at θ = 0.
Mat3 offset_hessian(const Vec3& g, const Vec3& d) {
  return 0.5 * (g * d.transpose() + d * g.transpose()) - g.dot(d) * Mat3::Identity();
}

void add_block(int r0, const Mat3& H, std::vector<Triplet>& out) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out.emplace_back(r0 + i, r0 + j, H(i, j));
}

/// For every full translation dof, the translation dof whose force it passes on (−1: none): an
/// RBE2 slave's u_s,k follows the reference's u_r,k; across a joint whose three translations are
/// rigid, the side the elimination made the slave follows the other side. These links form a
/// forest (the elimination refuses cycles).
std::vector<int> translation_parents(const Model& model, const DofMap& dofs,
                                     const ConstraintSet& set) {
  std::vector<int> parent(dofs.n_dofs, -1);
  for (const RigidCoupling& c : model.rigid_couplings)
    for (int s : c.nodes)
      for (int k = 0; k < 3; ++k)
        parent[dofs.first_dof[s] + k] = dofs.first_dof[c.reference_node] + k;
  const auto eliminated_by = [&](int dof, const std::string& name) {
    const int ci = set.slave_constraint(dof);
    return ci >= 0 && set.constraints()[ci].name == name;
  };
  for (const Connector& c : model.connectors) {
    bool rigid = true;
    for (int k = 0; k < 3; ++k)
      rigid = rigid && c.components[k].kind == JointComponent::Kind::rigid;
    if (!rigid) continue;
    const int a0 = dofs.first_dof[c.node_a], b0 = dofs.first_dof[c.node_b];
    for (int k = 0; k < 3; ++k) {
      if (eliminated_by(b0 + k, c.name))
        parent[b0 + k] = a0 + k;
      else if (eliminated_by(a0 + k, c.name))
        parent[a0 + k] = b0 + k;
    }
  }
  return parent;
}

/// The force each translation dof passes on: its own unbalanced force g = K u − f (what the
/// elements and the load at it leave to the constraints) plus what its descendants pass on.
VecX passed_forces(const std::vector<int>& parent, const VecX& g) {
  const int n = static_cast<int>(parent.size());
  std::vector<int> depth(n, -1);
  for (int i = 0; i < n; ++i) {
    int d = 0;
    for (int j = parent[i]; j >= 0 && d <= n; j = parent[j]) ++d;
    STIFFX_CHECK(d <= n, SolverError, "geometric stiffness: cyclic rigid links at dof " << i);
    depth[i] = d;
  }
  std::vector<int> order(n);
  for (int i = 0; i < n; ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return depth[a] > depth[b]; });
  VecX F = g;
  for (int i : order)
    if (parent[i] >= 0) F(parent[i]) += F(i);
  return F;
}

/// Second-order terms of the rigid arms: every RBE2 slave s passes the force F_s through its arm
/// d = x_s − x_r and adds offset_hessian(F_s, d) to θ_r.
void add_rigid_offset_triplets(const Model& model, const DofMap& dofs, const ConstraintSet& set,
                               const VecX& g, std::vector<Triplet>& out) {
  const VecX F = passed_forces(translation_parents(model, dofs, set), g);
  for (const RigidCoupling& c : model.rigid_couplings) {
    const int r = c.reference_node;
    for (int s : c.nodes) {
      const Vec3 Fs = F.segment<3>(dofs.first_dof[s]);
      add_block(dofs.first_dof[r] + 3, offset_hessian(Fs, model.nodes[s].x - model.nodes[r].x),
                out);
    }
  }
}

}  // namespace

SparseMatrix assemble_geometric_stiffness(const Model& model, const DofMap& dofs,
                                          const ConstraintSet& constraints, const VecX& u_full,
                                          const VecX& f_full,
                                          const std::vector<BeamSectionForces>& section_forces,
                                          const std::vector<OffsetLoad>& offset_loads,
                                          bool rigid_offset_terms) {
  STIFFX_CHECK(section_forces.size() == model.beams.size(), InputError,
               "geometric stiffness: " << section_forces.size() << " section forces for "
                                       << model.beams.size() << " beams");
  std::vector<Triplet> trip;
  std::size_t n_solid_entries = 0;
  for (const SolidElement& s : model.solids)
    n_solid_entries += static_cast<std::size_t>(9 * n_solid_nodes(s.type) * n_solid_nodes(s.type));
  trip.reserve(144 * model.beams.size() + n_solid_entries + 9 * model.nodes.size());
  for (std::size_t e = 0; e < model.beams.size(); ++e) {
    const BeamElement& b = model.beams[e];
    const Mat12 Kg = beam_geometric_stiffness(model, b, section_forces[e]);
    const int d[2] = {dofs.first_dof[b.node_a], dofs.first_dof[b.node_b]};
    for (int i = 0; i < 12; ++i)
      for (int j = 0; j < 12; ++j) trip.emplace_back(d[i / 6] + i % 6, d[j / 6] + j % 6, Kg(i, j));
  }
  // The solids' K_σ from the stress of u (σ = D B u_e at the quadrature points).
  add_element_triplets(SolidStressStiffnessProvider(model, dofs, u_full), trip);
  if (rigid_offset_terms) {
    if (!model.rigid_couplings.empty()) {  // the unbalanced force K u − f feeds the arms only
      const VecX g = assemble_stiffness(model, dofs) * u_full - f_full;
      add_rigid_offset_triplets(model, dofs, constraints, g, trip);
    }
    for (const OffsetLoad& o : offset_loads)
      add_block(dofs.first_dof[o.node] + 3, -offset_hessian(o.force, o.offset), trip);
  }
  SparseMatrix K_G(dofs.n_dofs, dofs.n_dofs);
  K_G.setFromTriplets(trip.begin(), trip.end());
  return K_G;
}

namespace {

/// Section forces of every beam from u: K_e u_e minus the beam's own consistent gravity load,
/// so that a self-weighted beam gets N varying along it.
std::vector<BeamSectionForces> all_section_forces(const Model& model, const DofMap& dofs,
                                                  const VecX& u, const Vec3& gravity) {
  std::vector<BeamSectionForces> out;
  out.reserve(model.beams.size());
  for (const BeamElement& b : model.beams) {
    Vec12 ue;
    ue << u.segment<6>(dofs.first_dof[b.node_a]), u.segment<6>(dofs.first_dof[b.node_b]);
    BeamSectionForces f = compute_beam_section_forces(model, b, ue);
    if (!gravity.isZero(0)) {
      const Vec3& xa = model.nodes[b.node_a].x;
      const Mat12 T =
          beam_global_to_local(beam_local_axes(xa, model.nodes[b.node_b].x, b.orientation));
      const Vec12 fg = T * timoshenko_gravity_load(model, b, gravity);
      f.at_a += fg.head<6>();
      f.at_b -= fg.tail<6>();
    }
    out.push_back(f);
  }
  return out;
}

/// The reduced indices of the reference node's six dofs (all independent).
std::vector<int> reference_dofs(const BucklingData& data, int reference_node) {
  std::vector<int> r(6);
  const int r0 = data.statics.dofs.first_dof[reference_node];
  for (int i = 0; i < 6; ++i) {
    r[i] = data.statics.reduction.reduced_of_full[r0 + i];
    STIFFX_CHECK(r[i] >= 0, InputError,
                 "buckling: dof " << i << " of reference node " << reference_node
                                  << " is eliminated by a constraint; use a master node");
  }
  return r;
}

/// 6×6 stiffness about the reference node condensed from the factored matrix: six unit wrenches
/// at its dofs, C = their displacements there, K = C⁻¹ (as fem/platform_stiffness).
Mat6 condense_onto(CholmodSolver& solver, const std::vector<int>& r, int n, const char* what) {
  MatX F = MatX::Zero(n, 6);
  for (int i = 0; i < 6; ++i) F(r[i], i) = 1.0;
  const MatX Q = solver.solve(F);
  Mat6 C;
  for (int i = 0; i < 6; ++i) C.row(i) = Q.row(r[i]);
  C = 0.5 * (C + C.transpose()).eval();
  Eigen::LLT<Mat6> llt(C);
  STIFFX_CHECK(llt.info() == Eigen::Success, SolverError,
               "buckling: the " << what << " platform compliance is not positive definite");
  Mat6 K = llt.solve(Mat6::Identity());
  return 0.5 * (K + K.transpose());
}

/// The platform's 6×6 tangent: K + K_G factored (refused when not positive definite: at or beyond
/// the first buckling load), condensed onto the reference node, plus the dead moment's −½[m]×.
void compute_platform_tangent(const BucklingLoad& load, BucklingData& data) {
  const UpperMatrix Kt_upper = upper_of(data.K_t);
  // The pattern of K + K_G depends on the topology only: a pose sweep keeps its analysis.
  if (!data.tangent_solver.has_pattern_of(Kt_upper)) {
    data.tangent_solver.release();
    data.tangent_solver.analyze(Kt_upper);
  }
  try {
    data.tangent_solver.factorize(Kt_upper);
  } catch (const SolverError& e) {
    std::ostringstream os;
    os << "buckling: the tangent K + K_G is not positive definite: the load is at or beyond its "
          "first buckling load";
    if (!data.load_factors.empty()) os << " (lambda_1 = " << data.load_factors[0] << ")";
    os << "; set BucklingOptions::platform_tangent = false for the modes alone (" << e.what()
       << ")";
    throw SolverError(os.str());
  }
  const std::vector<int> r = reference_dofs(data, load.reference_node);
  const int n = data.statics.n_reduced_dofs;
  data.K_platform = condense_onto(data.statics.solver, r, n, "elastic");
  data.K_t_symmetric = condense_onto(data.tangent_solver, r, n, "tangent");
  // The dead moment held at P: the reference wrench and any nodal moment at the node.
  data.reference_moment = load.reference_wrench.tail<3>();
  if (load.nodal.size() > 0)
    data.reference_moment +=
        load.nodal.segment<3>(data.statics.dofs.first_dof[load.reference_node] + 3);
  data.K_t_platform = data.K_t_symmetric;
  data.K_t_platform.bottomRightCorner<3, 3>() -= 0.5 * skew(data.reference_moment);
}

}  // namespace

namespace {

/// y = A x for a sparse symmetric A (Spectra's OpType / BOpType product).
class ProductOp {
 public:
  using Scalar = double;
  explicit ProductOp(const SparseMatrix& A, double scale = 1.0) : A_(A), scale_(scale) {}
  Eigen::Index rows() const { return A_.rows(); }
  Eigen::Index cols() const { return A_.cols(); }
  void perform_op(const double* x_in, double* y_out) const {
    Eigen::Map<VecX>(y_out, A_.rows()).noalias() =
        scale_ * (A_ * Eigen::Map<const VecX>(x_in, A_.cols()));
  }

 private:
  const SparseMatrix& A_;
  double scale_;
};

/// B = K for Spectra's RegularInverse mode: the product, and the solve with the factor of K the
/// static solve made.
class StiffnessOp : public ProductOp {
 public:
  StiffnessOp(const SparseMatrix& K, CholmodSolver& factor) : ProductOp(K), factor_(&factor) {}
  void solve(const double* x_in, double* y_out) const {
    const MatX b = Eigen::Map<const VecX>(x_in, rows());
    Eigen::Map<VecX>(y_out, rows()) = factor_->solve(b).col(0);
  }

 private:
  CholmodSolver* factor_;
};

/// y = (K + σ K_G)⁻¹ x with the factor in hand (Spectra's buckling-mode OpType: A = K,
/// B = −K_G, so A − σB = K + σK_G).
class ShiftedSolveOp {
 public:
  using Scalar = double;
  ShiftedSolveOp(CholmodSolver& factor, Eigen::Index n, double sigma)
      : factor_(&factor), n_(n), sigma_(sigma) {}
  Eigen::Index rows() const { return n_; }
  Eigen::Index cols() const { return n_; }
  void set_shift(double sigma) {
    STIFFX_CHECK(
        sigma == sigma_, SolverError,
        "buckling: shift " << sigma << " asked, the factor is of K + " << sigma_ << " K_G");
  }
  void perform_op(const double* x_in, double* y_out) const {
    const MatX b = Eigen::Map<const VecX>(x_in, n_);
    Eigen::Map<VecX>(y_out, n_) = factor_->solve(b).col(0);
  }

 private:
  CholmodSolver* factor_;
  Eigen::Index n_;
  double sigma_;
};

/// Lanczos for the lowest positive load factors; fills lambda (ascending) and Q (reduced).
void solve_buckling_modes(const BucklingOptions& o, BucklingData& data, VecX& lambda, MatX& Q) {
  const int n = data.statics.n_reduced_dofs, nev = std::min(o.n_modes, n - 1);
  const int ncv = o.ncv > 0 ? std::min(n, o.ncv) : std::min(n, std::max(2 * nev + 1, nev + 20));
  VecX values;
  if (o.shift == 0.0) {
    // (−K_G) φ = μ K φ, μ = 1/λ: the largest μ are the lowest positive λ.
    ProductOp op(data.K_G, -1.0);
    StiffnessOp bop(data.K, data.statics.solver);
    Spectra::SymGEigsSolver<ProductOp, StiffnessOp, Spectra::GEigsMode::RegularInverse> eigs(
        op, bop, nev, ncv);
    eigs.init();
    const Eigen::Index n_conv = eigs.compute(Spectra::SortRule::LargestAlge, o.max_iterations,
                                             o.tolerance, Spectra::SortRule::LargestAlge);
    STIFFX_CHECK(eigs.info() == Spectra::CompInfo::Successful && n_conv >= nev, SolverError,
                 "buckling: Lanczos converged " << n_conv << " of " << nev << " modes");
    values = eigs.eigenvalues();
    Q = eigs.eigenvectors();
    for (Eigen::Index i = 0; i < values.size(); ++i)
      values(i) = values(i) > 0 ? 1.0 / values(i) : -1.0;
  } else {
    const UpperMatrix A = upper_of(SparseMatrix(data.K + o.shift * data.K_G));
    if (!data.tangent_solver.has_pattern_of(A)) {
      data.tangent_solver.release();
      data.tangent_solver.analyze(A);
    }
    data.tangent_solver.factorize(A);  // SolverError unless K + σK_G is positive definite
    ShiftedSolveOp op(data.tangent_solver, n, o.shift);
    ProductOp bop(data.K);
    Spectra::SymGEigsShiftSolver<ShiftedSolveOp, ProductOp, Spectra::GEigsMode::Buckling> eigs(
        op, bop, nev, ncv, o.shift);
    eigs.init();
    const Eigen::Index n_conv = eigs.compute(Spectra::SortRule::LargestMagn, o.max_iterations,
                                             o.tolerance, Spectra::SortRule::SmallestAlge);
    STIFFX_CHECK(eigs.info() == Spectra::CompInfo::Successful && n_conv >= nev, SolverError,
                 "buckling: Lanczos (buckling mode) converged " << n_conv << " of " << nev);
    values = eigs.eigenvalues();
    Q = eigs.eigenvectors();
  }
  // Keep the positive load factors, ascending.
  std::vector<int> idx;
  for (int i = 0; i < values.size(); ++i)
    if (values(i) > 0) idx.push_back(i);
  std::sort(idx.begin(), idx.end(), [&](int a, int b) { return values(a) < values(b); });
  STIFFX_CHECK(!idx.empty(), SolverError,
               "buckling: no positive load factor among the " << nev << " modes found");
  lambda.resize(static_cast<int>(idx.size()));
  MatX Qs(n, lambda.size());
  for (std::size_t k = 0; k < idx.size(); ++k) {
    lambda(int(k)) = values(idx[k]);
    Qs.col(int(k)) = Q.col(idx[k]);
  }
  Q = Qs;
}

double inf_norm(const SparseMatrix& A) {
  VecX row = VecX::Zero(A.rows());
  for (int j = 0; j < A.outerSize(); ++j)
    for (SparseMatrix::InnerIterator it(A, j); it; ++it) row(it.row()) += std::abs(it.value());
  return A.rows() > 0 ? row.maxCoeff() : 0.0;
}

/// K-normalizes the modes, checks their residuals, and splits their strain energy by beam.
void finish_modes(const Model& model, const BucklingOptions& o, const VecX& lambda, MatX& Q,
                  BucklingData& data) {
  const int m = static_cast<int>(lambda.size());
  const double nK = inf_norm(data.K), nG = inf_norm(data.K_G);
  data.load_factors.assign(lambda.data(), lambda.data() + m);
  data.residual.assign(m, 0.0);
  for (int i = 0; i < m; ++i) {
    Q.col(i) /= std::sqrt(Q.col(i).dot(data.K * Q.col(i)));
    const VecX r = data.K * Q.col(i) + lambda(i) * (data.K_G * Q.col(i));
    data.residual[i] = r.lpNorm<Eigen::Infinity>() /
                       ((nK + std::abs(lambda(i)) * nG) * Q.col(i).lpNorm<Eigen::Infinity>());
    STIFFX_CHECK(std::isfinite(data.residual[i]) && data.residual[i] <= o.residual_tolerance,
                 SolverError,
                 "buckling: mode " << i + 1 << " residual " << data.residual[i] << " exceeds "
                                   << o.residual_tolerance);
  }
  data.modes = data.statics.reduction.T * Q;
  const DofMap& dofs = data.statics.dofs;
  data.beam_energy_fraction = MatX::Zero(static_cast<int>(model.beams.size()), m);
  data.dominant_beam.assign(m, -1);
  for (std::size_t e = 0; e < model.beams.size(); ++e) {
    const BeamElement& b = model.beams[e];
    const Mat12 Ke = timoshenko_global_stiffness(model, b);
    for (int i = 0; i < m; ++i) {
      Vec12 pe;
      pe << data.modes.col(i).segment<6>(dofs.first_dof[b.node_a]),
          data.modes.col(i).segment<6>(dofs.first_dof[b.node_b]);
      data.beam_energy_fraction(int(e), i) = pe.dot(Ke * pe);  // φᵀKφ = 1: a fraction
    }
  }
  for (int i = 0; i < m && model.beams.size() > 0; ++i)
    data.beam_energy_fraction.col(i).maxCoeff(&data.dominant_beam[i]);
}

}  // namespace

void compute_buckling(const Model& model, const BucklingLoad& load, const BucklingOptions& o,
                      BucklingData& data) {
  STIFFX_CHECK(o.n_modes >= 0, InputError, "buckling: n_modes must be >= 0");
  STIFFX_CHECK(std::isfinite(o.shift), InputError, "buckling: the shift must be finite");
  const int ref = load.reference_node;
  STIFFX_CHECK(
      ref < static_cast<int>(model.nodes.size()) && (ref < 0 || model.nodes[ref].n_dofs == 6),
      InputError, "buckling: reference node " << ref << " is not a 6-DOF node");
  validate_model(model);
  const std::vector<OffsetLoad> offsets = all_offset_loads(model, load);
  const DofMap dofs = build_dof_map(model);
  data.load = full_load(model, dofs, load, offsets);
  STIFFX_CHECK(data.load.lpNorm<Eigen::Infinity>() > 0, InputError,
               "buckling: the load is zero (no reference wrench, nodal load, offset load or "
               "gravity): there is nothing to buckle");
  PlatformStiffnessOptions so = o.statics;
  if (ref >= 0 && so.mechanism.reference_node < 0) so.mechanism.reference_node = ref;
  // The static solve: mechanism diagnosis (SingularStiffness by name), elimination, factor of K.
  data.u = compute_static_response(model, data.load, so, data.statics).col(0);
  data.section_forces = all_section_forces(model, dofs, data.u, load.gravity);
  // The constraints as solved (deterministic: the same set compute_static_response built).
  const ConstraintSet set = build_model_constraints(model, dofs, data.statics.mechanisms.idle);
  const SparseMatrix KG_full = assemble_geometric_stiffness(
      model, dofs, set, data.u, data.load, data.section_forces, offsets, o.rigid_offset_terms);
  data.K = full_from_upper(data.statics.assembly.K);
  data.K_G = reduce_matrix(data.statics.reduction, KG_full);
  data.K_G = 0.5 * (data.K_G + SparseMatrix(data.K_G.transpose()));
  data.K_t = data.K + data.K_G;
  data.load_factors.clear();
  data.residual.clear();
  data.modes.resize(data.statics.n_full_dofs, 0);
  data.beam_energy_fraction.resize(static_cast<int>(model.beams.size()), 0);
  data.dominant_beam.clear();
  if (o.n_modes > 0) {
    VecX lambda;
    MatX Q;
    solve_buckling_modes(o, data, lambda, Q);
    finish_modes(model, o, lambda, Q, data);
  }
  data.K_platform = data.K_t_symmetric = data.K_t_platform = Mat6::Zero();
  data.reference_moment.setZero();
  if (ref >= 0 && o.platform_tangent) compute_platform_tangent(load, data);
}

}  // namespace stiffx::fem
