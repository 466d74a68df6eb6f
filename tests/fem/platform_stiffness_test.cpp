// Platform stiffness: rigid couplings, change of reference point, wrench vs twist path, the
// Gough–Stewart closed form with its idle modes, mechanisms, the portal frame, pose sweeps
// (the beam FE model's acceptance tests).
#include "fem/platform_stiffness.hpp"

#include <gtest/gtest.h>

#include "beam_closed_forms.hpp"
#include "core/errors.hpp"
#include "core/spatial.hpp"
#include "fem/apps/example_models.hpp"
#include "fem_test_support.hpp"

namespace stiffx::fem {
using test::kSteel;
namespace {

using testing::cantilever_tip_compliance;

double rel_diff(const Mat6& a, const Mat6& b) {
  return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}

/// Three parallel cantilevers along +z, tips tied by a rigid platform (RBE2) whose reference node
/// sits at `ref` (not necessarily at a tip), plus two free 3-DOF and 6-DOF "marker" nodes.
struct RigidTable {
  Model model;
  int ref = -1;
  std::vector<int> markers;
  std::vector<Vec3> roots, tips;
  Section sec = Section::rectangle(0.02, 0.03, kSteel.nu);
  Vec3 hint = Vec3(1, 0.3, 0);
};

RigidTable make_table(const Vec3& ref_point) {
  RigidTable t;
  Model& m = t.model;
  m.add_material(kSteel);
  m.add_section(t.sec);
  RigidCoupling rc{"table top", -1, {}};
  t.ref = m.add_node(ref_point);
  rc.reference_node = t.ref;
  const double L = 0.4;
  for (const Vec3& xy : {Vec3(0, 0, 0), Vec3(0.3, 0.05, 0), Vec3(0.1, 0.25, 0)}) {
    const int r = m.add_node(xy), tip = m.add_node(xy + Vec3(0, 0, L));
    t.roots.push_back(xy);
    t.tips.push_back(xy + Vec3(0, 0, L));
    m.add_beam_chain(r, tip, 4, 0, 0, t.hint);
    m.add_clamp("root", r);
    rc.nodes.push_back(tip);
  }
  t.markers = {m.add_node(Vec3(0.5, -0.2, 0.7), 3), m.add_node(Vec3(-0.1, 0.4, 0.2), 6)};
  for (int k : t.markers) rc.nodes.push_back(k);
  m.add_rigid_coupling(rc);
  return t;
}

/// Closed form: the three cantilever tip stiffnesses moved to point P and summed,
/// K_P = Σ Tᵢᵀ Kᵢ Tᵢ (each Kᵢ the inverse of the Timoshenko tip compliance).
Mat6 table_closed_form(const RigidTable& t, const Vec3& P) {
  Mat6 K = Mat6::Zero();
  for (std::size_t i = 0; i < t.roots.size(); ++i) {
    const Mat6 Ki =
        cantilever_tip_compliance(kSteel, t.sec, t.roots[i], t.tips[i], t.hint).inverse();
    K += stiffness_at_point(Ki, t.tips[i], P);
  }
  return K;
}

TEST(RigidCoupling, NodesMoveAsOneRigidBody) {
  const RigidTable t = make_table(Vec3(0.12, 0.1, 0.45));
  PlatformStiffnessData data;
  compute_platform_stiffness(t.model, t.ref, {}, data);
  const DofMap& dofs = data.dofs;
  const Vec3 xr = t.model.nodes[t.ref].x;
  for (int lc = 0; lc < 6; ++lc) {
    const VecX u = data.displacements.col(lc);
    const Vec3 ur = u.segment<3>(dofs.first_dof[t.ref]),
               th = u.segment<3>(dofs.first_dof[t.ref] + 3);
    const double scale = u.cwiseAbs().maxCoeff();
    for (int n : t.model.rigid_couplings[0].nodes) {
      const Vec3 expected = ur + th.cross(t.model.nodes[n].x - xr);
      // 1e-12: elimination enforces the rigid motion exactly, up to round-off of T q.
      EXPECT_LT((u.segment<3>(dofs.first_dof[n]) - expected).norm(), 1e-12 * scale);
      if (dofs.n_node_dofs[n] == 6) {
        EXPECT_LT((u.segment<3>(dofs.first_dof[n] + 3) - th).norm(), 1e-12 * scale);
      }
    }
  }
}

TEST(PlatformStiffness, RigidTableEqualsSumOfTransferredCantileverStiffnesses) {
  const Vec3 P(0.12, 0.1, 0.45);
  const RigidTable t = make_table(P);
  PlatformStiffnessData data;
  compute_platform_stiffness(t.model, t.ref, {}, data);
  // 1e-9: exact model; the difference is round-off of the 6×6 inversions (cond(K) ~1e5).
  EXPECT_LT(rel_diff(data.K, table_closed_form(t, P)), 1e-9);
  EXPECT_LT(data.twist_path_deviation, 1e-9);
  EXPECT_LT(rel_diff(data.K_twist, data.K), 1e-9);
  EXPECT_LT(data.residual, 1e-12);
}

TEST(PlatformStiffness, ReferencePointChangeFollowsTransposeTKT) {
  // FE K about two different points (two models with the reference node elsewhere) agree
  // through K_B = Tᵀ K_A T.
  const Vec3 A(0.12, 0.1, 0.45), B(-0.3, 0.5, 1.1);
  PlatformStiffnessData da, db;
  compute_platform_stiffness(make_table(A).model, 0, {}, da);
  compute_platform_stiffness(make_table(B).model, 0, {}, db);
  EXPECT_LT(rel_diff(stiffness_at_point(da.K, A, B), db.K), 1e-9);
  EXPECT_LT(rel_diff(compliance_at_point(da.C, A, B), db.C), 1e-9);
}

/// Closed form of a 6-SPS platform with rigid base and platform: each leg is a two-force member
/// of axial stiffness k = 1/(L/EA + 1/k_act), K = Σ k jᵢ jᵢᵀ with jᵢ = (sᵢ; (pᵢ − P) × sᵢ).
Mat6 gough_stewart_closed_form(const examples::BuiltModel& b, const Section& s, double k_act) {
  const Model& m = b.model;
  const Vec3 P = m.nodes[b.reference_node].x;
  Mat6 K = Mat6::Zero();
  for (int i = 0; i < 6; ++i) {
    const Vec3 pb = m.nodes[b.base_points[i]].x, pp = m.nodes[b.platform_points[i]].x;
    const double L = (pp - pb).norm();
    const Vec3 si = (pp - pb) / L;
    Vec6 j;
    j << si, (pp - P).cross(si);
    const double k = 1.0 / (L / (kSteel.E * s.A) + 1.0 / k_act);
    K += k * j * j.transpose();
  }
  return K;
}

TEST(GoughStewart, PlatformStiffnessEqualsJacobianClosedFormWithIdleSpinsSuppressed) {
  const Section s = Section::circle(0.03, kSteel.nu);
  const double k_act = 5e7;
  const examples::BuiltModel b = examples::gough_stewart(0.5, 0.3, 0.6, kSteel, s, k_act, 2);
  PlatformStiffnessData data;
  compute_platform_stiffness(b.model, b.reference_node, {}, data);
  // One idle spin per leg (cylinder + piston turning together about the leg axis).
  EXPECT_EQ(data.mechanisms.idle.size(), 6u);
  EXPECT_EQ(data.mechanisms.n_zero_modes, 6);
  // S–S legs carry axial force only, so the beam model is exact: 1e-9 (round-off, cond ~1e3).
  EXPECT_LT(rel_diff(data.K, gough_stewart_closed_form(b, s, k_act)), 1e-9);
  EXPECT_LT(data.twist_path_deviation, 1e-9);
}

TEST(GoughStewart, PlatformStiffnessDoesNotDependOnWhereTheIdleSpinIsSuppressed) {
  const Section s = Section::circle(0.03, kSteel.nu);
  const double k_act = 5e7;
  PlatformStiffnessData base_first, top_first;
  const auto b1 = examples::gough_stewart(0.5, 0.3, 0.6, kSteel, s, k_act, 1, true);
  const auto b2 = examples::gough_stewart(0.5, 0.3, 0.6, kSteel, s, k_act, 1, false);
  compute_platform_stiffness(b1.model, b1.reference_node, {}, base_first);
  compute_platform_stiffness(b2.model, b2.reference_node, {}, top_first);
  ASSERT_EQ(base_first.mechanisms.idle.size(), 6u);
  ASSERT_EQ(top_first.mechanisms.idle.size(), 6u);
  // The suppression sits at the base joint in one model and at the top joint in the other.
  EXPECT_EQ(b1.model.connectors[base_first.mechanisms.idle[0].connector].name, "S_base1");
  EXPECT_EQ(b2.model.connectors[top_first.mechanisms.idle[0].connector].name, "S_top1");
  EXPECT_LT(rel_diff(base_first.K, top_first.K), 1e-9);

  // Replacing every suppression by a torsion spring of arbitrary stiffness about the leg axis
  // (no idle mode left to suppress) gives the same K: the spin carries no load.
  for (double k_spin : {1.0, 1e4}) {
    auto b3 = examples::gough_stewart(0.5, 0.3, 0.6, kSteel, s, k_act, 1, true);
    for (Connector& c : b3.model.connectors) {
      if (c.name.rfind("S_base", 0) != 0) continue;
      const Vec3 axis = (b3.model.nodes[b3.legs[std::stoi(c.name.substr(6)) - 1][1]].x -
                         b3.model.nodes[c.node_b].x)
                            .normalized();
      c.R_base_joint = frame_from_z(axis);
      c.components[5] = JointComponent::spring(k_spin);
    }
    PlatformStiffnessData sprung;
    compute_platform_stiffness(b3.model, b3.reference_node, {}, sprung);
    EXPECT_EQ(sprung.mechanisms.idle.size(), 0u);
    EXPECT_LT(rel_diff(sprung.K, base_first.K), 1e-9) << "k_spin = " << k_spin;
  }
}

TEST(Mechanism, FreeActuatorIsReportedAsSingularStiffnessNamingThatJoint) {
  const Section s = Section::circle(0.03, kSteel.nu);
  auto b = examples::gough_stewart(0.5, 0.3, 0.6, kSteel, s, 5e7, 1);
  for (Connector& c : b.model.connectors)
    if (c.name == "P3") c.components[2] = JointComponent::free();
  PlatformStiffnessData data;
  try {
    compute_platform_stiffness(b.model, b.reference_node, {}, data);
    FAIL() << "expected SingularStiffness";
  } catch (const SingularStiffness& e) {
    EXPECT_NE(std::string(e.what()).find("'P3'"), std::string::npos) << e.what();
  }
}

TEST(Mechanism, TwoLinkChainWithRevoluteReportsTheJointAndItsAxis) {
  Model m;
  const int root = m.add_node(Vec3::Zero()), a = m.add_node(Vec3(0.3, 0, 0)),
            b = m.add_node(Vec3(0.3, 0, 0)), tip = m.add_node(Vec3(0.6, 0, 0));
  m.add_material(kSteel);
  m.add_section(Section::circle(0.02, kSteel.nu));
  m.add_beam(root, a, 0, 0, Vec3::UnitY());
  m.add_beam(a, b == a ? a : b, 0, 0, Vec3::UnitY());  // placeholder replaced below
  m.beams.pop_back();
  m.add_beam(b, tip, 0, 0, Vec3::UnitY());
  m.add_clamp("ground", root);
  m.add_connector(Connector::revolute("elbow", a, b, Vec3::UnitZ()));
  try {
    diagnose_mechanisms(m);
    FAIL() << "expected SingularStiffness";
  } catch (const SingularStiffness& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("'elbow'"), std::string::npos) << w;
    EXPECT_NE(w.find("1 unrestrained"), std::string::npos) << w;
  }
  // With the rotation given a spring the diagnosis finds no zero mode.
  m.connectors[0].components[5] = JointComponent::spring(1e3);
  EXPECT_EQ(diagnose_mechanisms(m).n_zero_modes, 0);
}

TEST(Mechanism, UnsupportedModelHasSixZeroModesAndIsRejected) {
  Model m;
  m.add_material(kSteel);
  m.add_section(Section::circle(0.02, kSteel.nu));
  const int a = m.add_node(Vec3::Zero()), b = m.add_node(Vec3(1, 0, 0));
  m.add_beam(a, b, 0, 0, Vec3::UnitY());
  PlatformStiffnessData data;
  EXPECT_THROW(compute_platform_stiffness(m, b, {}, data), SingularStiffness);
  MechanismOptions opt;
  try {
    diagnose_mechanisms(m, opt);
  } catch (const SingularStiffness& e) {
    EXPECT_NE(std::string(e.what()).find("6 unrestrained"), std::string::npos) << e.what();
  }
}

TEST(PortalFrame, SwayUnderLateralLoadMatchesSlopeDeflectionClosedForm) {
  // Fixed-base portal, lateral load P at the top: Δ = P h³ (2 + 3k) / (12 E I_c (1 + 6k)),
  // k = (I_b/L)/(I_c/h) (slope-deflection, Euler–Bernoulli, inextensible members). The FE members
  // are shear-rigid (κ = 0), so the bending part is exact for any n_el and the only difference
  // is the axial deformation the closed form neglects, O(I/(A h²)). The test checks that it
  // scales as 1/A (×100 area → ÷100 deviation, within a factor 2 for the O(1/A²) terms) and is
  // below 3e-6 at A = 100 m² (I/(A h²) ≈ 1e-7 times the geometric factor of this frame).
  const double h = 3.0, span = 4.0, P = 1e4;
  const double Ic = 8e-5, Ib = 2e-4;
  const double k = (Ib / span) / (Ic / h);
  const double sway = P * h * h * h * (2 + 3 * k) / (12 * kSteel.E * Ic * (1 + 6 * k));
  for (int n_el : {1, 4}) {
    double dev[2];
    for (int i = 0; i < 2; ++i) {
      const double A = i == 0 ? 1.0 : 100.0;
      const Section col = Section::general(A, Ic, Ic, 1e-4, 0, 0);
      const Section bm = Section::general(A, Ib, Ib, 1e-4, 0, 0);
      const auto b = examples::portal_frame(h, span, kSteel, col, bm, n_el);
      PlatformStiffnessData data;
      compute_platform_stiffness(b.model, b.reference_node, {}, data);
      dev[i] = (P * data.C(0, 0) - sway) / sway;
      EXPECT_LT(data.twist_path_deviation, 1e-7);
    }
    EXPECT_GT(dev[0], 0) << "axial deformation can only add sway";
    EXPECT_NEAR(dev[0] / dev[1], 100.0, 50.0) << n_el << " elements per member";
    EXPECT_LT(std::abs(dev[1]), 3e-6) << n_el << " elements per member";
  }
}

TEST(PoseSweep, SamePatternReusesTheSymbolicAnalysis) {
  const Section s = Section::circle(0.03, kSteel.nu);
  PlatformStiffnessData data;
  int n_poses = 0;
  for (double h : {0.55, 0.6, 0.65}) {
    const auto b = examples::gough_stewart(0.5, 0.3, h, kSteel, s, 5e7, 2);
    compute_platform_stiffness(b.model, b.reference_node, {}, data);
    EXPECT_EQ(data.reused_analysis, n_poses > 0);
    // Each pose still matches its own closed form.
    EXPECT_LT(rel_diff(data.K, gough_stewart_closed_form(b, s, 5e7)), 1e-9);
    ++n_poses;
  }
  EXPECT_EQ(data.solver_stats.n_analyze, 1);
  EXPECT_EQ(data.solver_stats.n_factorize, 3);
  EXPECT_GT(data.solver_stats.nnz_L, 0);
  EXPECT_GT(data.solver_stats.flops, 0);
}

// The diagnosis of `m` with and without the rank certificate: the same report (bodies, zero
// modes, each idle mode's joint, body, axis bit for bit and text), or the same SingularStiffness
// text. Returns whether the certificate settled it.
bool certificate_agrees_with_the_svd(const Model& m, int reference_node) {
  MechanismOptions with, without;
  with.reference_node = without.reference_node = reference_node;
  without.rank_certificate = false;
  std::string thrown_with, thrown_without;
  MechanismReport a, b;
  try {
    a = diagnose_mechanisms(m, with);
  } catch (const SingularStiffness& e) {
    thrown_with = e.what();
  }
  try {
    b = diagnose_mechanisms(m, without);
  } catch (const SingularStiffness& e) {
    thrown_without = e.what();
  }
  EXPECT_EQ(thrown_with, thrown_without);
  EXPECT_FALSE(b.certified);
  EXPECT_FALSE(b.singular_values.empty() && thrown_without.empty());
  EXPECT_EQ(a.bodies.body_of_node, b.bodies.body_of_node);
  EXPECT_EQ(a.n_zero_modes, b.n_zero_modes);
  EXPECT_EQ(a.idle.size(), b.idle.size());
  for (std::size_t i = 0; i < std::min(a.idle.size(), b.idle.size()); ++i) {
    EXPECT_EQ(a.idle[i].connector, b.idle[i].connector);
    EXPECT_EQ(a.idle[i].body, b.idle[i].body);
    EXPECT_TRUE((a.idle[i].axis.array() == b.idle[i].axis.array()).all()) << i;
    EXPECT_EQ(a.idle[i].description, b.idle[i].description);
  }
  return a.certified;
}

TEST(Mechanism, RankCertificateGivesTheSvdReportFarFromSingularitiesAndLeavesTheRestToIt) {
  const Section s = Section::circle(0.03, kSteel.nu);
  // Legs inclined ~60°: settled without the SVD, its six idle spins found by their residuals.
  const auto regular = examples::gough_stewart(0.5, 0.3, 0.6, kSteel, s, 5e7, 2);
  EXPECT_TRUE(certificate_agrees_with_the_svd(regular.model, regular.reference_node));
  // Platform 1 µm above the base plane: legs ~3e-6 rad from horizontal, σ_min/σ_max of the rigid
  // system ~1e-6, below the certified 1.25e-5 but above the SVD's 1e-9: the SVD decides (six
  // idle spins, no mechanism), as before.
  const auto near = examples::gough_stewart(0.5, 0.3, 1e-6, kSteel, s, 5e7, 2);
  EXPECT_FALSE(certificate_agrees_with_the_svd(near.model, near.reference_node));
  EXPECT_EQ(diagnose_mechanisms(near.model).idle.size(), 6u);
  // In the base plane: a mechanism (z, θx, θy free), the same message either way.
  const auto flat = examples::gough_stewart(0.5, 0.3, 0.0, kSteel, s, 5e7, 2);
  EXPECT_FALSE(certificate_agrees_with_the_svd(flat.model, flat.reference_node));
  EXPECT_THROW(diagnose_mechanisms(flat.model), SingularStiffness);
  // A free actuator: a mechanism of one joint, left to the SVD.
  auto free_leg = examples::gough_stewart(0.5, 0.3, 0.6, kSteel, s, 5e7, 1);
  for (Connector& c : free_leg.model.connectors)
    if (c.name == "P3") c.components[2] = JointComponent::free();
  EXPECT_FALSE(certificate_agrees_with_the_svd(free_leg.model, free_leg.reference_node));
}

}  // namespace
}  // namespace stiffx::fem
