// Geometric stiffness of the beam element and of rigid offsets (fem/element/
// beam_geometric_stiffness.hpp, fem/buckling.hpp): element properties, the taut string, linearity
// in the load, and the rigid-offset term against finite differences of an exact rigid rotation.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "core/errors.hpp"
#include "fem/buckling.hpp"
#include "fem/element/beam_geometric_stiffness.hpp"
#include "tests/fem/fem_test_support.hpp"

namespace stiffx::fem {
using test::kSteel;
using test::sci;
namespace {

TEST(GeometricStiffness, ShearRigidAxialTermIsTheTextbookHermiteMatrix) {
  const Section s = Section::general(1e-4, 2e-9, 3e-9, 4e-9, 0, 0);
  const double L = 0.7, N = 1234.0;
  BeamSectionForces f;
  f.at_a(0) = f.at_b(0) = N;
  const Mat12 K = beam_local_geometric_stiffness(s, L, 0, 0, f);
  // Przemieniecki / McGuire et al. eq 9.18, axial part, both planes (θy = −dw/dx flips signs),
  // without the N u'² term on the axial dofs (left out, see the header).
  Mat12 ref = Mat12::Zero();
  const double a = 6 * N / (5 * L), b = N / 10, c = 2 * N * L / 15, d = -N * L / 30;
  const auto plane = [&](int v1, int t1, int v2, int t2, double sg) {
    ref(v1, v1) = ref(v2, v2) = a;
    ref(v1, v2) = ref(v2, v1) = -a;
    ref(v1, t1) = ref(t1, v1) = ref(v1, t2) = ref(t2, v1) = sg * b;
    ref(v2, t1) = ref(t1, v2) = ref(v2, t2) = ref(t2, v2) = -sg * b;
    ref(t1, t1) = ref(t2, t2) = c;
    ref(t1, t2) = ref(t2, t1) = d;
  };
  plane(1, 5, 7, 11, 1);
  plane(2, 4, 8, 10, -1);
  const double wagner = N * (s.Iy + s.Iz) / (s.A * L);
  ref(3, 3) = ref(9, 9) = wagner;
  ref(3, 9) = ref(9, 3) = -wagner;
  // 3-point Gauss of a polynomial the rule integrates exactly: round-off only.
  EXPECT_LT((K - ref).cwiseAbs().maxCoeff(), 1e-12 * ref.cwiseAbs().maxCoeff());
}

TEST(GeometricStiffness, IsSymmetricAndLinearInTheSectionForces) {
  const Section s = Section::circle(0.03, 0.3);
  BeamSectionForces f1, f2;
  f1.at_a << 100, 5, -7, 3, 11, -13;
  f1.at_b << 100, 5, -7, 3, 17, 19;
  f2.at_a << -40, 1, 2, -9, 4, 6;
  f2.at_b << -20, 1, 2, -9, -8, 3;
  BeamSectionForces sum;
  sum.at_a = 2 * f1.at_a - 3 * f2.at_a;
  sum.at_b = 2 * f1.at_b - 3 * f2.at_b;
  const Mat12 K1 = beam_local_geometric_stiffness(s, 0.4, 0.05, 0.07, f1);
  const Mat12 K2 = beam_local_geometric_stiffness(s, 0.4, 0.05, 0.07, f2);
  const Mat12 Ks = beam_local_geometric_stiffness(s, 0.4, 0.05, 0.07, sum);
  EXPECT_LT((K1 - K1.transpose()).cwiseAbs().maxCoeff(), 1e-13 * K1.cwiseAbs().maxCoeff());
  EXPECT_LT((Ks - (2 * K1 - 3 * K2)).cwiseAbs().maxCoeff(), 1e-13 * Ks.cwiseAbs().maxCoeff());
}

TEST(GeometricStiffness, TautStringMidpointLateralStiffnessIs4TOverL) {
  // A steel wire of negligible bending stiffness (EI/(T L²) = 1e-9), pinned at x = 0 and held
  // laterally at x = L, pulled by T along x there. A string kinks under a point load: the
  // midpoint is a hinge (two nodes, a spherical joint), since C¹ beam elements through a shared
  // rotation cannot kink (they give 9/8 of 4T/L with one element per half, converging as 1/n).
  // The hinge's rotations are springs k_r = 1e-9 T L, not free: the unloaded wire on a free hinge
  // is a mechanism (the diagnosis refuses it; only the tension holds it).
  const double L = 2.0, T = 500.0;
  const double I = 1e-9 * T * L * L / kSteel.E;
  Model m;
  const int mat = m.add_material(kSteel);
  const int sec = m.add_section(Section::general(1e-6, I, I, 2 * I, 0, 0));
  const int a = m.add_node(Vec3::Zero()), b = m.add_node(Vec3(L, 0, 0));
  const int mid1 = m.add_node(Vec3(L / 2, 0, 0)), mid2 = m.add_node(Vec3(L / 2, 0, 0));
  m.add_beam(a, mid1, mat, sec, Vec3::UnitY());
  m.add_beam(mid2, b, mat, sec, Vec3::UnitY());
  Connector hinge = Connector::spherical("hinge", mid1, mid2);
  for (int i = 3; i < 6; ++i) hinge = hinge.with_component(i, JointComponent::spring(1e-9 * T * L));
  m.add_connector(hinge);
  m.add_support({"pin", a, {true, true, true, true, false, false}});
  m.add_support({"roller", b, {false, true, true, true, false, false}});
  BucklingLoad load;
  load.reference_node = mid1;
  load.nodal = VecX::Zero(build_dof_map(m).n_dofs);
  load.nodal(build_dof_map(m).dof(b, 0)) = T;
  BucklingOptions o;
  o.n_modes = 0;
  BucklingData d;
  compute_buckling(m, load, o, d);
  // Lateral stiffness with the midpoint free to rotate: 1 / C_yy of the tangent.
  const double k_fe = 1.0 / d.K_t_platform.inverse()(1, 1);
  const double ref = 4 * T / L;
  const double dev = std::abs(k_fe - ref) / ref;
  RecordProperty("deviation", sci(dev));
  // The consistent K_G condensed over an element with free end rotations is exactly T/l; what
  // remains is the bending stiffness, ~3EI/l³ per half against T/l (3 EI/(T l²) = 1.2e-8), and
  // the hinge springs, 4 k_r/(T L) = 4e-9.
  EXPECT_LT(dev, 1e-7);
}

TEST(GeometricStiffness, LoadFactorsScaleAsOneOverTheLoadAndKGAsTheLoad) {
  Model m;
  const int mat = m.add_material(kSteel);
  const int sec = m.add_section(Section::circle(0.02, kSteel.nu));
  const int a = m.add_node(Vec3::Zero()), b = m.add_node(Vec3(0.3, 0.4, 1.0));
  m.add_beam_chain(a, b, 6, mat, sec, Vec3::UnitX());
  m.add_clamp("root", a);
  BucklingLoad load;
  load.reference_node = b;
  load.reference_wrench << 10, -20, -300, 1, 2, 3;  // a general wrench: N, V, T and M all present
  BucklingOptions o;
  o.n_modes = 3;
  BucklingData d1, d2;
  compute_buckling(m, load, o, d1);
  // A power of two: scaling by it is exact in floating point, so any deviation is a
  // non-linearity of the code, not round-off (with 3.7 the solve's round-off gives 2e-12).
  const double s = 4.0;
  load.reference_wrench *= s;
  compute_buckling(m, load, o, d2);
  ASSERT_EQ(d1.load_factors.size(), d2.load_factors.size());
  for (std::size_t i = 0; i < d1.load_factors.size(); ++i) {
    const double dev = std::abs(d2.load_factors[i] * s / d1.load_factors[i] - 1);
    RecordProperty("lambda_dev_" + std::to_string(i), sci(dev));
    EXPECT_LT(dev, 1e-12);
  }
  const SparseMatrix diff = d2.K_G - s * d1.K_G;
  const double dev_KG = MatX(diff).cwiseAbs().maxCoeff() / MatX(d2.K_G).cwiseAbs().maxCoeff();
  RecordProperty("KG_dev", sci(dev_KG));
  EXPECT_LT(dev_KG, 1e-12);
}

/// Second derivative of the dead-load potential Π(θ) = −F·(exp([θ]×) r − r) by central
/// differences with Richardson extrapolation (error O(h⁴)).
Mat3 fd_offset_hessian(const Vec3& F, const Vec3& r) {
  const auto Pi = [&](const Vec3& th) {
    const double a = th.norm();
    const Mat3 R = a > 0 ? Eigen::AngleAxisd(a, th / a).toRotationMatrix() : Mat3::Identity();
    return -F.dot(R * r - r);
  };
  const auto hess = [&](double h) {
    Mat3 H;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        const Vec3 ei = h * Vec3::Unit(i), ej = h * Vec3::Unit(j);
        H(i, j) = (Pi(ei + ej) - Pi(ei - ej) - Pi(-ei + ej) + Pi(-ei - ej)) / (4 * h * h);
      }
    return H;
  };
  return (4 * hess(5e-4) - hess(1e-3)) / 3;
}

/// A 6-DOF node on 6 springs to ground with a rigid arm r (RBE2 slave) at whose end a dead
/// force F acts; returns the reduced K_G block of the node's rotations.
Mat3 rigid_arm_KG(const Vec3& r, const Vec3& F, bool as_offset_load) {
  Model m;
  const int g = m.add_node(Vec3::Zero()), p = m.add_node(Vec3::Zero());
  m.add_clamp("ground", g);
  Connector mount = Connector::fixed("mount", g, p);
  for (int i = 0; i < 6; ++i)
    mount = mount.with_component(i, JointComponent::spring(i < 3 ? 1e7 : 1e5));
  m.add_connector(mount);
  BucklingLoad load;
  load.reference_node = p;
  if (as_offset_load) {
    load.offset_loads.push_back({p, r, F});
  } else {
    const int s = m.add_node(r);
    m.add_rigid_coupling({"arm", p, {s}});
    load.nodal = VecX::Zero(build_dof_map(m).n_dofs);
    load.nodal.segment<3>(build_dof_map(m).dof(s, 0)) = F;
  }
  BucklingOptions o;
  o.n_modes = 0;
  BucklingData d;
  compute_buckling(m, load, o, d);
  Mat3 H;
  const DofMap& dofs = d.statics.dofs;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      H(i, j) = d.K_G.coeff(d.statics.reduction.reduced_of_full[dofs.dof(p, 3 + i)],
                            d.statics.reduction.reduced_of_full[dofs.dof(p, 3 + j)]);
  return H;
}

TEST(GeometricStiffness, RigidArmTermEqualsSecondDerivativeOfAnExactRigidRotation) {
  const Vec3 r(0.3, -0.2, 0.5), F(120, 45, -310);
  const Mat3 ref = fd_offset_hessian(F, r);
  for (bool as_offset : {false, true}) {
    const Mat3 fe = rigid_arm_KG(r, F, as_offset);
    const double dev = (fe - ref).cwiseAbs().maxCoeff() / ref.cwiseAbs().maxCoeff();
    RecordProperty(as_offset ? "offset_load_dev" : "rbe2_arm_dev", sci(dev));
    // Richardson-extrapolated differences: O(h⁴) = 1e-13 truncation, round-off ε|Π|/h² ~ 1e-10.
    EXPECT_LT(dev, 1e-8);
  }
}

TEST(GeometricStiffness, NodalMassWeightUnderGravityIsAnOffsetLoadAtItsCentre) {
  // A 40 kg payload with its centre 0.3 m above a spring-mounted node: under gravity its weight
  // is a dead force at the centre, so the rotation block gets −offset_hessian(m g, c), the
  // inverted-pendulum softening m g |c| about the horizontal axes.
  const Vec3 c(0, 0, 0.3), g(0, 0, -9.81);
  Model m;
  const int gnd = m.add_node(Vec3::Zero()), p = m.add_node(Vec3::Zero());
  m.add_clamp("ground", gnd);
  Connector mount = Connector::fixed("mount", gnd, p);
  for (int i = 0; i < 6; ++i)
    mount = mount.with_component(i, JointComponent::spring(i < 3 ? 1e7 : 1e5));
  m.add_connector(mount);
  m.add_mass({"payload", p, 40.0, c, Mat3::Identity()});
  BucklingLoad load;
  load.reference_node = p;
  load.gravity = g;
  BucklingOptions o;
  o.n_modes = 0;
  BucklingData d;
  compute_buckling(m, load, o, d);
  const Mat3 fe = (d.K_t_symmetric - d.K_platform).bottomRightCorner<3, 3>();
  Mat3 ref = Mat3::Zero();
  ref(0, 0) = ref(1, 1) = -40.0 * 9.81 * 0.3;
  // A 6×6 condensation of a 6-dof model: round-off of the two inverses only.
  EXPECT_LT((fe - ref).cwiseAbs().maxCoeff(), 1e-9 * std::abs(ref(0, 0)));
}

}  // namespace
}  // namespace stiffx::fem
