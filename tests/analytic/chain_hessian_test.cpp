// The general-limb route of the loaded stiffness (analytic/chain_hessian.hpp) against an exact
// model of the same chain written here: finite kinematics (product of exponentials), the joint
// coordinates found by Newton for each platform pose, the carried wrench from the joint forces.
#include "analytic/chain_hessian.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <string>
#include <vector>

#include "core/spatial.hpp"
#include "limb_builders.hpp"

namespace stiffx::analytic {
using test::joint;
namespace {

/// One coordinate of the test's chain at the reference configuration.
struct Coordinate {
  Vec3 point, axis;
  bool rotation = true;
  double k = 0;  // 0 passive
};

/// exp of coordinate c (moved by G) by q, as a rigid transform.
RigidTransform exp_of(const Coordinate& c, const RigidTransform& G, double q) {
  const Vec3 a = G.apply(c.point), n = G.R * c.axis.normalized();
  if (!c.rotation) return {Mat3::Identity(), q * n};
  const Mat3 R = rotation_about(n, q);
  return {R, a - R * a};
}

/// An exact serial chain: platform point P0 and frame R0 at q = 0; coordinates base first.
struct ExactChain {
  std::vector<Coordinate> coords;
  Vec3 P0;
  std::vector<double> q_rest;  // elastic rest positions (passive: unused)

  /// Transforms before each coordinate (E₁…E_{c−1}) and the total, at q.
  std::vector<RigidTransform> partial(const VecX& q) const {
    std::vector<RigidTransform> G(coords.size() + 1);
    for (std::size_t c = 0; c < coords.size(); ++c)
      G[c + 1] = G[c] * exp_of(coords[c], RigidTransform{}, q[static_cast<Eigen::Index>(c)]);
    return G;
  }
  /// Unit twists about the current platform point at q.
  Mat6 twists(const VecX& q) const {
    const std::vector<RigidTransform> G = partial(q);
    const Vec3 P = G.back().apply(P0);
    Mat6 J;
    for (std::size_t c = 0; c < coords.size(); ++c) {
      const Vec3 a = G[c].apply(coords[c].point), n = G[c].R * coords[c].axis.normalized();
      if (coords[c].rotation)
        J.col(static_cast<Eigen::Index>(c)) << (a - P).cross(n), n;
      else
        J.col(static_cast<Eigen::Index>(c)) << n, Vec3::Zero();
    }
    return J;
  }
  /// The wrench (about the moved P) that holds the platform at P0 + dp, exp([dθ]×):
  /// Newton on the finite kinematics, then Jᵀ w = τ with τ_c = k_c (q_c − q_rest,c).
  Wrench wrench(const Twist& dx) const {
    const Vec3 P_target = P0 + dx.head<3>();
    const double angle = dx.tail<3>().norm();
    const Mat3 R_target = angle > 0 ? rotation_about(dx.tail<3>(), angle) : Mat3::Identity();
    VecX q = VecX::Zero(6);
    for (int it = 0; it < 30; ++it) {
      const RigidTransform G = partial(q).back();
      const Eigen::AngleAxisd e(R_target * G.R.transpose());
      Twist r;
      r << P_target - G.apply(P0), e.angle() * e.axis();
      if (r.norm() < 1e-16) break;
      q += twists(q).lu().solve(r);
    }
    VecX tau(6);
    for (int c = 0; c < 6; ++c)
      tau[c] = coords[static_cast<std::size_t>(c)].k * (q[c] - q_rest[static_cast<std::size_t>(c)]);
    return twists(q).transpose().lu().solve(tau);
  }
};

TEST(ChainHessian, MatchesFiniteDifferencesOfTheMovedChain) {
  // A general limb: R (z) – U (x then y) – spring-loaded slide – S, loaded by a skew wrench.
  ElasticLimb l;
  l.name = "rus";
  l.length = 0.7;
  l.joints.push_back(joint("R", Vec3(0.4, 0, 0), Vec3(0.2, 0.1, 1), {5}));
  ElasticJoint u = joint("U", Vec3(0.45, 0.05, 0.2), Vec3(1, 0.3, 0.2), {3, 4});
  u.springs << 5e6, 4e6, 3e6, -1, -1, 2e3;
  l.joints.push_back(u);
  ElasticJoint p = joint("P", Vec3(0.42, 0.03, 0.4), Vec3(0.1, 0.2, 1), {});
  p.actuated_component = 2;
  p.actuator_stiffness = 2e7;
  l.joints.push_back(p);
  l.joints.push_back(joint("S", Vec3(0.3, 0.1, 0.65), Vec3(0, 0, 1), {3, 4, 5}));
  const Vec3 P(0.05, -0.02, 0.7);
  const Wrench w = (Wrench() << 120, -340, 900, 25, -60, 14).finished();
  const MatX H = chain_hessian(limb_chain(l, P).twists, w);
  const MatX H_fd = chain_hessian_fd(l, P, w, 1e-5);
  // Central differences at h = 1e-5: truncation |w| arm h² ~ 1e-7, round-off ε|w|/h ~ 1e-8,
  // against |H| ~ 1e3: 1e-9 relative is safe.
  const double err = (H_fd - H).norm() / H.norm();
  std::printf("[ measured ] chain Hessian vs FD: %.2e\n", err);
  EXPECT_LT(err, 1e-9);
}

TEST(ChainLoadedMode, TangentMatchesFiniteDifferencesOfTheExactChain) {
  // R (passive) – R (spring) – P (actuator) – S (passive): not a two-force leg (the spring
  // carries a moment), six coordinates, no idle motion.
  const Vec3 B(0.4, 0, 0), C(0.45, 0.05, 0.15), D(0.3, 0.1, 0.65), P(0.05, -0.02, 0.7);
  const Vec3 a0 = Vec3(0.1, 0.2, 1).normalized(), a1 = Vec3(1, 0.3, 0.2).normalized();
  const double k1 = 3e4, k2 = 2e7;
  ElasticLimb l;
  l.name = "rrps";
  l.length = 0.8;
  l.joints.push_back(joint("R0", B, a0));
  l.joints.back().free[5] = true;
  l.joints.push_back(joint("R1", C, a1));
  l.joints.back().springs[5] = k1;
  l.joints.push_back(joint("P", C, D - C));
  l.joints.back().actuated_component = 2;
  l.joints.back().actuator_stiffness = k2;
  l.joints.push_back(joint("S", D, Vec3(0, 0, 1)));
  for (int c = 3; c < 6; ++c) l.joints.back().free[static_cast<std::size_t>(c)] = true;
  // The carried wrench: forces through D that meet R0's axis (reciprocal to R0 and S).
  const Vec3 f = 800 * (B - D).normalized() + 300 * a0;
  Wrench w;
  w << f, (D - P).cross(f);

  ExactChain exact;
  exact.P0 = P;
  const Mat3 Fs = frame_from_z(Vec3(0, 0, 1));
  exact.coords = {{B, a0, true, 0},        {C, a1, true, k1},       {C, D - C, false, k2},
                  {D, Fs.col(0), true, 0}, {D, Fs.col(1), true, 0}, {D, Fs.col(2), true, 0}};
  const Mat6 J0 = exact.twists(VecX::Zero(6));
  const Vec6 tau0 = J0.transpose() * w;  // passive entries are 0 by construction
  for (int c = 0; c < 6; ++c)
    exact.q_rest.push_back(exact.coords[static_cast<std::size_t>(c)].k > 0
                               ? -tau0[c] / exact.coords[static_cast<std::size_t>(c)].k
                               : 0);
  EXPECT_LT((exact.wrench(Twist::Zero()) - w).norm(), 1e-9 * w.norm());

  // Fourth-order stencil. This chain's finite kinematics bend fast along x (measured: the
  // central-difference x column moves by 2.6% between h = 1e-5 and 1e-4, and Newton leaves the
  // branch at 1e-3), so h = 1e-6: truncation negligible, round-off ε k q / h ~ 1e-3 N/m against
  // |K_t − K| ~ 7e4 N/m.
  Mat6 K_fd;
  const double h = 1e-6;
  for (int c = 0; c < 6; ++c) {
    const Twist e = Twist::Unit(c) * h;
    K_fd.col(c) =
        (-exact.wrench(2 * e) + 8 * exact.wrench(e) - 8 * exact.wrench(-e) + exact.wrench(-2 * e)) /
        (12 * h);
  }
  const LimbChain ch = limb_chain(l, P);
  const Mat6 K0 = chain_tangent_stiffness(ch, Wrench::Zero(), l.name);
  const Mat6 Kt = chain_tangent_stiffness(ch, w, l.name);
  const Mat6 KG = limb_geometric_stiffness(l, P, w);
  const double err = (K_fd - Kt).norm() / (Kt - K0).norm();
  const double err_direct = (KG - (Kt - K0)).norm() / KG.norm();
  std::printf("[ measured ] exact chain: |FD - K_t| / |K_t - K| = %.2e; direct K_G %.2e\n", err,
              err_direct);
  EXPECT_LT(err, 1e-5);
  // K_t − K by subtraction loses the digits of |K| / |K_G| ~ 1e3: ~1e-13 · 1e3.
  EXPECT_LT(err_direct, 1e-9);
}

}  // namespace
}  // namespace stiffx::analytic
