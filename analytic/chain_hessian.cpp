#include "analytic/chain_hessian.hpp"

#include <array>
#include <cstddef>

#include "analytic/screw.hpp"
#include "core/errors.hpp"
#include "core/spatial.hpp"

namespace stiffx::analytic {

namespace {

/// Stiffness of component c of a joint: 0 free, > 0 elastic, < 0 rigid (locked).
double component_stiffness(const ElasticJoint& j, int c) {
  if (j.free[static_cast<std::size_t>(c)]) return 0;
  if (c == j.actuated_component && j.actuator_stiffness > 0) return j.actuator_stiffness;
  if (j.springs[c] > 0) return j.springs[c];
  return -1;
}

/// ad(a) b: the Lie bracket of twists (v; ω).
Twist bracket(const Twist& a, const Twist& b) {
  Twist r;
  r << a.tail<3>().cross(b.head<3>()) + a.head<3>().cross(b.tail<3>()),
      a.tail<3>().cross(b.tail<3>());
  return r;
}

/// Moves a joint rigidly by a rotation of `angle` about the line (point, axis), or by a
/// translation of `angle` along `axis` when `rotation` is false.
ElasticJoint moved(ElasticJoint j, const Vec3& point, const Vec3& axis, bool rotation,
                   double angle) {
  if (rotation) {
    const Mat3 R = rotation_about(axis, angle);
    j.point = point + R * (j.point - point);
    j.frame = R * j.frame;
  } else {
    j.point += angle * axis;
  }
  return j;
}

/// The forces τ_c = ξ_cᵀ w of the coordinates after k, with coordinate k moved by `h`.
VecX forces_after_move(const ElasticLimb& limb, const LimbChain& ch, Eigen::Index k,
                       const Vec3& ref, const Wrench& w, double h) {
  const ElasticJoint& jk = limb.joints[static_cast<std::size_t>(ch.joint[k])];
  const int ck = ch.component[k];
  const Vec3 axis = jk.frame.col(ck % 3);
  VecX tau = VecX::Zero(ch.twists.cols());
  for (Eigen::Index c = k + 1; c < ch.twists.cols(); ++c) {
    const ElasticJoint& j = limb.joints[static_cast<std::size_t>(ch.joint[c])];
    std::array<bool, 6> one{};
    one[static_cast<std::size_t>(ch.component[c])] = true;
    const ElasticJoint m = moved(j, jk.point, axis, ck >= 3, h);
    tau[c] = component_twists(m, one, ref).col(0).dot(w);
  }
  return tau;
}

}  // namespace

LimbChain limb_chain(const ElasticLimb& limb, const Vec3& reference) {
  LimbChain ch;
  std::vector<Twist> cols;
  for (std::size_t j = 0; j < limb.joints.size(); ++j) {
    for (int c = 0; c < 6; ++c) {
      const double k = component_stiffness(limb.joints[j], c);
      if (k < 0) continue;
      std::array<bool, 6> one{};
      one[static_cast<std::size_t>(c)] = true;
      cols.push_back(component_twists(limb.joints[j], one, reference).col(0));
      ch.stiffness.push_back(k);
      ch.joint.push_back(static_cast<int>(j));
      ch.component.push_back(c);
    }
  }
  ch.twists.resize(6, static_cast<Eigen::Index>(cols.size()));
  for (std::size_t i = 0; i < cols.size(); ++i)
    ch.twists.col(static_cast<Eigen::Index>(i)) = cols[i];
  return ch;
}

MatX chain_hessian(const MatX& twists, const Wrench& w) {
  const Eigen::Index n = twists.cols();
  MatX H = MatX::Zero(n, n);
  for (Eigen::Index c = 0; c < n; ++c)
    for (Eigen::Index k = 0; k < c; ++k) H(c, k) = bracket(twists.col(k), twists.col(c)).dot(w);
  return H;
}

MatX chain_hessian_fd(const ElasticLimb& limb, const Vec3& reference, const Wrench& w, double h) {
  const LimbChain ch = limb_chain(limb, reference);
  const Eigen::Index n = ch.twists.cols();
  MatX H = MatX::Zero(n, n);
  for (Eigen::Index k = 0; k < n; ++k) {
    H.col(k) = (forces_after_move(limb, ch, k, reference, w, h) -
                forces_after_move(limb, ch, k, reference, w, -h)) /
               (2 * h);
  }
  return H;
}

namespace {

/// The bordered matrix of the chain under `w` (stiffness rows scaled by 1/s) and its check.
MatX bordered_matrix(const LimbChain& ch, const Wrench& w, double s) {
  const Eigen::Index n = ch.twists.cols();
  MatX A = MatX::Zero(6 + n, n + 6);
  A.topLeftCorner(6, n) = ch.twists;
  A.bottomLeftCorner(n, n) = chain_hessian(ch.twists, w) / s;
  for (Eigen::Index c = 0; c < n; ++c) A(6 + c, c) -= ch.stiffness[static_cast<std::size_t>(c)] / s;
  A.bottomRightCorner(n, 6) = ch.twists.transpose();
  return A;
}

/// Min-norm solution of A Z = B by a complete orthogonal decomposition; throws unless consistent.
MatX solve_consistent(const MatX& A, const MatX& B, const std::string& limb) {
  Eigen::CompleteOrthogonalDecomposition<MatX> cod;
  cod.setThreshold(1e-10);  // an idle spin is an exact null motion: round-off ~1e-16
  cod.compute(A);
  const MatX Z = cod.solve(B);
  STIFFX_CHECK((A * Z - B).norm() <= 1e-8 * B.norm() || B.isZero(), SolverError,
               "limb '" << limb << "': the loaded chain equations are inconsistent");
  return Z;
}

/// Checks the chain can follow the platform; returns the stiffness scale s (largest k).
double check_chain(const LimbChain& ch, const std::string& limb) {
  const Eigen::JacobiSVD<MatX> svd(ch.twists);
  // Unit twists with arms of a limb's size: a singular value below 1e-9 of the largest is a
  // direction the coordinates cannot follow.
  STIFFX_CHECK(ch.twists.cols() >= 6 && svd.singularValues()(5) > 1e-9 * svd.singularValues()(0),
               InputError,
               "limb '" << limb << "': its passive and elastic joint components do not span the "
                        << "six platform motions, so the chain route cannot follow the platform "
                        << "(a rigid joint component or a link carries load: give it a spring)");
  double s = 0;
  for (double k : ch.stiffness) s = std::max(s, k);
  STIFFX_CHECK(s > 0, InputError, "limb '" << limb << "': no elastic joint component");
  return s;
}

/// About the moving P: m_P = m_O + (O − P) × f, so δm = δm_O + f × δp.
void add_moving_point_term(Mat6& K, const Wrench& w) {
  K.bottomLeftCorner<3, 3>() += skew(w.head<3>());
}

}  // namespace

Mat6 chain_tangent_stiffness(const LimbChain& ch, const Wrench& w, const std::string& limb) {
  const double s = check_chain(ch, limb);
  const Eigen::Index n = ch.twists.cols();
  MatX B = MatX::Zero(6 + n, 6);
  B.topRows(6) = Mat6::Identity();
  Mat6 K = s * solve_consistent(bordered_matrix(ch, w, s), B, limb).bottomRows(6);
  add_moving_point_term(K, w);
  return K;
}

Mat6 limb_geometric_stiffness(const ElasticLimb& limb, const Vec3& reference, const Wrench& w) {
  const LimbChain ch = limb_chain(limb, reference);
  const double s = check_chain(ch, limb.name);
  const Eigen::Index n = ch.twists.cols();
  MatX B = MatX::Zero(6 + n, 6);
  B.topRows(6) = Mat6::Identity();
  const MatX A0 = bordered_matrix(ch, Wrench::Zero(), s);
  const MatX Aw = bordered_matrix(ch, w, s);
  // The load-induced change solved for directly, A(w) ΔZ = −(A(w) − A(0)) Z(0), instead of
  // subtracting two tangents of size |K|: no cancellation of K against itself.
  const MatX Z0 = solve_consistent(A0, B, limb.name);
  const MatX dZ = solve_consistent(Aw, -(Aw - A0) * Z0, limb.name);
  Mat6 K = s * dZ.bottomRows(6);
  add_moving_point_term(K, w);
  return K;
}

}  // namespace stiffx::analytic
