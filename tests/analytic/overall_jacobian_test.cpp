#include "analytic/overall_jacobian.hpp"

#include <gtest/gtest.h>

#include "core/errors.hpp"

namespace stiffx::analytic {
namespace {

TEST(OverallJacobian, SingleAxialWrenchGivesSpringAlongItsLine) {
  // One force of stiffness k along x through (0, 1, 0): a twist rotating about z by θ moves the
  // line's points by −θ·1 along x, so the spring force is −kθ along x and its moment about the
  // origin is r × f = (0,1,0) × (−kθ, 0, 0) = (0, 0, kθ). Closed form for K(:, θz).
  OverallJacobian J;
  Wrench w = Wrench::Zero();
  w.head<3>() = Vec3::UnitX();
  w.tail<3>() = Vec3(0, 1, 0).cross(Vec3::UnitX());
  J.rows.push_back({w, 2.5e6, "spring", true});
  const Mat6 K = overall_stiffness(J);
  EXPECT_DOUBLE_EQ(K(0, 0), 2.5e6);
  EXPECT_DOUBLE_EQ(K(0, 5), -2.5e6);
  EXPECT_DOUBLE_EQ(K(5, 5), 2.5e6);
}

TEST(OverallJacobian, NonPositiveChainStiffnessIsRejected) {
  OverallJacobian J;
  J.rows.push_back({Wrench::Unit(0), 0.0, "broken", true});
  EXPECT_THROW(overall_stiffness(J), Error);
}

}  // namespace
}  // namespace stiffx::analytic
