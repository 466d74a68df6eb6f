// The loaded (tangent) stiffness (analytic/loaded_stiffness.hpp, chain_hessian.hpp,
// limb_loads.hpp) against an independent spring model with exact geometry, and its two routes
// against each other.
#include "analytic/loaded_stiffness.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "analytic/chain_hessian.hpp"
#include "analytic/elastic_limb.hpp"
#include "analytic/limb_loads.hpp"
#include "core/constants.hpp"
#include "core/errors.hpp"
#include "core/section.hpp"
#include "core/spatial.hpp"
#include "limb_builders.hpp"

namespace stiffx::analytic {
using test::joint;
namespace {

constexpr double kE = 210e9, kNu = 0.3, kG = kE / (2 * (1 + kNu));  // steel, as the case
constexpr double kActuator = 2e7;                                   // N/m, as the case

/// cases/stewart_6sps.yaml in metres: base points and platform points (platform frame).
const std::array<Vec3, 6> kBase = {
    Vec3(0.4829629, -0.1294095, 0),  Vec3(0.4829629, 0.1294095, 0),
    Vec3(-0.1294095, 0.4829629, 0),  Vec3(-0.3535534, 0.3535534, 0),
    Vec3(-0.3535534, -0.3535534, 0), Vec3(-0.1294095, -0.4829629, 0)};
const std::array<Vec3, 6> kPlatform = {
    Vec3(0.2121320, -0.2121320, 0),  Vec3(0.2121320, 0.2121320, 0),
    Vec3(0.0776457, 0.2897777, 0),   Vec3(-0.2897777, 0.0776457, 0),
    Vec3(-0.2897777, -0.0776457, 0), Vec3(0.0776457, -0.2897777, 0)};

/// A platform pose: p' = p + δp, R' = exp([δθ]×) R.
struct Pose {
  Vec3 p = Vec3(0, 0, 0.6);
  Mat3 R = Mat3::Identity();
  Pose moved(const Twist& dx) const {
    const double a = dx.tail<3>().norm();
    const Mat3 Q = a > 0 ? rotation_about(dx.tail<3>(), a) : Mat3::Identity();
    return {p + dx.head<3>(), Q * R};
  }
  Vec3 joint(int i) const { return p + R * kPlatform[static_cast<std::size_t>(i)]; }
};

Pose tilted_pose() {
  Pose x;
  x.p = Vec3(0.03, -0.02, 0.62);
  x.R =
      rotation_about(Vec3(0, 0, 1), 5 * kPi / 180) * rotation_about(Vec3(1, 0.5, 0), 8 * kPi / 180);
  return x;
}

/// An S-P-S leg B → A: actuator k along the leg; with `segments`, the case's steel cylinder
/// tube (d 50/40 mm, 400 mm) and rod (d 25 mm, the rest), shear included.
ElasticLimb sps_leg(const std::string& name, const Vec3& B, const Vec3& A, double k,
                    bool segments) {
  const Vec3 u = (A - B).normalized();
  ElasticLimb l = test::sps_leg(name, B, A, k);
  if (!segments) return l;
  const Mat3 F = frame_from_z(u);
  Mat3 S;
  S << u, F.col(0), F.col(1);
  const auto tube = [&](double d, double d_in, const Vec3& a, const Vec3& b) {
    const double A_ = kPi / 4 * (d * d - d_in * d_in);
    const double I = kPi / 64 * (std::pow(d, 4) - std::pow(d_in, 4));
    const double kappa =
        cowper_shear_factor(d_in > 0 ? SectionShape::tube : SectionShape::circle, kNu, d_in / d);
    l.segments.push_back({a, b, S, beam_section_compliance(kE, kG, A_, I, I, 2 * I, kappa)});
  };
  tube(0.050, 0.040, B, B + 0.4 * u);
  tube(0.025, 0, B + 0.4 * u, A);
  return l;
}

double actuator_k(int i) {
  return kActuator * (1 + 0.1 * i);
}

/// The Stewart platform at x; `as_case`: every actuator 2e7 N/m as in the case, otherwise spread
/// by 10% per leg (so that no symmetry hides an error).
ScrewModel stewart(const Pose& x, bool segments, bool as_case = false) {
  ScrewModel m;
  m.reference_point = x.p;
  for (int i = 0; i < 6; ++i)
    m.limbs.push_back(sps_leg("leg" + std::to_string(i + 1), kBase[static_cast<std::size_t>(i)],
                              x.joint(i), as_case ? kActuator : actuator_k(i), segments));
  return m;
}

/// The test's own model: six axial springs B_i–A_i(x) of stiffness k_i and free length L0_i;
/// w(x) = Σ k_i (L_i − L0_i) (u_i; (A_i − p) × u_i) is the wrench about p that holds the
/// platform at x, exactly (no linearisation).
struct SpringModel {
  Pose x0;
  std::array<double, 6> k{}, L0{};
  Wrench wrench(const Twist& dx) const {
    const Pose x = x0.moved(dx);
    Wrench w = Wrench::Zero();
    for (int i = 0; i < 6; ++i) {
      const Vec3 A = x.joint(i), d = A - kBase[static_cast<std::size_t>(i)];
      const double L = d.norm();
      const Vec3 u = d / L;
      const double t = k[static_cast<std::size_t>(i)] * (L - L0[static_cast<std::size_t>(i)]);
      w.head<3>() += t * u;
      w.tail<3>() += t * (A - x.p).cross(u);
    }
    return w;
  }
};

/// The spring model prestressed to the leg tensions t at x0.
SpringModel spring_model(const Pose& x0, const std::vector<double>& t) {
  SpringModel s;
  s.x0 = x0;
  for (int i = 0; i < 6; ++i) {
    const auto n = static_cast<std::size_t>(i);
    s.k[n] = actuator_k(i);
    s.L0[n] = (x0.joint(i) - kBase[n]).norm() - t[n] / s.k[n];
  }
  return s;
}

/// ∂g/∂δx by the fourth-order central stencil (truncation O(h⁴)).
Mat6 jacobian_fd(const std::function<Wrench(const Twist&)>& g, double h) {
  Mat6 J;
  for (int c = 0; c < 6; ++c) {
    const Twist e = Twist::Unit(c) * h;
    J.col(c) = (-g(2 * e) + 8 * g(e) - 8 * g(-e) + g(-2 * e)) / (12 * h);
  }
  return J;
}

Mat6 antisymmetric(const Mat6& A) {
  return 0.5 * (A - A.transpose());
}

Mat6 moment_term(const Vec3& m) {
  Mat6 S = Mat6::Zero();
  S.bottomRightCorner<3, 3>() = skew(m);
  return S;
}

double rel(const MatX& A, const MatX& B) {
  return (A - B).norm() / B.norm();
}

// h = 1e-4 m (rad): the stencil's truncation K h⁴/L⁴ ~ 1e-9 of K; round-off ε k L / h ~ 1e-5 N/m
// per entry against K_G entries of t/L ~ 1e3 N/m: both ~1e-8 of K_t − K.
constexpr double kH = 1e-4;

TEST(LoadedStiffness, PureForceMatchesFiniteDifferencesOfAnExactSpringModel) {
  const Pose x = tilted_pose();
  const Wrench w = (Wrench() << 300, -200, -1000, 0, 0, 0).finished();
  const LoadedStiffness ls = loaded_stiffness_two_force(stewart(x, false), w);
  const SpringModel springs = spring_model(x, ls.axial_forces);
  // The intensities hold the load: the spring model at x0 returns w (round-off of six terms).
  EXPECT_LT((springs.wrench(Twist::Zero()) - w).norm(), 1e-10 * w.norm());
  const Mat6 Kt_fd = jacobian_fd([&](const Twist& d) { return springs.wrench(d); }, kH);
  // Relative to the load-induced change K_t − K (‖K_G‖ ~ 1e-4 ‖K‖), not to K.
  const double err = rel(Kt_fd - ls.K, ls.K_G);
  std::printf("[ measured ] pure force: |FD - K - K_G| / |K_G| = %.2e\n", err);
  EXPECT_LT(err, 1e-6);
  // A pure force leaves the tangent symmetric (the string terms are; Σ arm terms' skew part
  // is −½[m]× with m = 0).
  EXPECT_LT(antisymmetric(ls.K_t).norm(), 1e-9 * ls.K_G.norm());
}

TEST(LoadedStiffness, AppliedMomentMakesTheTangentAntisymmetricByMinusHalfSkewM) {
  const Pose x = tilted_pose();
  const Vec3 m(60, -40, 90);
  const Wrench w = (Wrench() << 100, 50, -800, m.x(), m.y(), m.z()).finished();
  const LoadedStiffness ls = loaded_stiffness_two_force(stewart(x, false), w);
  // Analytic identity Σ t (r uᵀ − u rᵀ)/2 = −½[Σ t r × u]×: round-off of six products.
  const double err_analytic = (antisymmetric(ls.K_t) + 0.5 * moment_term(m)).norm() / m.norm();
  EXPECT_LT(err_analytic, 1e-9);
  const SpringModel springs = spring_model(x, ls.axial_forces);
  const Mat6 Kt_fd = jacobian_fd([&](const Twist& d) { return springs.wrench(d); }, kH);
  // The sign, established by finite differences of the exact model: −½[m]×, to FD error
  // (~1e-5 N·m per entry against |m| ~ 1e2 N·m).
  const double err_fd = (antisymmetric(Kt_fd) + 0.5 * moment_term(m)).norm() / m.norm();
  const double err = rel(Kt_fd - ls.K, ls.K_G);
  std::printf("[ measured ] moment: skew analytic %.2e, skew FD %.2e, |FD - K - K_G|/|K_G| %.2e\n",
              err_analytic, err_fd, err);
  EXPECT_LT(err_fd, 1e-6);
  EXPECT_LT(err, 1e-6);
}

TEST(LoadedStiffness, FollowerLoadAddsTheLoadsOwnTurningTerm) {
  const Pose x = tilted_pose();
  const Wrench w = (Wrench() << 100, 50, -800, 60, -40, 90).finished();
  const LoadedStiffness ls =
      loaded_stiffness_two_force(stewart(x, false), w, LoadFollowing::follower);
  const SpringModel springs = spring_model(x, ls.axial_forces);
  // The loaded system's tangent: the legs' wrench minus the load, which turns with R'.
  const auto net = [&](const Twist& d) {
    const Mat3 Q = x.moved(d).R * x.R.transpose();
    Wrench load;
    load << Q * w.head<3>(), Q * w.tail<3>();
    return Wrench(springs.wrench(d) - load);
  };
  const double err = rel(jacobian_fd(net, kH) - ls.K, ls.K_G + ls.K_load);
  std::printf("[ measured ] follower: |FD - K - K_G - K_load| / |K_G + K_load| = %.2e\n", err);
  EXPECT_LT(err, 1e-6);  // same FD error budget as the dead load
  // Its rotation block's skew part flips: −½[m]× of the legs plus [m]× of the load (round-off).
  const Mat6 skew_t = antisymmetric(ls.K_t) - antisymmetric(ls.K_load) + moment_term(w.tail<3>());
  EXPECT_LT((skew_t - 0.5 * moment_term(w.tail<3>())).norm() / w.tail<3>().norm(), 1e-9);
  EXPECT_LT((antisymmetric(ls.K_t).bottomRightCorner<3, 3>() - 0.5 * skew(w.tail<3>())).norm() /
                w.tail<3>().norm(),
            1e-9);
}

TEST(LoadedStiffness, ClosedFormEqualsTheChainHessianRouteOnTheStewartPlatform) {
  const Wrench w = (Wrench() << 300, -200, -1000, 60, -40, 90).finished();
  for (const Pose& x : {Pose{}, tilted_pose()}) {
    const ScrewModel model = stewart(x, true);
    const LoadedStiffness a = loaded_stiffness_two_force(model, w);
    const LoadedStiffness b = loaded_stiffness_general(model, w);
    // Two algorithms (closed form; bordered 13×13 chain systems by COD) on the same intensities:
    // round-off of a solve with entries spread over ~1e4, well below 1e-9 of K_t − K.
    const double err = rel(b.K_G, a.K_G);
    std::printf("[ measured ] z = %.2f: |K_G chain - K_G closed| / |K_G| = %.2e\n", x.p.z(), err);
    EXPECT_LT(err, 1e-9);
  }
}

TEST(LoadedStiffness, GeometricTermScalesLinearlyWithTheLoad) {
  const ScrewModel model = stewart(tilted_pose(), true);
  const Wrench w = (Wrench() << 300, -200, -1000, 60, -40, 90).finished();
  for (bool general : {false, true}) {
    const auto kg = [&](const Wrench& v) {
      return general ? loaded_stiffness_general(model, v).K_G
                     : loaded_stiffness_two_force(model, v).K_G;
    };
    const Mat6 K1 = kg(w), K3 = kg(3 * w);
    // Linear in the intensities, which are linear in w: round-off only (1e-12).
    const double err = rel(K3, 3 * K1);
    std::printf("[ measured ] %s route: |K_G(3w) - 3 K_G(w)| / |K_G(3w)| = %.2e\n",
                general ? "chain" : "closed-form", err);
    EXPECT_LT(err, 1e-12);
  }
}

TEST(LoadedStiffness, MechanismIsRefusedByName) {
  ScrewModel model = stewart(Pose{}, false);
  model.limbs.pop_back();  // five legs: the platform can move
  try {
    loaded_stiffness_two_force(model, Wrench::Unit(2));
    FAIL() << "a mechanism was accepted";
  } catch (const SingularStiffness& e) {
    EXPECT_NE(std::string(e.what()).find("mechanism"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("leg1.S"), std::string::npos) << e.what();
  }
}

TEST(LoadedStiffness, ClosedFormRefusesALimbThatIsNotATwoForceLeg) {
  ScrewModel model = stewart(Pose{}, false);
  // leg3's platform S keeps one rotation (an R joint ⟂ the leg): it transmits a second wrench.
  model.limbs[2].joints[2].free[4] = false;
  model.limbs[2].joints[2].free[5] = false;
  model.limbs[2].joints[2].springs << -1, -1, -1, -1, 1e4, 1e4;  // compliant, so K exists
  try {
    loaded_stiffness_two_force(model, Wrench::Unit(2));
    FAIL() << "a non-two-force limb was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'leg3' is not a two-force leg"), std::string::npos)
        << e.what();
  }
}

TEST(LoadedStiffness, StewartHomeUnderOneKilonewtonDown) {
  // The report's numbers: the case's legs (segments, shear), 1000 N down at P, home pose.
  const LoadedStiffness ls =
      loaded_stiffness_two_force(stewart(Pose{}, true, true), Wrench::Unit(2) * -1000);
  std::printf("[ measured ] diag K      :");
  for (int i = 0; i < 6; ++i) std::printf(" %.6e", ls.K(i, i));
  std::printf("\n[ measured ] diag K_t - K:");
  for (int i = 0; i < 6; ++i) std::printf(" %.6e", ls.K_G(i, i));
  std::printf("\n[ measured ] diag K_arm  :");
  for (int i = 0; i < 6; ++i) std::printf(" %.6e", ls.K_arm(i, i));
  std::printf("\n[ measured ] leg forces  :");
  for (double t : ls.axial_forces) std::printf(" %.4f", t);
  std::printf("\n[ measured ] rigid-arm share of (K_t - K)_θyθy = %.4f\n",
              ls.K_arm(4, 4) / ls.K_G(4, 4));
  // Compressed legs soften the platform: the translational string terms are t/L (I − uuᵀ) < 0.
  for (double t : ls.axial_forces) EXPECT_LT(t, 0);
  EXPECT_LT(ls.K_G(0, 0), 0);
  EXPECT_LT(ls.K_G(1, 1), 0);
}

}  // namespace
}  // namespace stiffx::analytic
