// The platform's tangent stiffness under a dead wrench (fem/buckling.hpp) against finite
// differences of the exact holding wrench. Convention: K_t := ∂w/∂δx, w(x) the wrench at P
// (force, moment about P, base frame) that holds the platform at pose x, p' = p + δp,
// R' = exp([δθ]×) R.
//
// The mechanism: a rigid platform (reference node P + RBE2 to four joint points r_k) on four
// zero-length isotropic translational springs k to ground. Its exact holding wrench at any pose
// is w(p, R) = Σ_k (f_k, (R r_k) × f_k), f_k = k (p + R r_k − a_k), with the anchors a_k placed
// so that at the reference pose the springs carry the forces the FE's linear solve found: the FE
// geometry is then exactly the equilibrium, and the FE tangent (elastic + rigid-arm terms) must
// equal the exact derivative, symmetric and antisymmetric parts alike.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/spatial.hpp"
#include "fem/buckling.hpp"
#include "tests/fem/fem_test_support.hpp"

namespace stiffx::fem {
using test::sci;
namespace {

const std::array<Vec3, 4> kJoints{Vec3(0.3, 0.1, -0.05), Vec3(-0.2, 0.25, 0.1),
                                  Vec3(-0.1, -0.3, 0.0), Vec3(0.15, -0.1, 0.2)};
const double kSpring = 2e6;  // [N/m]

struct SpringPlatform {
  Model model;
  int reference = -1;
  std::array<int, 4> joints{};
};

SpringPlatform make_platform() {
  SpringPlatform s;
  s.reference = s.model.add_node(Vec3::Zero());
  RigidCoupling platform{"platform", s.reference, {}};
  for (int k = 0; k < 4; ++k) {
    const int g = s.model.add_node(kJoints[k]);
    s.model.add_clamp("ground" + std::to_string(k), g);
    s.joints[k] = s.model.add_node(kJoints[k]);
    Connector c = Connector::spherical("spring" + std::to_string(k), g, s.joints[k]);
    for (int i = 0; i < 3; ++i) c = c.with_component(i, JointComponent::spring(kSpring));
    s.model.add_connector(c);
    platform.nodes.push_back(s.joints[k]);
  }
  s.model.add_rigid_coupling(platform);
  return s;
}

/// Exact holding wrench at pose (p, exp([θ]×)) with anchors a.
Vec6 holding_wrench(const Vec3& p, const Vec3& th, const std::array<Vec3, 4>& a) {
  const double n = th.norm();
  const Mat3 R = n > 0 ? Eigen::AngleAxisd(n, th / n).toRotationMatrix() : Mat3::Identity();
  Vec6 w = Vec6::Zero();
  for (int k = 0; k < 4; ++k) {
    const Vec3 arm = R * kJoints[k];
    const Vec3 f = kSpring * (p + arm - a[k]);
    w.head<3>() += f;
    w.tail<3>() += arm.cross(f);
  }
  return w;
}

/// ∂w/∂δx at the identity pose by central differences, Richardson-extrapolated (O(h⁴)).
Mat6 fd_tangent(const std::array<Vec3, 4>& a) {
  const auto central = [&](double h) {
    Mat6 K;
    for (int j = 0; j < 6; ++j) {
      Vec6 dx = Vec6::Zero();
      dx(j) = h;
      K.col(j) = (holding_wrench(dx.head<3>(), dx.tail<3>(), a) -
                  holding_wrench(-dx.head<3>(), -dx.tail<3>(), a)) /
                 (2 * h);
    }
    return K;
  };
  return (4 * central(5e-4) - central(1e-3)) / 3;
}

struct Result {
  BucklingData fe;
  Mat6 fd;
  Vec3 m;
};

Result solve(const Wrench& w0) {
  const SpringPlatform s = make_platform();
  BucklingLoad load;
  load.reference_node = s.reference;
  load.reference_wrench = w0;
  BucklingOptions o;
  o.n_modes = 0;
  Result r;
  compute_buckling(s.model, load, o, r.fe);
  std::array<Vec3, 4> anchors;
  for (int k = 0; k < 4; ++k) {
    // The force the FE spring carries, k u_joint, placed as the exact spring's pre-stretch.
    const Vec3 u = r.fe.u.segment<3>(r.fe.statics.dofs.dof(s.joints[k], 0));
    anchors[k] = kJoints[k] - u;
  }
  r.fd = fd_tangent(anchors);
  r.m = holding_wrench(Vec3::Zero(), Vec3::Zero(), anchors).tail<3>();
  return r;
}

TEST(PlatformTangent, AntisymmetricPartUnderADeadMomentIsMinusHalfSkewM) {
  Wrench w0;
  w0 << 2e3, -1e3, 5e2, 3e3, -4e3, 2.5e3;  // turns the platform by ~1e-2 rad
  const Result r = solve(w0);
  // The exact springs hold w0 at the reference pose (the FE's linear solve is in equilibrium).
  EXPECT_LT((r.m - w0.tail<3>()).norm(), 1e-9 * w0.norm());
  const Mat3 A_fd = 0.5 * (r.fd - r.fd.transpose()).bottomRightCorner<3, 3>();
  const Mat3 expected = -0.5 * skew(w0.tail<3>());
  const double dev = (A_fd - expected).cwiseAbs().maxCoeff() / w0.tail<3>().norm();
  RecordProperty("fd_antisymmetric_dev", sci(dev));
  // Richardson-extrapolated differences of a smooth wrench: truncation ~1e-12 of ‖K‖, round-off
  // ε‖w‖/h; relative to |m| both stay below 1e-9.
  EXPECT_LT(dev, 1e-9);
  // …and the other sign is wrong by |m|:
  EXPECT_GT((A_fd + expected).cwiseAbs().maxCoeff(), 0.4 * w0.tail<3>().norm());
  // The translation and cross blocks are symmetric (p and R are independent coordinates).
  const Mat6 A = 0.5 * (r.fd - r.fd.transpose());
  EXPECT_LT(A.topRows<3>().cwiseAbs().maxCoeff(), 1e-9 * w0.tail<3>().norm());
  const Mat6 A_fe = 0.5 * (r.fe.K_t_platform - r.fe.K_t_platform.transpose());
  EXPECT_LT((A_fe - A).cwiseAbs().maxCoeff(), 1e-9 * w0.tail<3>().norm());
}

TEST(PlatformTangent, WholeTangentEqualsFiniteDifferencesOfTheExactHoldingWrench) {
  Wrench w0;
  w0 << 2e3, -1e3, 5e2, 3e3, -4e3, 2.5e3;
  const Result r = solve(w0);
  const double scale = r.fd.cwiseAbs().maxCoeff();
  const double dev = (r.fe.K_t_platform - r.fd).cwiseAbs().maxCoeff() / scale;
  const Mat6 load_part = r.fd - r.fe.K_platform;
  RecordProperty("deviation", sci(dev));
  RecordProperty("load_part_relative", sci(load_part.cwiseAbs().maxCoeff() / scale));
  // Zero-length springs and rigid arms: the FE tangent is exact, so only the differences' error
  // (~1e-12 of ‖K‖) and the condensation's round-off remain.
  EXPECT_LT(dev, 1e-9);
  // The load-induced part is resolved: it is far above that tolerance.
  EXPECT_GT(load_part.cwiseAbs().maxCoeff() / scale, 1e-4);
  // Without the rigid-arm terms the FE misses it: the elastic K alone is off by the load part.
  EXPECT_GT((r.fe.K_platform - r.fd).cwiseAbs().maxCoeff() / scale, 1e-4);
}

// A hexapod: six shear-rigid beam legs (one element each) between spherical joints, a rigid
// platform (RBE2). Each leg is a two-force member, so its exact counterpart is an axial spring
// k = EA/ℓ of the FE's length ℓ and pre-tension N (the FE's section force): the exact holding
// wrench is w = Σ (N s/ℓ, (R a) × N s/ℓ), s = p + R a − b, N = k(|s| − ℓ₀), ℓ₀ = ℓ − N/k. The FE
// tangent holds k n nᵀ + the leg's K_G (exactly (N/ℓ)(I − n nᵀ) across a leg with free end
// rotations) + the platform's rigid-arm terms − ½[m]×, which is that wrench's exact derivative.
struct Hexapod {
  Model model;
  int reference = -1;
  std::array<Vec3, 6> base, arm;  ///< base points; platform points − P
};

Hexapod make_hexapod() {
  Hexapod h;
  const Vec3 P(0, 0, 0.6);
  const int mat = h.model.add_material(Material::from_E_nu("steel", 210e9, 0.3, 7850));
  const Section c = Section::circle(0.02, 0.3);
  const int sec = h.model.add_section(Section::general(c.A, c.Iy, c.Iz, c.J, 0, 0));
  h.reference = h.model.add_node(P);
  RigidCoupling platform{"platform", h.reference, {}};
  for (int i = 0; i < 6; ++i) {
    const double tb = (i / 2) * 2.0944 + (i % 2 ? 0.25 : -0.25);
    const double tp = (i / 2) * 2.0944 + 1.0472 + (i % 2 ? -0.8 : 0.8);
    h.base[i] = Vec3(0.5 * std::cos(tb), 0.5 * std::sin(tb), 0);
    h.arm[i] = Vec3(0.3 * std::cos(tp), 0.3 * std::sin(tp), 0.02 * (i % 2 ? 1 : -1));
    const Vec3 top = P + h.arm[i];
    const std::string n = "leg" + std::to_string(i);
    const int g = h.model.add_node(h.base[i]), la = h.model.add_node(h.base[i]);
    const int lb = h.model.add_node(top), pj = h.model.add_node(top);
    h.model.add_clamp(n + ".ground", g);
    h.model.add_connector(Connector::spherical(n + ".base", g, la));
    h.model.add_beam(la, lb, mat, sec, (top - h.base[i]).cross(Vec3::UnitZ()), i);
    h.model.add_connector(Connector::spherical(n + ".top", lb, pj));
    platform.nodes.push_back(pj);
  }
  h.model.add_rigid_coupling(platform);
  return h;
}

Vec6 hexapod_wrench(const Hexapod& h, const Vec3& dp, const Vec3& th,
                    const std::array<double, 6>& N0) {
  const double n = th.norm();
  const Mat3 R = n > 0 ? Eigen::AngleAxisd(n, th / n).toRotationMatrix() : Mat3::Identity();
  const double EA = 210e9 * Section::circle(0.02, 0.3).A;
  Vec6 w = Vec6::Zero();
  for (int i = 0; i < 6; ++i) {
    const Vec3 P(0, 0, 0.6);
    const double l = (P + h.arm[i] - h.base[i]).norm(), k = EA / l, l0 = l - N0[i] / k;
    const Vec3 arm = R * h.arm[i], s = P + dp + arm - h.base[i];
    const Vec3 f = k * (s.norm() - l0) * s / s.norm();
    w.head<3>() += f;
    w.tail<3>() += arm.cross(f);
  }
  return w;
}

TEST(PlatformTangent, BeamLegHexapodTangentEqualsExactTrussHexapod) {
  const Hexapod h = make_hexapod();
  Wrench w0;
  w0 << 3e3, -2e3, -2e4, 1.5e3, 2e3, -1e3;  // leg strains ~1e-4
  BucklingLoad load;
  load.reference_node = h.reference;
  load.reference_wrench = w0;
  BucklingOptions o;
  o.n_modes = 1;
  BucklingData d, d_no_arms;
  compute_buckling(h.model, load, o, d);
  std::array<double, 6> N0;
  for (int i = 0; i < 6; ++i) N0[i] = d.section_forces[i].at_b(0);
  const auto central = [&](double step) {
    Mat6 K;
    for (int j = 0; j < 6; ++j) {
      Vec6 dx = Vec6::Zero();
      dx(j) = step;
      K.col(j) = (hexapod_wrench(h, dx.head<3>(), dx.tail<3>(), N0) -
                  hexapod_wrench(h, -dx.head<3>(), -dx.tail<3>(), N0)) /
                 (2 * step);
    }
    return K;
  };
  const Mat6 fd = (4 * central(5e-5) - central(1e-4)) / 3;
  EXPECT_LT((hexapod_wrench(h, Vec3::Zero(), Vec3::Zero(), N0) - w0).norm(), 1e-9 * w0.norm());
  const double scale = fd.cwiseAbs().maxCoeff();
  const double dev = (d.K_t_platform - fd).cwiseAbs().maxCoeff() / scale;
  const Mat6 load_part = d.K_t_platform - d.K_platform;
  const double load_rel = load_part.cwiseAbs().maxCoeff() / scale;
  RecordProperty("deviation", sci(dev));
  RecordProperty("load_part_relative", sci(load_rel));
  // Exact up to the differences' error (Richardson, ~1e-12 of ‖K‖) and round-off; the load part
  // (~1e-4 of ‖K‖) is thereby checked to ~1e-6 of itself.
  EXPECT_LT(dev, 1e-10);
  EXPECT_GT(load_rel, 1e-5);
  // The share of the platform's rigid arms in the load-induced θy diagonal (the rest is the
  // legs' K_G), recorded for the analytic side's comparison.
  o.rigid_offset_terms = false;
  compute_buckling(h.model, load, o, d_no_arms);
  const double share = 1 - (d_no_arms.K_t_platform - d.K_platform)(4, 4) / load_part(4, 4);
  RecordProperty("rigid_arm_share_theta_y", sci(share));
  RecordProperty("first_load_factor", sci(d.load_factors.at(0)));
  EXPECT_GT(share, 0.0);
}

}  // namespace
}  // namespace stiffx::fem
