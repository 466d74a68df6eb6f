#include "core/spatial.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "core/errors.hpp"

namespace stiffx {
namespace {

Mat6 random_spd(unsigned seed) {
  std::srand(seed);
  const Mat6 A = Mat6::Random();
  return A * A.transpose() + 6 * Mat6::Identity();
}

TEST(Spatial, SkewMatrixEqualsCrossProduct) {
  const Vec3 a(1.0, -2.0, 3.5), b(0.3, 0.7, -1.1);
  EXPECT_LT((skew(a) * b - a.cross(b)).norm(), 1e-15);
}

TEST(Spatial, StiffnessAtPointConservesPowerForEveryTwist) {
  // Independent reference: the rigid-body velocity field. A twist at B moves point A with
  // v_A = v_B + ω × (A − B); the wrench at B is the wrench at A transported; power is invariant.
  const Mat6 K_A = random_spd(3);
  const Vec3 A(0.1, 0.2, 0.3), B(-0.4, 1.0, 0.25);
  const Mat6 K_B = stiffness_at_point(K_A, A, B);
  for (int i = 0; i < 6; ++i) {
    const Twist t_B = Twist::Unit(i);
    Twist t_A = t_B;
    t_A.head<3>() += t_B.tail<3>().cross(A - B);
    const Wrench w_A = K_A * t_A;
    Wrench w_B = w_A;
    w_B.tail<3>() += (A - B).cross(w_A.head<3>());
    EXPECT_LT((K_B * t_B - w_B).norm(), 1e-12 * w_B.norm()) << "unit twist " << i;
  }
}

TEST(Spatial, ComplianceAtPointIsInverseOfStiffnessAtPoint) {
  const Mat6 K_A = random_spd(5);
  const Vec3 A(0.0, 0.0, 0.0), B(0.5, -0.3, 2.0);
  const Mat6 lhs = compliance_at_point(K_A.inverse(), A, B);
  const Mat6 rhs = stiffness_at_point(K_A, A, B).inverse();
  EXPECT_LT((lhs - rhs).norm(), 1e-12 * rhs.norm());
}

TEST(Spatial, StiffnessInFrameMatchesRotatedTwistAndWrench) {
  const Mat6 K = random_spd(7);
  const Mat3 R = rotation_about(Vec3(1, 2, 3), 0.7);
  const Mat6 K_F = stiffness_in_frame(K, R);
  // A twist given in F is rotate6(R) * t_F in base; the wrench comes back to F by rotate6(R)ᵀ.
  const Twist t_F = (Twist() << 1, -2, 0.5, 0.1, 0.2, -0.3).finished();
  const Wrench w_F = rotate6(R).transpose() * (K * (rotate6(R) * t_F));
  EXPECT_LT((K_F * t_F - w_F).norm(), 1e-12 * w_F.norm());
}

TEST(Spatial, AdjointComposesLikeTransforms) {
  const RigidTransform T1{rotation_about(Vec3(0, 0, 1), 0.3), Vec3(1, 2, 3)};
  const RigidTransform T2{rotation_about(Vec3(1, 1, 0), -0.8), Vec3(-0.5, 0.1, 0.9)};
  EXPECT_LT((adjoint(T1 * T2) - adjoint(T1) * adjoint(T2)).norm(), 1e-13);
  EXPECT_LT((adjoint(T1.inverse()) * adjoint(T1) - Mat6::Identity()).norm(), 1e-13);
}

TEST(Spatial, AdjointMovesPointVelocityConsistently) {
  // A twist at the child origin in child coordinates; check the velocity of the parent origin.
  const RigidTransform T{rotation_about(Vec3(0.2, 1, 0), 1.1), Vec3(0.3, -0.4, 0.8)};
  const Twist t_c = (Twist() << 0.1, 0.2, 0.3, -0.5, 0.4, 0.25).finished();
  const Twist t_p = adjoint(T) * t_c;
  const Vec3 w = T.R * t_c.tail<3>();
  const Vec3 v_child_origin = T.R * t_c.head<3>();
  const Vec3 v_parent_origin = v_child_origin + w.cross(Vec3::Zero() - T.p);
  EXPECT_LT((t_p.head<3>() - v_parent_origin).norm(), 1e-14);
  EXPECT_LT((t_p.tail<3>() - w).norm(), 1e-14);
}

TEST(Spatial, WrenchTransferIsDualOfTwistTransfer) {
  const Vec3 A(1, 0, 0), B(0, 2, -1);
  EXPECT_LT((wrench_transfer(A, B) - twist_transfer(B, A).transpose()).norm(), 1e-15);
}

TEST(Spatial, FrameFromZIsRightHandedOrthonormal) {
  const Mat3 R = frame_from_z(Vec3(0, 0, 5), Vec3(0, 0, 1));  // hint parallel to z
  EXPECT_LT((R.transpose() * R - Mat3::Identity()).norm(), 1e-14);
  EXPECT_NEAR(R.determinant(), 1.0, 1e-14);
  EXPECT_LT((R.col(2) - Vec3::UnitZ()).norm(), 1e-15);
}

TEST(Spatial, ZeroAxisIsRejected) {
  EXPECT_THROW(rotation_about(Vec3::Zero(), 1.0), Error);
}

}  // namespace
}  // namespace stiffx
