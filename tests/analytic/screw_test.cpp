#include "analytic/screw.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "analytic/overall_jacobian.hpp"
#include "core/errors.hpp"

namespace stiffx::analytic {
namespace {

// Round-off tolerance for 6-vectors of order 1 built from a handful of products.
constexpr double kTol = 1e-12;

TEST(Screw, DeltaSwapsHalvesAndIsAnInvolution) {
  Vec6 s;
  s << 1, 2, 3, 4, 5, 6;
  Vec6 e;
  e << 4, 5, 6, 1, 2, 3;
  EXPECT_TRUE(ray_to_axis(s).isApprox(e));
  EXPECT_TRUE((delta_exchange() * delta_exchange()).isIdentity());
  EXPECT_TRUE((delta_exchange() * s).isApprox(axis_to_ray(s)));
}

TEST(Screw, TwistAndWrenchOnTheSameLineAreDeltaImagesOfEachOther) {
  const Vec3 p(0.3, -0.2, 1.1), d(1, 2, -0.5);
  const Twist t = twist_about_line(p, d, 0.07);
  const Wrench w = wrench_along_line(p, d, 0.07);
  EXPECT_LT((ray_to_axis(w) - t).norm(), kTol);
}

TEST(Screw, ForceThroughRevoluteAxisIsReciprocalToIt) {
  // A line through a point of the axis (intersecting) and a line parallel to it both do no work
  // on the rotation; an offset skew line does work equal to |f|·distance (moment arm).
  const Vec3 p(0.1, 0.2, 0.3);
  const Twist r = twist_about_line(p, Vec3::UnitZ());
  EXPECT_NEAR(reciprocal(r, wrench_along_line(p + Vec3(0, 0, 2), Vec3(1, 1, 0))), 0, kTol);
  EXPECT_NEAR(reciprocal(r, wrench_along_line(p + Vec3(5, 0, 0), Vec3::UnitZ())), 0, kTol);
  // Force along y through p + (0.5, 0, 0): moment about the axis = 0.5 · 1 (right hand, +z).
  EXPECT_NEAR(reciprocal(r, wrench_along_line(p + Vec3(0.5, 0, 0), Vec3::UnitY())), 0.5, kTol);
  // Ray form: the same numbers with both screws as wrenches.
  EXPECT_NEAR(reciprocal_ray(axis_to_ray(r), wrench_along_line(p + Vec3(0.5, 0, 0), Vec3::UnitY())),
              0.5, kTol);
}

TEST(Screw, ScrewOfTwistRecoversLinePointAndPitch) {
  const Vec3 p(0.4, -1.0, 0.25), d = Vec3(0.3, -0.4, 1.2).normalized();
  const Vec3 ref(1, 2, 3);
  const Twist t = 2.5 * twist_about_line(p, d, -0.12, ref);
  const Screw s = screw_of_twist(t, ref);
  EXPECT_NEAR(s.pitch, -0.12, kTol);
  EXPECT_NEAR(s.magnitude, 2.5, kTol);
  EXPECT_LT((s.direction - d).norm(), kTol);
  // s.point lies on the line and is the foot of the perpendicular from ref.
  EXPECT_LT((s.point - p).cross(d).norm(), 1e-11);
  EXPECT_NEAR((s.point - ref).dot(d), 0, 1e-11);
  const Screw c = screw_of_wrench(couple(Vec3(0, 3, 0)));
  EXPECT_TRUE(c.infinite_pitch());
  EXPECT_THROW(screw_of_twist(Twist::Zero()), Error);
}

TEST(Screw, PointTransfersPreservePower) {
  const Vec3 A(0.1, 0.5, -0.3), B(-0.7, 0.2, 1.4);
  Twist t;
  t << 0.1, -0.2, 0.3, 0.5, 0.7, -1.1;
  Wrench w;
  w << 3, -1, 2, 0.4, -0.6, 0.8;
  EXPECT_NEAR(reciprocal(twist_at_point(t, A, B), wrench_at_point(w, A, B)), reciprocal(t, w),
              kTol);
  // Direct: a force through B has zero moment about B.
  const Wrench f = wrench_along_line(B, Vec3(1, -2, 0.5), 0, A);
  EXPECT_LT(wrench_at_point(f, A, B).tail<3>().norm(), kTol);
}

/// Three line springs given geometrically in the moving frame {m}; returns their K in the frame
/// whose placement in {m} is T_m_frame, computed directly from the springs' lines in that frame.
Mat6 springs_K_in(const RigidTransform& T_m_frame) {
  struct Spring {
    Vec3 point_m, dir_m;
    double pitch, k;
  };
  const Spring springs[] = {
      {{0.2, 0.0, 0.1}, {0, 0, 1}, 0.0, 3e7},       {{-0.1, 0.3, 0.0}, {1, 1, 0}, 0.02, 1e6},
      {{0.0, -0.2, 0.4}, {0.3, -1, 0.2}, 0.0, 5e5}, {{0.5, 0.5, 0.5}, {0, 1, 0}, 0.0, 2e6},
      {{0.0, 0.0, -0.3}, {1, 0, 0}, 0.0, 8e5},      {{0.1, -0.4, 0.2}, {0, 1, 1}, -0.05, 4e6}};
  const RigidTransform T_frame_m = T_m_frame.inverse();
  OverallJacobian J;
  for (const Spring& s : springs) {
    // Express the line (point and direction) directly in the target frame.
    const Vec3 p = T_frame_m.apply(s.point_m);
    const Vec3 d = T_frame_m.R * s.dir_m;
    J.rows.push_back({wrench_along_line(p, d, s.pitch), s.k, "spring", false});
  }
  return overall_stiffness(J);
}

TEST(Screw, StiffnessFrameTransformMatchesDirectComputationInOtherFrame) {
  // Moving frame {m} placed in the base frame {B} by a general rotation and offset (as the
  // platform frame of a PKM); K is built once from lines written in {m}, once from the same lines
  // written in {B}; the transform must map one onto the other.
  RigidTransform T_B_m;
  T_B_m.R = rotation_about(Vec3(0.3, -0.5, 0.8), 0.7);
  T_B_m.p = Vec3(0.05, 0.319, 1.654);
  const Mat6 K_m = springs_K_in(RigidTransform{});
  const Mat6 K_B = springs_K_in(T_B_m.inverse());  // frame {B} placed in {m}
  // stiffness_to_frame(K_old, T_old_new): old = {m}, new = {B}, T_m_B = T_B_m⁻¹.
  const Mat6 K_B_from_m = stiffness_to_frame(K_m, T_B_m.inverse());
  const Mat6 K_m_from_B = stiffness_to_frame(K_B, T_B_m);
  // Relative to max |K| ≈ 3e7; the sums have ~6 terms of round-off each.
  EXPECT_LT((K_B_from_m - K_B).cwiseAbs().maxCoeff(), 1e-12 * K_B.cwiseAbs().maxCoeff());
  EXPECT_LT((K_m_from_B - K_m).cwiseAbs().maxCoeff(), 1e-12 * K_m.cwiseAbs().maxCoeff());
  // Compliance goes the same way (inverse of the transformed K).
  const Mat6 C_B = compliance_to_frame(K_m.inverse(), T_B_m.inverse());
  EXPECT_LT((C_B * K_B - Mat6::Identity()).cwiseAbs().maxCoeff(), 1e-8);
  // Same-frame point change agrees with core's stiffness_at_point (Gu 2020 §6 T matrix).
  RigidTransform shift;
  shift.p = Vec3(0.2, -0.1, 0.3);
  EXPECT_LT((stiffness_to_frame(K_B, shift) - stiffness_at_point(K_B, Vec3::Zero(), shift.p))
                .cwiseAbs()
                .maxCoeff(),
            1e-12 * K_B.cwiseAbs().maxCoeff());
}

TEST(Screw, TwistAndWrenchFrameChangesPreservePower) {
  RigidTransform T;
  T.R = rotation_about(Vec3(1, 2, 3), -0.4);
  T.p = Vec3(0.3, 0.1, -0.2);
  Twist t;
  t << 0.1, -0.2, 0.3, 0.5, 0.7, -1.1;
  Wrench w;
  w << 3, -1, 2, 0.4, -0.6, 0.8;
  EXPECT_NEAR(reciprocal(twist_to_frame(t, T), wrench_to_frame(w, T)), reciprocal(t, w), kTol);
}

TEST(Screw, ReciprocalWrenchesOfSphericalJointAreForcesThroughItsCentre) {
  const Vec3 c(0.3, -0.2, 0.9);
  MatX S(6, 3);
  for (int i = 0; i < 3; ++i) S.col(i) = twist_about_line(c, Vec3::Unit(i));
  const ReciprocalBasis rb = reciprocal_wrenches(S);
  ASSERT_EQ(rb.rank, 3);
  ASSERT_EQ(rb.basis.cols(), 3);
  for (int j = 0; j < 3; ++j) {
    const Wrench w = rb.basis.col(j);
    EXPECT_LT((S.transpose() * w).norm(), 1e-12);
    const Screw s = screw_of_wrench(w);
    EXPECT_NEAR(s.pitch, 0, 1e-12);  // a pure force ...
    // ... whose moment about the centre vanishes, i.e. its line passes through c.
    EXPECT_LT(wrench_at_point(w, Vec3::Zero(), c).tail<3>().norm(), 1e-12);
  }
}

TEST(Screw, AmbiguousRankIsReported) {
  // Two revolute axes parallel to within 1e-8 rad: the rank is neither clearly 1 nor 2.
  MatX S(6, 2);
  S.col(0) = twist_about_line(Vec3::Zero(), Vec3::UnitZ());
  S.col(1) = twist_about_line(Vec3::Zero(), Vec3(1e-8, 0, 1));
  EXPECT_THROW(reciprocal_wrenches(S), SolverError);
  EXPECT_EQ(reciprocal_wrenches(MatX(6, 0)).basis.cols(), 6);
}

}  // namespace
}  // namespace stiffx::analytic
