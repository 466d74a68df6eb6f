// Joint connectors: semantics of each joint type in a two-link structure against an independent
// dense Lagrange-multiplier solution built from closed-form cantilever compliances, and spring
// components in series (the beam FE model's acceptance tests).
#include <gtest/gtest.h>

#include "beam_closed_forms.hpp"
#include "core/errors.hpp"
#include "core/spatial.hpp"
#include "fem/element/connector_spring.hpp"
#include "fem/element/timoshenko_beam.hpp"
#include "fem/platform_stiffness.hpp"
#include "tests/fem/fem_test_support.hpp"

namespace stiffx::fem {
using test::kSteel;
namespace {

using testing::cantilever_tip_compliance;

/// Link A: cantilever clamped at (−L,0,0) ending at the joint (origin) on node a.
/// Link B: cantilever clamped at (0,0,L)… ending at the joint on node b (a different direction,
/// so every component loads at least one link). The joint joins a and b; the load acts on b.
struct TwoLink {
  Model model;
  int node_a = -1, node_b = -1;
  Vec3 root_a{-0.4, 0, 0}, root_b{0.1, 0.05, 0.3};
  Vec3 hint_a = Vec3::UnitY(), hint_b = Vec3::UnitX();
  Section sec_a = Section::circle(0.03, kSteel.nu);
  Section sec_b = Section::rectangle(0.02, 0.035, kSteel.nu);
};

TwoLink make_two_link(const Connector& joint_template, int n_el) {
  TwoLink t;
  Model& m = t.model;
  const int ra = m.add_node(t.root_a), rb = m.add_node(t.root_b);
  t.node_a = m.add_node(Vec3::Zero());
  t.node_b = m.add_node(Vec3::Zero());
  m.add_material(kSteel);
  m.add_section(t.sec_a);
  m.add_section(t.sec_b);
  m.add_beam_chain(ra, t.node_a, n_el, 0, 0, t.hint_a);
  m.add_beam_chain(rb, t.node_b, n_el, 0, 1, t.hint_b);
  m.add_clamp("ground A", ra);
  m.add_clamp("ground B", rb);
  Connector c = joint_template;
  c.node_a = t.node_a;
  c.node_b = t.node_b;
  m.add_connector(c);
  return t;
}

/// Reference: minimize ½aᵀK_A a + ½bᵀK_B b − Wᵀb subject to G(b − a) = 0 (the connector's rigid
/// rows), with springs D between a and b, solved densely with Lagrange multipliers. Returns the
/// wrench transmitted into link A (K_A a), base frame, about the joint.
Wrench reference_transmitted(const TwoLink& t, const Connector& c, const Wrench& W) {
  const Mat6 KA =
      cantilever_tip_compliance(kSteel, t.sec_a, t.root_a, Vec3::Zero(), t.hint_a).inverse();
  const Mat6 KB =
      cantilever_tip_compliance(kSteel, t.sec_b, t.root_b, Vec3::Zero(), t.hint_b).inverse();
  const Mat6 S = rotate6(c.R_base_joint).transpose();
  std::vector<int> rigid;
  Mat6 Ds = Mat6::Zero();
  for (int i = 0; i < 6; ++i) {
    if (c.components[i].kind == JointComponent::Kind::rigid) rigid.push_back(i);
    if (c.components[i].kind == JointComponent::Kind::spring) Ds(i, i) = c.components[i].stiffness;
  }
  const Mat6 Kj = S.transpose() * Ds * S;
  const int nr = static_cast<int>(rigid.size());
  MatX A = MatX::Zero(12 + nr, 12 + nr);
  A.block<6, 6>(0, 0) = KA + Kj;
  A.block<6, 6>(6, 6) = KB + Kj;
  A.block<6, 6>(0, 6) = -Kj;
  A.block<6, 6>(6, 0) = -Kj;
  // Constraint rows scaled to the stiffness magnitude so the KKT matrix is well balanced (an
  // unscaled 1 beside 1e8 entries makes pivots look rank-deficient).
  const double k_scale = KA.cwiseAbs().maxCoeff();
  for (int k = 0; k < nr; ++k) {
    const Eigen::RowVectorXd g = k_scale * S.row(rigid[k]);
    A.block(12 + k, 0, 1, 6) = -g;
    A.block(12 + k, 6, 1, 6) = g;
    A.block(0, 12 + k, 6, 1) = -g.transpose();
    A.block(6, 12 + k, 6, 1) = g.transpose();
  }
  VecX rhs = VecX::Zero(12 + nr);
  rhs.segment<6>(6) = W;
  const VecX x = A.partialPivLu().solve(rhs);
  return KA * x.head<6>();
}

/// FE: solve with W on node b; the wrench transmitted into link A is the end force of link A's
/// last element at the joint (= K_A a in the reference), base frame.
Wrench fe_transmitted(const TwoLink& t, const Wrench& W, VecX* u_out = nullptr) {
  PlatformStiffnessData data;
  const DofMap dofs = build_dof_map(t.model);
  MatX f = MatX::Zero(dofs.n_dofs, 1);
  f.block<6, 1>(dofs.first_dof[t.node_b], 0) = W;
  const MatX u = compute_static_response(t.model, f, {}, data);
  if (u_out) *u_out = u.col(0);
  Wrench out = Wrench::Zero();
  for (const BeamElement& b : t.model.beams) {
    if (b.node_b != t.node_a) continue;
    Vec12 ue;
    ue << u.block<6, 1>(dofs.first_dof[b.node_a], 0), u.block<6, 1>(dofs.first_dof[b.node_b], 0);
    const BeamSectionForces sf = compute_beam_section_forces(t.model, b, ue);
    const Mat3 R =
        beam_local_axes(t.model.nodes[b.node_a].x, t.model.nodes[b.node_b].x, b.orientation);
    // at_b = force the node applies to the element: the joint pushes link A with it.
    out << R * sf.at_b.head<3>(), R * sf.at_b.tail<3>();
  }
  return out;
}

struct JointCase {
  const char* name;
  Connector joint;
};

std::vector<JointCase> joint_cases() {
  // Axes deliberately oblique to the links and the base axes, so the slave-dof choice by QR and
  // the joint frames are exercised.
  const Vec3 ax1 = Vec3(1, 2, 0.5).normalized(), ax2 = Vec3(-0.3, 0.4, 1).normalized();
  return {{"revolute", Connector::revolute("J", -1, -1, ax1)},
          {"universal", Connector::universal("J", -1, -1, ax1, ax2)},
          {"spherical", Connector::spherical("J", -1, -1)},
          {"prismatic", Connector::prismatic("J", -1, -1, ax1)},
          {"cylindrical", Connector::cylindrical("J", -1, -1, ax2)},
          {"planar", Connector::planar("J", -1, -1, ax2)},
          {"fixed", Connector::fixed("J", -1, -1)}};
}

class JointSemantics : public ::testing::TestWithParam<int> {};

TEST_P(JointSemantics, TransmitsExactlyTheRigidComponentsLikeTheLagrangeReference) {
  const JointCase jc = joint_cases()[GetParam()];
  const TwoLink t = make_two_link(jc.joint, 3);
  const Connector& c = t.model.connectors[0];
  const Mat6 S = rotate6(c.R_base_joint).transpose();
  for (int k = 0; k < 6; ++k) {
    // Unit-magnitude wrench mixing all components (force 1 kN, moment 100 N·m scale).
    Wrench W = Wrench::Zero();
    W(k) = k < 3 ? 1000.0 : 100.0;
    W += (Wrench() << 300, -200, 150, 20, 30, -10).finished();
    const double w_scale = 1000.0;
    VecX u;
    const Wrench fe = fe_transmitted(t, W, &u);
    const Wrench ref = reference_transmitted(t, c, W);
    // 1e-9 of the applied load: both solutions are exact to round-off (cond ~1e6-1e8).
    EXPECT_LT((fe - ref).norm(), 1e-9 * w_scale) << jc.name << " load " << k;
    // Free components transmit nothing (moments taken about the joint point).
    const Vec6 in_joint = S * fe;
    for (int i = 0; i < 6; ++i)
      if (c.components[i].kind == JointComponent::Kind::free) {
        EXPECT_LT(std::abs(in_joint(i)), 1e-9 * w_scale) << jc.name << " component " << i;
      }
    // Rigid components do not move relatively; the nodes coincide so this is u_b − u_a.
    const DofMap dofs = build_dof_map(t.model);
    const Vec6 rel =
        S * (u.segment<6>(dofs.first_dof[t.node_b]) - u.segment<6>(dofs.first_dof[t.node_a]));
    const double u_scale = u.cwiseAbs().maxCoeff();
    for (int i = 0; i < 6; ++i)
      if (c.components[i].kind == JointComponent::Kind::rigid) {
        EXPECT_LT(std::abs(rel(i)), 1e-12 * u_scale) << jc.name << " component " << i;
      }
  }
}

INSTANTIATE_TEST_SUITE_P(AllJointTypes, JointSemantics, ::testing::Range(0, 7),
                         [](const auto& info) {
                           return std::string(joint_cases()[info.param].name);
                         });

TEST(JointSemantics, RevoluteTransmitsNoMomentAboutItsAxisButEveryOtherComponent) {
  // The headline statement of the issue, checked directly on the transmitted wrench: a load along
  // each joint-frame component reaches link A through the joint unless that component is free.
  // How much of a rigid component link A takes depends on the two links' stiffness ratio, so
  // "transmitted" is checked as > 1e-4 of the load, five orders above the 1e-9 of a free one.
  const Vec3 axis = Vec3(0.2, 1, 0.4).normalized();
  const TwoLink t = make_two_link(Connector::revolute("R1", -1, -1, axis), 2);
  const Mat6 S = rotate6(t.model.connectors[0].R_base_joint).transpose();
  for (int i = 0; i < 6; ++i) {
    const Wrench W = S.transpose() * Vec6::Unit(i) * 1000.0;
    const Vec6 j = S * fe_transmitted(t, W);
    if (i == 5) {
      EXPECT_LT(std::abs(j(5)), 1e-9 * 1000);
    } else {
      EXPECT_GT(std::abs(j(i)), 1e-4 * 1000) << "component " << i;
    }
  }
}

TEST(JointSemantics, UniversalTransmitsOnlyTheMomentAboutTheNormalOfItsAxes) {
  const Vec3 a1 = Vec3(1, 0.2, 0).normalized(), a2 = Vec3(0, 1, 0.3).normalized();
  const TwoLink t = make_two_link(Connector::universal("U1", -1, -1, a1, a2), 2);
  const Wrench W = (Wrench() << 500, -400, 300, 60, -50, 40).finished();
  const Wrench fe = fe_transmitted(t, W);
  const Vec3 m = fe.tail<3>();
  EXPECT_LT(std::abs(m.dot(a1)), 1e-9 * 1000);
  EXPECT_LT(std::abs(m.dot(a2)), 1e-9 * 1000);
  EXPECT_GT(std::abs(m.dot(a1.cross(a2).normalized())), 1.0);
}

TEST(JointSemantics, SphericalTransmitsNoMomentAndPrismaticNoAxialForce) {
  const Wrench W = (Wrench() << 500, -400, 300, 60, -50, 40).finished();
  const TwoLink ts = make_two_link(Connector::spherical("S1", -1, -1), 2);
  EXPECT_LT(fe_transmitted(ts, W).tail<3>().norm(), 1e-9 * 1000);
  const Vec3 axis = Vec3(0.3, -0.2, 1).normalized();
  const TwoLink tp = make_two_link(Connector::prismatic("P1", -1, -1, axis), 2);
  EXPECT_LT(std::abs(fe_transmitted(tp, W).head<3>().dot(axis)), 1e-9 * 1000);
}

// Colinear two-link bar along x with a joint in the middle: the spring adds exactly in series.
struct Colinear {
  Model model;
  int tip = -1;
};
Colinear make_colinear(const Connector& joint, double La, double Lb, const Section& s) {
  Colinear c;
  Model& m = c.model;
  const int root = m.add_node(Vec3::Zero());
  const int ja = m.add_node(Vec3(La, 0, 0)), jb = m.add_node(Vec3(La, 0, 0));
  c.tip = m.add_node(Vec3(La + Lb, 0, 0));
  m.add_material(kSteel);
  m.add_section(s);
  m.add_beam_chain(root, ja, 2, 0, 0, Vec3::UnitY());
  m.add_beam_chain(jb, c.tip, 2, 0, 0, Vec3::UnitY());
  m.add_clamp("ground", root);
  Connector j = joint;
  j.node_a = ja;
  j.node_b = jb;
  m.add_connector(j);
  return c;
}

double tip_dof(const Colinear& c, int i, const Wrench& W) {
  PlatformStiffnessData data;
  const DofMap dofs = build_dof_map(c.model);
  MatX f = MatX::Zero(dofs.n_dofs, 1);
  f.block<6, 1>(dofs.first_dof[c.tip], 0) = W;
  return compute_static_response(c.model, f, {}, data)(dofs.first_dof[c.tip] + i, 0);
}

TEST(ConnectorSpring, ActuatedPrismaticAddsItsSpringInSeries) {
  const Section s = Section::circle(0.02, kSteel.nu);
  const double La = 0.3, Lb = 0.2, k = 2e7, P = 1e3;
  const Colinear c =
      make_colinear(Connector::actuated_prismatic("P", -1, -1, Vec3::UnitX(), k), La, Lb, s);
  const double expected = P * (La / (kSteel.E * s.A) + 1 / k + Lb / (kSteel.E * s.A));
  EXPECT_NEAR(tip_dof(c, 0, (Wrench() << P, 0, 0, 0, 0, 0).finished()), expected, 1e-10 * expected);
}

TEST(ConnectorSpring, ActuatedRevoluteAddsItsTorsionSpringInSeries) {
  const Section s = Section::rectangle(0.02, 0.03, kSteel.nu);
  const double La = 0.3, Lb = 0.2, k = 5e4, M = 50;
  const Colinear c =
      make_colinear(Connector::actuated_revolute("R", -1, -1, Vec3::UnitZ(), k), La, Lb, s);
  const double expected = M * ((La + Lb) / (kSteel.E * s.Iz) + 1 / k);
  EXPECT_NEAR(tip_dof(c, 5, (Wrench() << 0, 0, 0, 0, 0, M).finished()), expected, 1e-10 * expected);
}

TEST(ConnectorSpring, SpringStiffnessIsSymmetricWithRigidModes) {
  const Connector c = Connector::actuated_prismatic("P", 0, 1, Vec3(1, 1, 0), 1e6)
                          .with_component(4, JointComponent::spring(3e3));
  const Mat12 K = connector_spring_stiffness(c);
  EXPECT_EQ(relative_asymmetry(K), 0.0);
  Eigen::SelfAdjointEigenSolver<Mat12> es(K);
  int n_pos = 0;
  for (int i = 0; i < 12; ++i) n_pos += es.eigenvalues()(i) > 1e-9 * es.eigenvalues().maxCoeff();
  EXPECT_EQ(n_pos, 2);  // one per spring component
  // Energy of a unit relative displacement along the prismatic axis is k/2.
  Vec12 u = Vec12::Zero();
  u.segment<3>(6) = Vec3(1, 1, 0).normalized();
  EXPECT_NEAR(0.5 * u.dot(K * u), 0.5e6, 1e-6);
}

TEST(Connector, NonCoincidentNodesAreRejectedNamingTheJoint) {
  Model m;
  m.add_node(Vec3::Zero());
  m.add_node(Vec3(1e-3, 0, 0));
  m.add_connector(Connector::spherical("S7", 0, 1));
  try {
    validate_model(m);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("S7"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace stiffx::fem
