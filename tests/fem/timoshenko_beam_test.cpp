// Timoshenko beam element: element properties and cantilever closed forms (the beam FE model's
// acceptance tests).
#include "fem/element/timoshenko_beam.hpp"
#include "core/constants.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/errors.hpp"
#include "core/spatial.hpp"
#include "fem/assembly.hpp"
#include "fem/platform_stiffness.hpp"
#include "tests/fem/fem_test_support.hpp"

namespace stiffx::fem {
using test::kSteel;
namespace {

// Steel; a short, stocky beam (L/d = 5) so that shear is ~5% of the tip deflection and a missing
// shear term would be caught far above the tolerance.
constexpr double kL = 0.5;

struct Cantilever {
  Model model;
  int tip = -1;
};

/// Cantilever along +x from the origin, clamped at x = 0, n elements, local y = global y.
Cantilever make_cantilever(const Section& s, int n_elements) {
  Cantilever c;
  const int root = c.model.add_node(Vec3::Zero());
  c.tip = c.model.add_node(Vec3(kL, 0, 0));
  const int mat = c.model.add_material(kSteel);
  const int sec = c.model.add_section(s);
  c.model.add_beam_chain(root, c.tip, n_elements, mat, sec, Vec3::UnitY());
  c.model.add_clamp("root", root);
  return c;
}

/// Tip displacement (6) of the cantilever under a tip wrench (base frame).
Vec6 tip_response(const Cantilever& c, const Vec6& wrench) {
  PlatformStiffnessData data;
  PlatformStiffnessOptions opt;
  const DofMap dofs = build_dof_map(c.model);
  MatX f = MatX::Zero(dofs.n_dofs, 1);
  f.block<6, 1>(dofs.first_dof[c.tip], 0) = wrench;
  const MatX u = compute_static_response(c.model, f, opt, data);
  return u.block<6, 1>(dofs.first_dof[c.tip], 0);
}

struct SectionCase {
  const char* name;
  Section section;
};

class CantileverClosedForm : public ::testing::TestWithParam<std::tuple<int, int>> {};

std::vector<SectionCase> sections() {
  return {{"circle", Section::circle(0.1, kSteel.nu)},
          {"rectangle", Section::rectangle(0.06, 0.1, kSteel.nu)}};
}

// Tolerance 1e-10 relative: the element is exact for end loads, so FE and closed form differ
// only by round-off of a 6-60 dof Cholesky solve (cond ~1e8 at most → ~1e-12).
constexpr double kTol = 1e-10;

TEST_P(CantileverClosedForm, TipDeflectionEqualsBendingPlusShearInBothPlanes) {
  const auto [section_index, n_el] = GetParam();
  const Section s = sections()[section_index].section;
  const Cantilever c = make_cantilever(s, n_el);
  const double P = 1000.0, E = kSteel.E, G = kSteel.G;
  // Force along local y: bending about z (Iz), shear area ky·A.
  const Vec6 uy = tip_response(c, (Vec6() << 0, P, 0, 0, 0, 0).finished());
  const double dy = P * std::pow(kL, 3) / (3 * E * s.Iz) + P * kL / (s.ky * G * s.A);
  EXPECT_NEAR(uy(1), dy, kTol * dy);
  // Force along local z: bending about y (Iy), shear area kz·A.
  const Vec6 uz = tip_response(c, (Vec6() << 0, 0, P, 0, 0, 0).finished());
  const double dz = P * std::pow(kL, 3) / (3 * E * s.Iy) + P * kL / (s.kz * G * s.A);
  EXPECT_NEAR(uz(2), dz, kTol * dz);
  // The tip rotation under a tip force is PL²/2EI (shear does not rotate the section).
  EXPECT_NEAR(uy(5), P * kL * kL / (2 * E * s.Iz), kTol * P * kL * kL / (2 * E * s.Iz));
  EXPECT_NEAR(uz(4), -P * kL * kL / (2 * E * s.Iy), kTol * P * kL * kL / (2 * E * s.Iy));
}

TEST_P(CantileverClosedForm, TipRotationUnderMomentEqualsMLOverEI) {
  const auto [section_index, n_el] = GetParam();
  const Section s = sections()[section_index].section;
  const Cantilever c = make_cantilever(s, n_el);
  const double M = 500.0, E = kSteel.E;
  const Vec6 rz = tip_response(c, (Vec6() << 0, 0, 0, 0, 0, M).finished());
  EXPECT_NEAR(rz(5), M * kL / (E * s.Iz), kTol * M * kL / (E * s.Iz));
  EXPECT_NEAR(rz(1), M * kL * kL / (2 * E * s.Iz), kTol * M * kL * kL / (2 * E * s.Iz));
  const Vec6 ry = tip_response(c, (Vec6() << 0, 0, 0, 0, M, 0).finished());
  EXPECT_NEAR(ry(4), M * kL / (E * s.Iy), kTol * M * kL / (E * s.Iy));
}

TEST_P(CantileverClosedForm, AxialAndTorsionEqualPLOverEAAndTLOverGJ) {
  const auto [section_index, n_el] = GetParam();
  const Section s = sections()[section_index].section;
  const Cantilever c = make_cantilever(s, n_el);
  const double P = 1e4, T = 300.0;
  const Vec6 ux = tip_response(c, (Vec6() << P, 0, 0, 0, 0, 0).finished());
  EXPECT_NEAR(ux(0), P * kL / (kSteel.E * s.A), kTol * P * kL / (kSteel.E * s.A));
  const Vec6 tx = tip_response(c, (Vec6() << 0, 0, 0, T, 0, 0).finished());
  EXPECT_NEAR(tx(3), T * kL / (kSteel.G * s.J), kTol * T * kL / (kSteel.G * s.J));
  // No coupling between axial/torsion and bending for a doubly symmetric section.
  EXPECT_NEAR(ux.tail<5>().norm(), 0.0, 1e-12 * ux(0));
}

INSTANTIATE_TEST_SUITE_P(CircleAndRectangleOneAndTenElements, CantileverClosedForm,
                         ::testing::Combine(::testing::Values(0, 1), ::testing::Values(1, 10)),
                         [](const auto& info) {
                           return std::string(sections()[std::get<0>(info.param)].name) + "_" +
                                  std::to_string(std::get<1>(info.param)) + "el";
                         });

TEST(TimoshenkoBeam, FreeElementHasExactlySixZeroEigenvaluesAndIsSymmetricPsd) {
  Model m;
  const int a = m.add_node(Vec3(0.1, -0.2, 0.3));
  const int b = m.add_node(Vec3(0.5, 0.4, -0.1));  // skew in space: exercises the rotation
  m.add_material(kSteel);
  m.add_section(Section::rectangle(0.02, 0.05, kSteel.nu));
  m.add_beam(a, b, 0, 0, Vec3(0.3, 1, 0.2));
  const Mat12 K = timoshenko_global_stiffness(m, m.beams[0]);
  EXPECT_LT(relative_asymmetry(K), 1e-14);  // symmetric up to round-off of Tᵀ K T
  Eigen::SelfAdjointEigenSolver<Mat12> es(K);
  const double lmax = es.eigenvalues().maxCoeff();
  int n_zero = 0;
  for (int i = 0; i < 12; ++i) {
    // Zero eigenvalues are ~1e-16·λmax in double; the smallest physical one (torsion GJ/L vs
    // axial EA/L·…) is > 1e-6·λmax here, so 1e-10 separates them cleanly.
    if (std::abs(es.eigenvalues()(i)) < 1e-10 * lmax) ++n_zero;
    EXPECT_GT(es.eigenvalues()(i), -1e-10 * lmax);
  }
  EXPECT_EQ(n_zero, 6);
  // The six zero modes are exactly the rigid motions: K annihilates each rigid twist.
  for (int i = 0; i < 6; ++i) {
    Vec12 u;
    Vec6 t = Vec6::Unit(i);
    const Mat6 Ta = twist_transfer(Vec3::Zero(), m.nodes[a].x);
    const Mat6 Tb = twist_transfer(Vec3::Zero(), m.nodes[b].x);
    u << Ta * t, Tb * t;
    EXPECT_LT((K * u).norm(), 1e-9 * lmax * u.norm());
  }
}

TEST(TimoshenkoBeam, RotatedCantileverGivesTheSameLocalResponse) {
  // Same cantilever along an arbitrary direction with a rotated orientation vector: the response
  // in local axes must equal the axis-aligned one (independent check of the transformation).
  const Section s = Section::rectangle(0.06, 0.1, kSteel.nu);
  const Mat3 R = rotation_about(Vec3(1, 2, -0.5), 0.7);
  Model m;
  const int root = m.add_node(Vec3(0.2, 0.1, -0.3));
  const int tip = m.add_node(m.nodes[root].x + R * Vec3(kL, 0, 0));
  m.add_material(kSteel);
  m.add_section(s);
  m.add_beam_chain(root, tip, 3, 0, 0, R * Vec3(0, 1, 0) + R * Vec3(0.4, 0, 0));
  m.add_clamp("root", root);
  Cantilever c{m, tip};
  const double P = 1000.0;
  const Vec6 w = (Vec6() << R * Vec3(0, 0, P), Vec3::Zero()).finished();
  const Vec6 u = tip_response(c, w);
  const double dz = P * std::pow(kL, 3) / (3 * kSteel.E * s.Iy) + P * kL / (s.kz * kSteel.G * s.A);
  const Vec3 u_local = R.transpose() * u.head<3>();
  EXPECT_NEAR(u_local.z(), dz, 1e-10 * dz);
  EXPECT_NEAR(u_local.head<2>().norm(), 0, 1e-10 * dz);
}

TEST(TimoshenkoBeam, SelfWeightCantileverNodalValuesAreExact) {
  // Consistent gravity loads + exact element: the nodal values equal the closed form
  // w(L) = qL⁴/8EI + qL²/(2κGA), θ(L) = qL³/6EI for any number of elements.
  const Section s = Section::circle(0.1, kSteel.nu);
  for (int n_el : {1, 3}) {
    const Cantilever c = make_cantilever(s, n_el);
    const DofMap dofs = build_dof_map(c.model);
    const double g = 9.81;
    const VecX f = assemble_gravity_load(c.model, dofs, Vec3(0, -g, 0));
    PlatformStiffnessData data;
    const MatX u = compute_static_response(c.model, f, {}, data);
    const double q = kSteel.rho * s.A * g;
    const double w =
        q * std::pow(kL, 4) / (8 * kSteel.E * s.Iz) + q * kL * kL / (2 * s.ky * kSteel.G * s.A);
    const double th = q * std::pow(kL, 3) / (6 * kSteel.E * s.Iz);
    EXPECT_NEAR(u(dofs.first_dof[c.tip] + 1, 0), -w, 1e-10 * w) << n_el << " elements";
    EXPECT_NEAR(u(dofs.first_dof[c.tip] + 5, 0), -th, 1e-10 * th) << n_el << " elements";
    // Total consistent load equals the weight.
    double fy = 0;
    for (int n = 0; n < static_cast<int>(c.model.nodes.size()); ++n) fy += f(dofs.first_dof[n] + 1);
    EXPECT_NEAR(fy, -q * kL, 1e-12 * q * kL);
  }
}

TEST(TimoshenkoBeam, SectionForcesOfTipLoadedCantileverMatchStatics) {
  const Section s = Section::rectangle(0.06, 0.1, kSteel.nu);
  const Cantilever c = make_cantilever(s, 4);
  const DofMap dofs = build_dof_map(c.model);
  const double P = 1000.0, Q = 700.0;
  MatX f = MatX::Zero(dofs.n_dofs, 1);
  f(dofs.first_dof[c.tip] + 1, 0) = P;  // +y
  f(dofs.first_dof[c.tip] + 2, 0) = Q;  // +z
  PlatformStiffnessData data;
  const MatX u = compute_static_response(c.model, f, {}, data);
  for (const BeamElement& b : c.model.beams) {
    Vec12 ue;
    ue << u.block<6, 1>(dofs.first_dof[b.node_a], 0), u.block<6, 1>(dofs.first_dof[b.node_b], 0);
    const BeamSectionForces sf = compute_beam_section_forces(c.model, b, ue);
    for (const auto& [x, F] : {std::pair{c.model.nodes[b.node_a].x.x(), sf.at_a},
                               std::pair{c.model.nodes[b.node_b].x.x(), sf.at_b}}) {
      // Statics of the part beyond the section: V = load, M = r × F with lever (L − x).
      EXPECT_NEAR(F(1), P, 1e-8 * P);
      EXPECT_NEAR(F(2), Q, 1e-8 * P);
      EXPECT_NEAR(F(5), P * (kL - x), 1e-8 * P * kL);
      EXPECT_NEAR(F(4), -Q * (kL - x), 1e-8 * P * kL);
      EXPECT_NEAR(F(0), 0, 1e-8 * P);
      EXPECT_NEAR(F(3), 0, 1e-8 * P * kL);
    }
  }
}

TEST(Sections, ShearFactorsAndTorsionConstantsMatchPublishedValues) {
  // Cowper (1966) Table 1 at ν = 0.3: circle 0.886, rectangle 0.850; thin tube → 0.5 limit
  // of 2(1+ν)/(4+3ν) = 0.531 (Cowper's thin-walled tube).
  EXPECT_NEAR(Section::circle(1, 0.3).ky, 0.886, 5e-4);
  EXPECT_NEAR(Section::rectangle(1, 2, 0.3).ky, 0.850, 5e-4);
  EXPECT_NEAR(Section::tube(1, 0.999, 0.3).ky, 2 * 1.3 / (4 + 0.9), 1e-3);
  // Square torsion constant J = 0.140577 a⁴ (Timoshenko & Goodier, Table 10: k1 = 0.141);
  // 6 digits from the series → 1e-5 relative.
  EXPECT_NEAR(Section::rectangle(2, 2, 0.3).J / 16, 0.140577, 0.140577 * 1e-5);
  // Narrow strip: J → a c³/3 (1 − 0.630 c/a).
  EXPECT_NEAR(Section::rectangle(10, 1, 0.3).J, 10.0 / 3 * (1 - 0.630 * 0.1), 1e-3 * 3.1);
  EXPECT_NEAR(Section::circle(0.1, 0.3).J, kPi * 1e-4 / 32, 1e-18);
  EXPECT_THROW(Section::tube(0.1, 0.2, 0.3), InputError);
}

TEST(TimoshenkoBeam, ParallelOrientationVectorIsRejected) {
  EXPECT_THROW(beam_local_axes(Vec3::Zero(), Vec3(1, 0, 0), Vec3(2, 0, 0)), InputError);
  EXPECT_THROW(beam_local_axes(Vec3::Zero(), Vec3::Zero(), Vec3(0, 1, 0)), InputError);
}

}  // namespace
}  // namespace stiffx::fem
