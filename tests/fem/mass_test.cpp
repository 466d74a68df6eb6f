// Element and model masses against closed forms: the rigid-body mass Rᵀ M R of every element
// type equals the total mass (translations) and the analytic inertia tensor (rotations); the
// Euler–Bernoulli limit of the beam mass equals the textbook matrix.
#include <gtest/gtest.h>

#include <cmath>

#include "core/spatial.hpp"
#include "fem/dof_map.hpp"
#include "fem/element/tet10_mass.hpp"
#include "fem/element/tet4_mass.hpp"
#include "fem/mass_assembly.hpp"
#include "fem/modal.hpp"
#include "fem/solid_assembly.hpp"
#include "tests/fem/fem_test_support.hpp"

namespace stiffx::fem {
using test::kSteel;
namespace {

Mat3 skew_inertia(const Vec3& d, double m) {  // m (|d|² I − d dᵀ), the parallel-axis term
  return m * (d.squaredNorm() * Mat3::Identity() - d * d.transpose());
}

double rel(const MatX& a, const MatX& b) {
  return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}

TEST(Mass, BeamEulerBernoulliLimitEqualsPrzemienieckiConsistentMassPlusRotaryInertia) {
  const Section s = Section::rectangle(0.03, 0.05, kSteel.nu);
  const double L = 0.7;
  MassOptions o;
  o.shear_consistent = false;
  const Mat12 M = beam_local_mass(kSteel, s, L, o);
  // x-y plane dofs v_a θz_a v_b θz_b = 1 5 7 11 (θz = +v'): Przemieniecki (1968) eq 11.42 and
  // the rotary-inertia matrix ρI/(30L)[36 3L −36 3L; 3L 4L² −3L −L²; …].
  const double rA = kSteel.rho * s.A, rI = kSteel.rho * s.Iz;
  Eigen::Matrix4d t, r;
  t << 156, 22 * L, 54, -13 * L, 22 * L, 4 * L * L, 13 * L, -3 * L * L, 54, 13 * L, 156, -22 * L,
      -13 * L, -3 * L * L, -22 * L, 4 * L * L;
  r << 36, 3 * L, -36, 3 * L, 3 * L, 4 * L * L, -3 * L, -L * L, -36, -3 * L, 36, -3 * L, 3 * L,
      -L * L, -3 * L, 4 * L * L;
  const Eigen::Matrix4d ref = rA * L / 420 * t + rI / (30 * L) * r;
  const int d[] = {1, 5, 7, 11};
  Eigen::Matrix4d fe;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) fe(i, j) = M(d[i], d[j]);
  EXPECT_LT(rel(fe, ref), 1e-14);  // Gauss-4 is exact for the degree-6 integrand: round-off
}

/// Rigid-body mass of a one-beam model about p against the slender-rod inertia plus the
/// sections' own: J_c = ρAL³/12 (I − eeᵀ) + ρL R diag(Iy + Iz, Iy, Iz) Rᵀ.
TEST(Mass, BeamRigidBodyMassEqualsTotalMassAndAnalyticInertia) {
  const Section s = Section::rectangle(0.03, 0.05, kSteel.nu);
  const Vec3 xa(0.1, -0.2, 0.3), xb(0.5, 0.4, -0.1), hint(0.3, -0.2, 1.0), p(-0.3, 0.2, 0.7);
  for (bool shear : {true, false}) {
    Model m;
    m.add_material(kSteel);
    m.add_section(s);
    const int a = m.add_node(xa), b = m.add_node(xb);
    m.add_beam(a, b, 0, 0, hint);
    const DofMap dofs = build_dof_map(m);
    MassOptions o;
    o.shear_consistent = shear;
    const Mat6 Mrb = rigid_body_mass(m, dofs, assemble_mass(m, dofs, o), p);
    const double L = (xb - xa).norm(), mass = kSteel.rho * s.A * L;
    const Vec3 e = (xb - xa) / L;
    const Mat3 R = beam_local_axes(xa, xb, hint);
    const Mat3 Jc = kSteel.rho * s.A * L * L * L / 12 * (Mat3::Identity() - e * e.transpose()) +
                    kSteel.rho * L * R * Vec3(s.Iy + s.Iz, s.Iy, s.Iz).asDiagonal() * R.transpose();
    const Mat3 Jp = Jc + skew_inertia(0.5 * (xa + xb) - p, mass);
    // The shapes reproduce rigid motion exactly, so only round-off separates them (1e-12).
    EXPECT_LT(rel(Mrb.topLeftCorner<3, 3>(), mass * Mat3::Identity()), 1e-12);
    EXPECT_LT(rel(Mrb.bottomRightCorner<3, 3>(), Jp), 1e-12) << "shear " << shear;
  }
}

TEST(Mass, LumpedBeamKeepsTheTotalMass) {
  const Section s = Section::circle(0.02, kSteel.nu);
  Model m;
  m.add_material(kSteel);
  m.add_section(s);
  const int a = m.add_node(Vec3(0, 0, 0)), b = m.add_node(Vec3(0.3, 0.4, 0.5));
  m.add_beam(a, b, 0, 0, Vec3::UnitZ());
  const DofMap dofs = build_dof_map(m);
  MassOptions o;
  o.kind = MassKind::lumped;
  const Mat6 Mrb = rigid_body_mass(m, dofs, assemble_mass(m, dofs, o), Vec3::Zero());
  const double mass = kSteel.rho * s.A * std::sqrt(0.5);
  EXPECT_LT(rel(Mrb.topLeftCorner<3, 3>(), mass * Mat3::Identity()), 1e-12);
}

/// Straight-edged tetrahedron: ∫ x xᵀ dV = V/20 (Σ x_i x_iᵀ + (Σ x_i)(Σ x_i)ᵀ) over its
/// vertices; the inertia about p is tr(S) I − S with S = ρ ∫ (x − p)(x − p)ᵀ dV.
Mat3 tet_inertia(const Eigen::Matrix<double, 3, 4>& V4, double rho, const Vec3& p) {
  const double vol =
      std::abs((V4.col(1) - V4.col(0)).cross(V4.col(2) - V4.col(0)).dot(V4.col(3) - V4.col(0))) /
      6.0;
  Mat3 S = Mat3::Zero();
  Vec3 sum = Vec3::Zero();
  for (int i = 0; i < 4; ++i) {
    const Vec3 x = V4.col(i) - p;
    S += x * x.transpose();
    sum += x;
  }
  S = rho * vol / 20 * (S + sum * sum.transpose());
  return S.trace() * Mat3::Identity() - S;
}

Eigen::Matrix<double, 3, 4> some_tet() {
  Eigen::Matrix<double, 3, 4> V;
  V << 0.1, 1.2, 0.2, 0.3, -0.1, 0.1, 0.9, 0.2, 0.0, 0.1, -0.2, 0.8;
  return V;
}

TEST(Mass, Tet10RigidBodyMassEqualsTotalMassAndAnalyticInertia) {
  const auto V = some_tet();
  Tet10Nodes X;
  X.leftCols<4>() = V;
  const int edges[6][2] = {{0, 1}, {1, 2}, {2, 0}, {0, 3}, {1, 3}, {2, 3}};  // VTK order
  for (int k = 0; k < 6; ++k) X.col(4 + k) = 0.5 * (V.col(edges[k][0]) + V.col(edges[k][1]));
  Model m;
  m.add_material(kSteel);
  std::vector<Vec3> nodes;
  for (int a = 0; a < 10; ++a) nodes.push_back(X.col(a));
  add_solid_mesh(m, nodes, {{0, 1, 2, 3, 4, 5, 6, 7, 8, 9}}, SolidType::tet10, 0);
  const DofMap dofs = build_dof_map(m);
  const Vec3 p(0.4, -0.3, 0.2);
  const double vol = compute_tet10_volume(X);
  for (MassKind kind : {MassKind::consistent, MassKind::lumped}) {
    MassOptions o;
    o.kind = kind;
    const Mat6 Mrb = rigid_body_mass(m, dofs, assemble_mass(m, dofs, o), p);
    EXPECT_LT(rel(Mrb.topLeftCorner<3, 3>(), kSteel.rho * vol * Mat3::Identity()), 1e-12);
    // Degree-5 rule, straight edges: the degree-2 inertia integrand is exact (consistent only;
    // lumping moves mass to the nodes and changes the inertia).
    if (kind == MassKind::consistent) {
      EXPECT_LT(rel(Mrb.bottomRightCorner<3, 3>(), tet_inertia(V, kSteel.rho, p)), 1e-12);
    }
  }
  Tet10Matrix M;
  compute_tet10_mass(X, kSteel.rho, M, MassKind::lumped);
  EXPECT_GT(M.diagonal().minCoeff(), 0.0);  // HRZ: no negative corner masses
}

TEST(Mass, FifteenPointRuleIntegratesDegreeFiveExactly) {
  // ∫ ξ^a η^b ζ^c dV over the reference tet = a! b! c! / (a + b + c + 3)!.
  const auto fact = [](int n) {
    double f = 1;
    for (int i = 2; i <= n; ++i) f *= i;
    return f;
  };
  for (int a = 0; a <= 5; ++a)
    for (int b = 0; a + b <= 5; ++b)
      for (int c = 0; a + b + c <= 5; ++c) {
        double q = 0;
        for (const auto& g : tet_rule_15point())
          q += g.weight * std::pow(g.xi[0], a) * std::pow(g.xi[1], b) * std::pow(g.xi[2], c);
        const double ref = fact(a) * fact(b) * fact(c) / fact(a + b + c + 3);
        EXPECT_NEAR(q, ref, 1e-15 * 1) << a << b << c;  // 18-digit weights: round-off
      }
}

TEST(Mass, Tet4RigidBodyMassEqualsTotalMassAndAnalyticInertia) {
  const auto V = some_tet();
  Model m;
  m.add_material(kSteel);
  std::vector<Vec3> nodes;
  for (int a = 0; a < 4; ++a) nodes.push_back(V.col(a));
  add_solid_mesh(m, nodes, {{0, 1, 2, 3}}, SolidType::tet4, 0);
  const DofMap dofs = build_dof_map(m);
  const Vec3 p(0.4, -0.3, 0.2);
  const Mat6 Mrb = rigid_body_mass(m, dofs, assemble_mass(m, dofs), p);
  const double vol = tet4_signed_volume(V);
  EXPECT_LT(rel(Mrb.topLeftCorner<3, 3>(), kSteel.rho * vol * Mat3::Identity()), 1e-12);
  EXPECT_LT(rel(Mrb.bottomRightCorner<3, 3>(), tet_inertia(V, kSteel.rho, p)), 1e-12);
}

TEST(Mass, NodalRigidMassAboutAPointEqualsParallelAxisInertia) {
  Model m;
  const int n = m.add_node(Vec3(0.2, 0.1, -0.3));
  NodalMass nm;
  nm.name = "platform";
  nm.node = n;
  nm.m = 12.5;
  nm.c = Vec3(0.01, -0.02, 0.05);
  nm.J_c << 0.3, 0.01, -0.02, 0.01, 0.25, 0.03, -0.02, 0.03, 0.4;
  m.add_mass(nm);
  const DofMap dofs = build_dof_map(m);
  const Vec3 p(-0.1, 0.3, 0.2);
  const Mat6 Mrb = rigid_body_mass(m, dofs, assemble_mass(m, dofs), p);
  const Mat3 Jp = nm.J_c + skew_inertia(m.nodes[n].x + nm.c - p, nm.m);
  EXPECT_LT(rel(Mrb.topLeftCorner<3, 3>(), nm.m * Mat3::Identity()), 1e-12);
  EXPECT_LT(rel(Mrb.bottomRightCorner<3, 3>(), Jp), 1e-12);
}

TEST(Mass, RigidCouplingCarriesTheMassOfItsSlavesOntoTheReferenceNode) {
  // A tet10 tied by RBE2 to a reference node: the reduced model is one rigid body, so its 6×6
  // reduced mass is the element's rigid-body mass about the reference node (TᵀMT = RᵀMR).
  const auto V = some_tet();
  Model m;
  m.add_material(kSteel);
  std::vector<Vec3> nodes;
  for (int a = 0; a < 4; ++a) nodes.push_back(V.col(a));
  add_solid_mesh(m, nodes, {{0, 1, 2, 3}}, SolidType::tet4, 0);
  const int ref = m.add_node(Vec3(0.5, 0.5, 0.5));
  m.add_rigid_coupling(RigidCoupling{"rbe2", ref, {0, 1, 2, 3}});
  const DofMap dofs = build_dof_map(m);
  const Reduction r = build_reduction(build_model_constraints(m, dofs));
  ASSERT_EQ(r.n_reduced, 6);
  const SparseMatrix M_full = assemble_mass(m, dofs);
  const MatX M_red = MatX(reduce_matrix(r, M_full));
  EXPECT_LT(rel(M_red, rigid_body_mass(m, dofs, M_full, m.nodes[ref].x)), 1e-12);
}

}  // namespace
}  // namespace stiffx::fem
