#include "analytic/screw.hpp"

#include <cmath>

#include "core/errors.hpp"

namespace stiffx::analytic {

Mat6 delta_exchange() {
  Mat6 D = Mat6::Zero();
  D.topRightCorner<3, 3>() = Mat3::Identity();
  D.bottomLeftCorner<3, 3>() = Mat3::Identity();
  return D;
}

Vec6 ray_to_axis(const Vec6& ray) {
  Vec6 a;
  a << ray.tail<3>(), ray.head<3>();
  return a;
}

Vec6 axis_to_ray(const Vec6& axis) {
  return ray_to_axis(axis);
}

double reciprocal(const Twist& t, const Wrench& w) {
  return t.dot(w);
}

double reciprocal_ray(const Vec6& s1, const Vec6& s2) {
  return s1.head<3>().dot(s2.tail<3>()) + s1.tail<3>().dot(s2.head<3>());
}

namespace {
Vec3 unit(const Vec3& d, const char* what) {
  const double n = d.norm();
  STIFFX_CHECK(n > 0 && std::isfinite(n), InputError, what << ": zero or non-finite direction");
  return d / n;
}
}  // namespace

Twist twist_about_line(const Vec3& point, const Vec3& direction, double pitch,
                       const Vec3& reference) {
  const Vec3 n = unit(direction, "twist_about_line");
  Twist t;
  t << (point - reference).cross(n) + pitch * n, n;
  return t;
}

Twist translation_twist(const Vec3& direction) {
  Twist t;
  t << unit(direction, "translation_twist"), Vec3::Zero();
  return t;
}

Wrench wrench_along_line(const Vec3& point, const Vec3& direction, double pitch,
                         const Vec3& reference) {
  const Vec3 n = unit(direction, "wrench_along_line");
  Wrench w;
  w << n, (point - reference).cross(n) + pitch * n;
  return w;
}

Wrench couple(const Vec3& direction) {
  Wrench w;
  w << Vec3::Zero(), unit(direction, "couple");
  return w;
}

namespace {
// Screw of ray coordinates (a; b) = (line vector; moment about reference): shared by twists
// (a = ω, b = v) and wrenches (a = f, b = m).
Screw screw_of_ray(const Vec3& a, const Vec3& b, const Vec3& reference, double tol,
                   const char* what) {
  const double na = a.norm(), nb = b.norm();
  STIFFX_CHECK(na > 0 || nb > 0, Error, what << ": zero screw has no axis");
  Screw s;
  if (na <= tol * nb) {
    s.direction = b / nb;
    s.point = Vec3::Zero();
    s.pitch = std::numeric_limits<double>::infinity();
    s.magnitude = nb;
    return s;
  }
  s.direction = a / na;
  s.magnitude = na;
  s.pitch = a.dot(b) / (na * na);
  // b = (ρ − r) × a + h a; the foot of the perpendicular from r is r + a × b / |a|².
  s.point = reference + a.cross(b) / (na * na);
  return s;
}
}  // namespace

Screw screw_of_twist(const Twist& t, const Vec3& reference, double tol) {
  return screw_of_ray(t.tail<3>(), t.head<3>(), reference, tol, "screw_of_twist");
}

Screw screw_of_wrench(const Wrench& w, const Vec3& reference, double tol) {
  return screw_of_ray(w.head<3>(), w.tail<3>(), reference, tol, "screw_of_wrench");
}

Wrench wrench_at_point(const Wrench& w_at_A, const Vec3& A, const Vec3& B) {
  return wrench_transfer(A, B) * w_at_A;
}

Twist twist_at_point(const Twist& t_at_A, const Vec3& A, const Vec3& B) {
  return twist_transfer(A, B) * t_at_A;
}

Twist twist_to_frame(const Twist& t_old, const RigidTransform& T_old_new) {
  return adjoint(T_old_new.inverse()) * t_old;
}

Wrench wrench_to_frame(const Wrench& w_old, const RigidTransform& T_old_new) {
  return adjoint(T_old_new).transpose() * w_old;
}

Mat6 stiffness_to_frame(const Mat6& K_old, const RigidTransform& T_old_new) {
  const Mat6 Ad = adjoint(T_old_new);
  return Ad.transpose() * K_old * Ad;
}

Mat6 compliance_to_frame(const Mat6& C_old, const RigidTransform& T_old_new) {
  const Mat6 Ai = adjoint(T_old_new.inverse());
  return Ai * C_old * Ai.transpose();
}

namespace {
ReciprocalBasis null_space_of_transpose(const MatX& S, double rel_tol, const char* what) {
  STIFFX_CHECK(S.rows() == 6, InputError,
               what << ": screw system must have 6 rows, has " << S.rows());
  STIFFX_CHECK(rel_tol > 0 && rel_tol < 1e-2, InputError, what << ": bad tolerance " << rel_tol);
  ReciprocalBasis out;
  if (S.cols() == 0) {
    out.basis = MatX::Identity(6, 6);
    out.rank = 0;
    return out;
  }
  // SVD of the 6×n system itself: the left singular vectors of zero singular value span the
  // null space of Sᵀ. Full U is 6×6 whatever n is.
  Eigen::JacobiSVD<MatX> svd(S, Eigen::ComputeFullU);
  out.singular_values = svd.singularValues();
  const double smax = out.singular_values.size() ? out.singular_values(0) : 0.0;
  STIFFX_CHECK(smax > 0, InputError, what << ": screw system is all zero");
  int rank = 0;
  for (Eigen::Index i = 0; i < out.singular_values.size(); ++i) {
    const double s = out.singular_values(i) / smax;
    if (s > 1e3 * rel_tol) {
      ++rank;
    } else {
      STIFFX_CHECK(s <= rel_tol, SolverError,
                   what << ": ambiguous rank, singular value " << i << " is " << s
                        << " of the largest (near-singular screw system)");
    }
  }
  out.rank = rank;
  out.basis = svd.matrixU().rightCols(6 - rank);
  return out;
}
}  // namespace

ReciprocalBasis reciprocal_wrenches(const MatX& twists, double rel_tol) {
  return null_space_of_transpose(twists, rel_tol, "reciprocal_wrenches");
}

ReciprocalBasis reciprocal_twists(const MatX& wrenches, double rel_tol) {
  return null_space_of_transpose(wrenches, rel_tol, "reciprocal_twists");
}

}  // namespace stiffx::analytic
