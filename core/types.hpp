#pragma once
/// \file
/// Shared vocabulary of stiffx: fixed-size Eigen types and the twist/wrench ordering.
///
/// Conventions (docs/architecture.md, "Conventions"):
///  - a twist is (translation; rotation) = [dx dy dz θx θy θz], metres and radians;
///  - a wrench is (force; moment) = [Fx Fy Fz Mx My Mz], newtons and newton-metres;
///  - a 6×6 stiffness K maps a small twist at a named point to the wrench, about the same point,
///    that holds it; names carry frame and point, e.g. `K_base_at_P`.
#include <Eigen/Dense>

namespace stiffx {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using VecX = Eigen::VectorXd;
using MatX = Eigen::MatrixXd;

/// A small twist (translation; rotation) [m, rad] at a reference point.
using Twist = Vec6;
/// A wrench (force; moment) [N, N·m] about a reference point.
using Wrench = Vec6;

}  // namespace stiffx
