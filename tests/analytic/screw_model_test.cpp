// The exact screw model (analytic/screw_model.hpp and its parts) against closed forms.
#include "analytic/screw_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "analytic/elastic_limb.hpp"
#include "analytic/limb_compliance.hpp"
#include "analytic/limb_eigen_rows.hpp"
#include "analytic/limb_wrench_basis.hpp"
#include "analytic/mechanism_diagnosis.hpp"
#include "analytic/screw.hpp"
#include "core/constants.hpp"
#include "core/errors.hpp"
#include "core/spatial.hpp"
#include "limb_builders.hpp"

namespace stiffx::analytic {
using test::joint;
namespace {

constexpr double kE = 2.06e11, kG = 7.9e10;  // steel [Pa]

ElasticJoint spherical(std::string name, const Vec3& point, const Vec3& axis) {
  return joint(std::move(name), point, axis, {3, 4, 5});
}

/// Relative Frobenius distance.
double rel(const MatX& A, const MatX& B) {
  return (A - B).norm() / B.norm();
}

/// An S-P-S leg from B to A with actuator stiffness k along the leg and (optionally) one elastic
/// segment of axial compliance c_axial per metre between the joints.
ElasticLimb sps_leg(const std::string& name, const Vec3& B, const Vec3& A, double k,
                    double c_axial = 0) {
  const Vec3 u = (A - B).normalized();
  ElasticLimb l;
  l.name = name;
  l.length = (A - B).norm();
  l.joints.push_back(spherical(name + ".S0", B, u));
  ElasticJoint p = joint(name + ".P", B, u, {});
  p.actuated_component = 2;  // tz: along the leg
  p.actuator_stiffness = k;
  l.joints.push_back(p);
  l.joints.push_back(spherical(name + ".S1", A, u));
  if (c_axial > 0) {
    ElasticSegment s;
    s.start = B;
    s.end = A;
    const Mat3 F = frame_from_z(u);
    s.section_frame << u, F.col(0), F.col(1);  // x = leg axis
    s.compliance << c_axial, 1e-9, 1e-9, 1e-3, 1e-3,
        1e-3;  // must not enter: the leg carries only its axial force
    l.segments.push_back(s);
  }
  return l;
}

TEST(ElasticLimb, BeamSectionComplianceIsTimoshenkoPerUnitLength) {
  const Vec6 c = beam_section_compliance(kE, kG, 2e-3, 3e-7, 5e-7, 6e-7, 0.9);
  EXPECT_DOUBLE_EQ(c[0], 1 / (kE * 2e-3));
  EXPECT_DOUBLE_EQ(c[1], 1 / (0.9 * kG * 2e-3));
  EXPECT_DOUBLE_EQ(c[2], c[1]);
  EXPECT_DOUBLE_EQ(c[3], 1 / (kG * 6e-7));
  EXPECT_DOUBLE_EQ(c[4], 1 / (kE * 3e-7));
  EXPECT_DOUBLE_EQ(c[5], 1 / (kE * 5e-7));
  EXPECT_EQ(beam_section_compliance(kE, kG, 2e-3, 3e-7, 5e-7, 6e-7, 0)[1], 0.0);  // shear-rigid
  EXPECT_THROW(beam_section_compliance(kE, kG, 0, 3e-7, 5e-7, 6e-7, 0), InputError);
}

TEST(ElasticLimb, ComponentTwistsAreFrameTranslationsAndRotationsAboutTheJointPoint) {
  const Vec3 X(0.3, -0.2, 0.5), ref(0.1, 0.4, 1.0), axis(1, 2, 2);
  const ElasticJoint j = joint("j", X, axis, {0, 5});
  const MatX T = passive_twists(j, ref);
  ASSERT_EQ(T.cols(), 2);
  EXPECT_LT((T.col(0) - translation_twist(j.frame.col(0))).norm(), 1e-15);
  EXPECT_LT((T.col(1) - twist_about_line(X, axis, 0, ref)).norm(), 1e-15);
  EXPECT_THROW(actuated_twist(j, ref), InputError);
}

TEST(LimbWrenchBasis, SpsLegTransmitsOnlyTheForceAlongItsLine) {
  const Vec3 B(0.6, 0, 0), A(0.3, 0.1, 1.2), ref(0, 0, 1.0);
  const LimbWrenchBasis b = compute_limb_wrench_basis(sps_leg("leg", B, A, 1e7), ref);
  EXPECT_EQ(b.passive_twists.cols(), 6);  // two spherical joints; one idle spin about the leg
  ASSERT_EQ(b.wrenches.cols(), 1);
  EXPECT_EQ(b.n_constraints, 0);
  const Wrench w = wrench_along_line(B, A - B, 0, ref);
  // An orthonormal basis of a 1-dimensional span is ±w/|w|; SVD round-off is ~1e-15.
  EXPECT_NEAR(std::abs(b.wrenches.col(0).dot(w)) / w.norm(), 1.0, 1e-14);
}

TEST(LimbStiffness, SpsLegStiffnessIsActuatorInSeriesWithLegAlongTheUnitForce) {
  // K = k_eff w wᵀ with w the unit force along the leg about the reference point and
  // 1/k_eff = 1/k + L/(EA): the only load of an S-P-S leg is its axial force.
  const Vec3 B(0.6, 0, 0), A(0.3, 0.1, 1.2), ref(0, 0, 1.0);
  const double k = 3e7, EA = kE * 7e-4, L = (A - B).norm();
  const ElasticLimb leg = sps_leg("leg", B, A, k, 1 / EA);
  const LimbWrenchBasis b = compute_limb_wrench_basis(leg, ref);
  const MatX M = limb_compliance(leg, b.wrenches, ref);
  OverallJacobian J;
  J.rows = limb_eigen_rows(leg, b, M);
  ASSERT_EQ(J.rows.size(), 1u);
  EXPECT_TRUE(J.rows[0].actuation);
  const Wrench w = wrench_along_line(B, A - B, 0, ref);
  const double k_eff = 1 / (1 / k + L / EA);
  const Mat6 K_ref = k_eff * w * w.transpose();
  // A handful of products and one 1×1 inverse: round-off is ~1e-15 of |K|.
  EXPECT_LT(rel(overall_stiffness(J), K_ref), 1e-13);
  EXPECT_NEAR(J.rows[0].stiffness, k_eff, 1e-13 * k_eff);
}

TEST(ScrewModel, StewartPlatformIsTheSumOfItsLegsAxialStiffnesses) {
  // Six S-P-S legs (rigid links): K = Σ kᵢ wᵢ wᵢᵀ exactly (Gosselin's Jᵀ k J).
  ScrewModel model;
  model.reference_point = Vec3(0.02, -0.01, 0.9);
  Mat6 K_ref = Mat6::Zero();
  for (int i = 0; i < 6; ++i) {
    const double a = 2 * kPi * (i / 2) / 3 + (i % 2 ? 0.3 : -0.3);
    const double b = 2 * kPi * ((i + 1) % 6 / 2) / 3 + (i % 2 ? -0.5 : 0.5) + kPi / 3;
    const Vec3 B(0.5 * std::cos(a), 0.5 * std::sin(a), 0);
    const Vec3 A(0.3 * std::cos(b), 0.3 * std::sin(b), 0.9);
    const double k = 1e7 * (1 + 0.1 * i);
    model.limbs.push_back(sps_leg("leg" + std::to_string(i), B, A, k));
    const Wrench w = wrench_along_line(B, A - B, 0, model.reference_point);
    K_ref += k * w * w.transpose();
  }
  const ScrewModelData d = compute_screw_model(model);
  ASSERT_EQ(d.jacobian.rows.size(), 6u);
  // Sums of six rank-one products of unit screws: round-off ~1e-15 of |K|.
  EXPECT_LT(rel(d.K, K_ref), 1e-13);
}

/// Tip compliance of a cantilever clamped at its base, in its section frame (x = axis) about the
/// tip: Euler–Bernoulli bending plus Timoshenko shear, axial and torsion.
Mat6 cantilever_tip_compliance(double L, double E, double G, double A, double Iy, double Iz,
                               double J, double kappa) {
  Mat6 C = Mat6::Zero();
  C(0, 0) = L / (E * A);
  C(1, 1) = L * L * L / (3 * E * Iz) + L / (kappa * G * A);
  C(2, 2) = L * L * L / (3 * E * Iy) + L / (kappa * G * A);
  C(3, 3) = L / (G * J);
  C(4, 4) = L / (E * Iy);
  C(5, 5) = L / (E * Iz);
  C(1, 5) = C(5, 1) = L * L / (2 * E * Iz);   // F_y turns the tip about +z
  C(2, 4) = C(4, 2) = -L * L / (2 * E * Iy);  // F_z turns the tip about −y
  return C;
}

TEST(ScrewModel, ClampedCantileverLimbIsTheInverseOfTheTimoshenkoTipCompliance) {
  // One limb of fixed joints and one rectangular-ish segment (Iy ≠ Iz) along a skew axis: every
  // wrench is transmitted (W = I), and K = C⁻¹ with C the closed-form tip compliance rotated to
  // the base frame.
  const double L = 0.8, A = 1.2e-3, Iy = 1.0e-7, Iz = 4.0e-7, J = 2.5e-7, kappa = 0.85;
  const Vec3 base(0.1, 0.2, -0.3), axis = Vec3(1, -2, 3).normalized(), tip = base + L * axis;
  const Mat3 F = frame_from_z(axis);
  Mat3 S;  // section frame: x = axis, y, z = section axes
  S << axis, F.col(0), F.col(1);
  ElasticLimb l;
  l.name = "cantilever";
  l.length = L;
  l.joints.push_back(joint("clamp", base, axis, {}));
  l.joints.push_back(joint("tip", tip, axis, {}));
  ElasticSegment seg;
  seg.start = base;
  seg.end = tip;
  seg.section_frame = S;
  seg.compliance = beam_section_compliance(kE, kG, A, Iy, Iz, J, kappa);
  l.segments.push_back(seg);

  ScrewModel model;
  model.reference_point = tip;
  model.limbs.push_back(l);
  const ScrewModelData d = compute_screw_model(model);
  ASSERT_EQ(d.limbs[0].wrenches.cols(), 6);
  EXPECT_EQ(d.limbs[0].n_constraints, 6);

  const Mat6 R = rotate6(S);
  const Mat6 C_ref = R * cantilever_tip_compliance(L, kE, kG, A, Iy, Iz, J, kappa) * R.transpose();
  // On W (an orthonormal basis of R⁶) the limb compliance M = Wᵀ C W is C itself: three Simpson
  // terms of products of O(1) rotations and arms, round-off ~1e-16 of |C|.
  const MatX& W = d.limbs[0].wrenches;
  const MatX M = limb_compliance(l, W, tip);
  EXPECT_LT(rel(W * M * W.transpose(), C_ref), 1e-14);
  // K = C⁻¹ amplifies that by cond(C) ≈ 1.4e4 (N/m against N·m/rad entries): ~3e-12 at most.
  EXPECT_LT(rel(d.K, C_ref.inverse()), 1e-11);
}

TEST(LimbCompliance, JointSpringsActInTheJointFrameAtTheJointPoint) {
  // A single joint with six finite springs (no free component, no segment): the platform
  // compliance about P is the spring compliance carried from the joint point X to P,
  // C_P = S R6 diag(1/k) R6ᵀ Sᵀ with S = twist_transfer(X, P).
  const Vec3 X(0.2, -0.1, 0.4), P(0.0, 0.3, 1.0);
  ElasticJoint j = joint("bush", X, Vec3(0, 1, 1), {});
  j.springs << 1e8, 2e8, 3e8, 4e4, 5e4, 6e4;
  ElasticLimb l;
  l.name = "bushing";
  l.length = 1;
  l.joints.push_back(j);
  const MatX W = MatX::Identity(6, 6);
  const MatX M = limb_compliance(l, W, P);
  const Mat6 R = rotate6(j.frame), S = twist_transfer(X, P);
  const Vec6 c = j.springs.cwiseInverse();
  const Mat6 C_ref = S * R * c.asDiagonal() * R.transpose() * S.transpose();
  EXPECT_LT(rel(M, C_ref), 1e-13);  // products of O(1) rotations and arms: round-off
}

TEST(LimbWrenchBasis, NearDegeneratePassiveTwistsThrowSolverErrorFromTheRankGuard) {
  // Two revolute joints at one point whose axes differ by 1e-8 rad: their twist system's rank
  // is neither clearly 1 nor 2, so the limb's wrench system is undefined.
  ElasticLimb l;
  l.name = "near-singular";
  l.length = 1;
  l.joints.push_back(joint("R1", Vec3::Zero(), Vec3::UnitZ(), {5}));
  l.joints.push_back(joint("R2", Vec3::Zero(), Vec3(1e-8, 0, 1), {5}));
  EXPECT_THROW(compute_limb_wrench_basis(l, Vec3(0, 0, 1)), SolverError);
  try {
    compute_limb_wrench_basis(l, Vec3(0, 0, 1));
  } catch (const SolverError& e) {
    EXPECT_NE(std::string(e.what()).find("near-singular"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("ambiguous rank"), std::string::npos) << e.what();
  }
  ScrewModel model;
  model.limbs.push_back(l);
  EXPECT_THROW(compute_screw_model(model), SolverError);
}

TEST(MechanismDiagnosis, NamesTheFreeTwistAndOnlyTheJointsThatMove) {
  // Limb "arm": a slide along z and a hinge about z through the origin; limb "link": an S–S rod
  // parallel to z through (1, 0, ·). The rod's force has no moment about the hinge axis, so the
  // platform turns freely about z: the hinge and both balls move, the slide does not (the rod
  // stops any z translation).
  ElasticLimb arm;
  arm.name = "arm";
  arm.length = 1;
  arm.joints.push_back(joint("slide", Vec3::Zero(), Vec3::UnitZ(), {2}));
  arm.joints.push_back(joint("hinge", Vec3::Zero(), Vec3::UnitZ(), {5}));
  ElasticSegment s;
  s.start = Vec3::Zero();
  s.end = Vec3(0, 0, 0.5);
  s.compliance = beam_section_compliance(kE, kG, 1e-3, 1e-7, 1e-7, 2e-7, 0);
  s.section_frame << 0, 1, 0, 0, 0, 1, 1, 0, 0;  // x = z axis
  arm.segments.push_back(s);
  ElasticLimb link;
  link.name = "link";
  link.length = 1;
  link.joints.push_back(spherical("ball1", Vec3(1, 0, -1), Vec3::UnitZ()));
  link.joints.push_back(spherical("ball2", Vec3(1, 0, 0), Vec3::UnitZ()));
  s.start = Vec3(1, 0, -1);
  s.end = Vec3(1, 0, 0);
  link.segments.push_back(s);

  ScrewModel model;
  model.limbs = {arm, link};
  try {
    compute_screw_model(model);
    FAIL() << "a mechanism must throw";
  } catch (const SingularStiffness& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind("mechanism: the platform can move along the twist (v; ω) = (", 0), 0u) << m;
    EXPECT_NE(m.find("joints that move: 'hinge' 'ball1' 'ball2'"), std::string::npos) << m;
    EXPECT_EQ(m.find("'slide'"), std::string::npos) << m;
  }
  // The free twist is the rotation about z through the reference point (the origin).
  std::vector<LimbWrenchBasis> bases;
  for (const auto& l : model.limbs) bases.push_back(compute_limb_wrench_basis(l, Vec3::Zero()));
  Twist t = Twist::Zero();
  t[5] = 1;
  for (const auto& b : bases)
    EXPECT_LT((b.wrenches.transpose() * t).norm(), 1e-14);  // reciprocal to every wrench
  EXPECT_THROW(check_not_mechanism(model.limbs, bases), SingularStiffness);
}

}  // namespace
}  // namespace stiffx::analytic
