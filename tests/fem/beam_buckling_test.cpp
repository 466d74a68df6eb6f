// Linear buckling of columns (fem/buckling.hpp with fem/element/beam_geometric_stiffness.hpp)
// against closed forms written here from the textbooks (Timoshenko & Gere, "Theory of Elastic
// Stability", 2nd ed., §2.1–2.3, §2.8 and §2.13 (Engesser); Bažant & Cedolin §1.2 for the
// two-link column), never from the element code.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "core/constants.hpp"
#include "core/errors.hpp"
#include "fem/buckling.hpp"
#include "tests/fem/fem_test_support.hpp"

namespace stiffx::fem {
using test::kSteel;
using test::sci;
namespace {

const double kL = 1.0;

/// Shear-rigid (Euler–Bernoulli) section of a solid circle of diameter d.
Section eb_circle(double d) {
  const Section c = Section::circle(d, kSteel.nu);
  return Section::general(c.A, c.Iy, c.Iz, c.J, 0, 0);
}

/// A column along x in the x-y plane, with given segments (length, section, elements); uz, θx
/// and θy held at every node (one family of modes). `pinned`: ux, uy held at x = 0, uy at the
/// top; else clamped at x = 0 and free at the top. Axial load P = 1 N compression at the top.
struct Column {
  Model model;
  std::vector<int> nodes;
  BucklingLoad load;
};

struct Segment {
  double length;
  Section section;
  int n_elements;
};

Column make_column(const std::vector<Segment>& segments, bool pinned) {
  Column c;
  const int mat = c.model.add_material(kSteel);
  double x = 0;
  c.nodes.push_back(c.model.add_node(Vec3::Zero()));
  for (const Segment& s : segments) {
    x += s.length;
    const int sec = c.model.add_section(s.section);
    const int end = c.model.add_node(Vec3(x, 0, 0));
    const std::vector<int> chain =
        c.model.add_beam_chain(c.nodes.back(), end, s.n_elements, mat, sec, Vec3::UnitY());
    c.nodes.insert(c.nodes.end(), chain.begin() + 1, chain.end());
  }
  for (std::size_t i = 0; i < c.nodes.size(); ++i) {
    Support sup;
    sup.name = "plane" + std::to_string(i);
    sup.node = c.nodes[i];
    sup.fixed = {false, false, true, true, true, false};
    if (i == 0)
      sup.fixed = pinned ? std::array<bool, 6>{true, true, true, true, true, false}
                         : std::array<bool, 6>{true, true, true, true, true, true};
    if (pinned && i + 1 == c.nodes.size()) sup.fixed[1] = true;
    c.model.add_support(sup);
  }
  c.load.nodal = VecX::Zero(build_dof_map(c.model).n_dofs);
  c.load.nodal(build_dof_map(c.model).dof(c.nodes.back(), 0)) = -1.0;
  return c;
}

double first_load_factor(const Column& c, int n_modes = 1) {
  BucklingOptions o;
  o.n_modes = n_modes;
  BucklingData d;
  compute_buckling(c.model, c.load, o, d);
  return d.load_factors.at(0);
}

TEST(BeamBuckling, OneHermiteElementPinnedColumnGivesExactly12EIOverL2) {
  const Section s = eb_circle(0.02);
  const double fe = first_load_factor(make_column({{kL, s, 1}}, true));
  const double ref = 12 * kSteel.E * s.Iz / (kL * kL);
  const double dev = std::abs(fe - ref) / ref;
  RecordProperty("deviation", sci(dev));
  // A 3-dof generalized eigenproblem solved by Lanczos to tol 1e-12: only round-off remains.
  EXPECT_LT(dev, 1e-10);
}

TEST(BeamBuckling, TwoHermiteElementsPinnedColumnIs0752PercentAboveEuler) {
  const Section s = eb_circle(0.02);
  const double fe = first_load_factor(make_column({{kL, s, 2}}, true));
  // The symmetric half (θ at the pin, v at mid-span, l = L/2) with the textbook Hermite
  // matrices gives det = 12 − 5.2ρ + 0.15ρ², ρ = P l²/EI: ρ = (5.2 − √19.84)/0.3.
  const double rho = (5.2 - std::sqrt(19.84)) / 0.3;
  const double EI = kSteel.E * s.Iz;
  const double ref = rho * EI / (0.25 * kL * kL);
  const double euler = kPi * kPi * EI / (kL * kL);
  RecordProperty("over_euler", sci(fe / euler - 1));
  EXPECT_LT(std::abs(fe - ref) / ref, 1e-10);  // round-off only, as above
  EXPECT_NEAR(fe / euler - 1, 0.00752, 5e-6);  // the +0.752% of the brief, to its last digit
}

TEST(BeamBuckling, FineTimoshenkoMeshConvergesToEngesserShearCorrectedEuler) {
  // A stubby rod (L/d = 5): P_E/κGA = 0.072, so the shear correction is 7% and well resolved.
  const Section s = Section::circle(0.2, kSteel.nu);
  const double EI = kSteel.E * s.Iz, kGA = s.ky * kSteel.G * s.A;
  const double PE = kPi * kPi * EI / (kL * kL);
  const double ref = PE / (1 + PE / kGA);
  std::vector<double> dev;
  for (int n : {64, 128, 256, 512}) {
    const double fe = first_load_factor(make_column({{kL, s, n}}, true));
    dev.push_back((fe - ref) / ref);
    RecordProperty("deviation_n" + std::to_string(n), sci(dev.back()));
  }
  // Rayleigh–Ritz with the element's own (interdependent) shape functions: from above, and at
  // h² (measured ratio 4.00 per halving: Φ ∝ 1/h² makes the fine elements shear-dominated, with
  // a linear + bubble interpolation). At 512 elements the error is 2e-7, under the 1e-6 asked.
  for (std::size_t i = 0; i < dev.size(); ++i) EXPECT_GT(dev[i], 0);
  for (std::size_t i = 1; i < dev.size(); ++i) EXPECT_NEAR(dev[i - 1] / dev[i], 4.0, 0.05);
  EXPECT_LT(dev.back(), 1e-6);
}

TEST(BeamBuckling, CantileverConvergesToPiSquaredEIOver4L2) {
  const Section s = eb_circle(0.02);
  const double ref = kPi * kPi * kSteel.E * s.Iz / (4 * kL * kL);
  const double fe = first_load_factor(make_column({{kL, s, 32}}, false));
  const double dev = std::abs(fe - ref) / ref;
  RecordProperty("deviation", sci(dev));
  // Hermite elements converge at h⁴: 1.3e-7 at 16 elements (measured), ~8e-9 at 32.
  EXPECT_LT(dev, 3e-8);
}

/// Lowest root of g(P) = 0 by a scan for the first sign change and bisection to a relative 1e-12.
double lowest_root(const std::function<double(double)>& g, double upper) {
  const int n = 2000;
  double a = upper / n;
  for (int i = 2; i <= n; ++i) {
    double b = upper * i / n;
    if ((g(a) > 0) != (g(b) > 0)) {
      while (b - a > 1e-12 * b) {
        const double m = 0.5 * (a + b);
        ((g(a) > 0) == (g(m) > 0) ? a : b) = m;
      }
      return 0.5 * (a + b);
    }
    a = b;
  }
  ADD_FAILURE() << "no root below " << upper;
  return 0;
}

TEST(BeamBuckling, SteppedTelescopicColumnMatchesTimoshenkoGereEquation) {
  // Cylinder (tube 40/30 mm, 0.6 m) + rod (20 mm, 0.4 m), pinned-pinned, shear-rigid sections
  // (the equation is Euler–Bernoulli's; with κ = 0 the FE has no shear either).
  const Section tube = Section::tube(0.04, 0.03, kSteel.nu);
  const Section cyl = Section::general(tube.A, tube.Iy, tube.Iz, tube.J, 0, 0);
  const Section rod = eb_circle(0.02);
  const double L1 = 0.6, L2 = 0.4, EI1 = kSteel.E * cyl.Iz, EI2 = kSteel.E * rod.Iz;
  // k₂ tan k₁L₁ + k₁ tan k₂L₂ = 0 multiplied by cos k₁L₁ cos k₂L₂ (no poles), k_i² = P/EI_i.
  const auto g = [&](double P) {
    const double k1 = std::sqrt(P / EI1), k2 = std::sqrt(P / EI2);
    return k2 * std::sin(k1 * L1) * std::cos(k2 * L2) + k1 * std::sin(k2 * L2) * std::cos(k1 * L1);
  };
  const double ref = lowest_root(g, kPi * kPi * EI1 / ((L1 + L2) * (L1 + L2)));
  const double fe = first_load_factor(make_column({{L1, cyl, 2}, {L2, rod, 2}}, true));
  const double dev = std::abs(fe - ref) / ref;
  RecordProperty("deviation", sci(dev));
  EXPECT_LT(dev, 1e-3);  // the brief's 0.1% at 2 + 2 elements
}

TEST(BeamBuckling, TwoRigidLinksWithRotationalSpringsBuckleAtThreeMinusRootFiveOverTwoKOverL) {
  // Cantilevered column of two rigid links (RBE2) of length l, a rotational spring k at the base
  // and at the joint, a dead vertical load P at the top: K = k[[2, −1], [−1, 1]], K_G = −P l I.
  // Only the rigid-offset terms of fem/buckling carry P here (there is no beam).
  const double l = 0.5, k = 1e4;
  Model m;
  const int ground = m.add_node(Vec3::Zero());
  m.add_clamp("ground", ground);
  const int a1 = m.add_node(Vec3::Zero()), b1 = m.add_node(Vec3(0, l, 0));
  const int a2 = m.add_node(Vec3(0, l, 0)), c2 = m.add_node(Vec3(0, 2 * l, 0));
  m.add_connector(Connector::actuated_revolute("base", ground, a1, Vec3::UnitZ(), k));
  m.add_connector(Connector::actuated_revolute("knee", b1, a2, Vec3::UnitZ(), k));
  m.add_rigid_coupling({"link1", a1, {b1}});
  m.add_rigid_coupling({"link2", a2, {c2}});
  BucklingLoad load;
  load.nodal = VecX::Zero(build_dof_map(m).n_dofs);
  load.nodal(build_dof_map(m).dof(c2, 1)) = -1.0;
  BucklingOptions o;
  o.n_modes = 1;
  BucklingData d;
  compute_buckling(m, load, o, d);
  const double ref = (3 - std::sqrt(5.0)) / 2 * k / l;
  const double dev = std::abs(d.load_factors.at(0) - ref) / ref;
  RecordProperty("deviation", sci(dev));
  EXPECT_LT(dev, 1e-10);  // a 2-dof problem: round-off only
}

TEST(BeamBuckling, ModeEnergyNamesTheSlenderSegmentOfASteppedColumn) {
  // The rod is 16× more flexible than the tube: the first mode bends it most.
  const Section tube = Section::tube(0.04, 0.03, kSteel.nu);
  const Section rod = eb_circle(0.02);
  const Column c = make_column({{0.5, tube, 2}, {0.5, rod, 2}}, true);
  BucklingOptions o;
  o.n_modes = 2;
  BucklingData d;
  compute_buckling(c.model, c.load, o, d);
  ASSERT_FALSE(d.dominant_beam.empty());
  EXPECT_GE(d.dominant_beam[0], 2);  // beams 2, 3 are the rod
  // Energy shares of the beams sum to 1 (all strain energy is in beams here), to round-off.
  EXPECT_NEAR(d.beam_energy_fraction.col(0).sum(), 1.0, 1e-10);
}

TEST(BeamBuckling, BucklingModeWithShiftAgreesWithTheFactorOfK) {
  const Section s = eb_circle(0.02);
  const Column c = make_column({{kL, s, 16}}, true);
  BucklingOptions o;
  o.n_modes = 3;
  BucklingData d0, d1;
  compute_buckling(c.model, c.load, o, d0);
  o.shift = 0.5 * d0.load_factors[0];  // Spectra's buckling mode, factor of K + σK_G
  compute_buckling(c.model, c.load, o, d1);
  ASSERT_EQ(d0.load_factors.size(), d1.load_factors.size());
  for (std::size_t i = 0; i < d0.load_factors.size(); ++i)
    EXPECT_NEAR(d1.load_factors[i] / d0.load_factors[i], 1.0, 1e-9);  // both Lanczos to 1e-12
}

/// Lowest load factor of a fork-supported beam (v = w = θx = 0 at both ends, u = 0 at x = 0)
/// along x, n elements, under equal and opposite end moments M about local y = base y (uniform
/// bending about the strong axis of a b × h rectangle, b along y, h along z).
double lateral_torsional_load_factor(const Section& s, double L, int n, double M) {
  Model m;
  const int mat = m.add_material(kSteel);
  const int sec = m.add_section(s);
  const int a = m.add_node(Vec3::Zero()), b = m.add_node(Vec3(L, 0, 0));
  m.add_beam_chain(a, b, n, mat, sec, Vec3::UnitY());
  m.add_support({"fork_a", a, {true, true, true, true, false, false}});
  m.add_support({"fork_b", b, {false, true, true, true, false, false}});
  const DofMap dofs = build_dof_map(m);
  BucklingLoad load;
  load.nodal = VecX::Zero(dofs.n_dofs);
  load.nodal(dofs.dof(a, 4)) = -M;
  load.nodal(dofs.dof(b, 4)) = M;
  BucklingOptions o;
  o.n_modes = 2;  // the ± pair of lateral-torsional modes comes first
  BucklingData d;
  compute_buckling(m, load, o, d);
  return d.load_factors.at(0);
}

TEST(BeamBuckling, UniformMomentLateralTorsionalBucklingConvergesToPiOverLSqrtEIzGJ) {
  // The moment terms of McGuire et al. eq 9.18 carry this mode alone (N = 0): M_cr = (π/L)
  // √(E I_z G J) (Timoshenko & Gere §6.2, prebuckling deflection neglected, as linear buckling
  // does). Deep, narrow, shear-rigid section: I_y/I_z = 100.
  const Section r = Section::rectangle(0.01, 0.1, kSteel.nu);
  const Section s = Section::general(r.A, r.Iy, r.Iz, r.J, 0, 0);
  const double L = 2.0;
  const double ref = kPi / L * std::sqrt(kSteel.E * s.Iz * kSteel.G * s.J);
  std::vector<double> dev;
  for (int n : {16, 32, 64, 128}) {
    dev.push_back((lateral_torsional_load_factor(s, L, n, 1.0) - ref) / ref);
    RecordProperty("deviation_n" + std::to_string(n), sci(dev.back()));
  }
  // Converges from above at h² (the twist is interpolated linearly in eq 9.18's terms): ratio 4
  // per halving (measured 4.00), 2.5e-5 at 128 elements.
  for (std::size_t i = 1; i < dev.size(); ++i) EXPECT_NEAR(dev[i - 1] / dev[i], 4.0, 0.05);
  EXPECT_GT(dev.back(), 0);
  EXPECT_LT(dev.back(), 5e-5);
}

/// J_ν(x) by its power series (converges fast for the x ≈ 2 used here).
double bessel_j(double nu, double x) {
  double sum = 0;
  for (int m = 0; m < 40; ++m)
    sum += std::pow(-1.0, m) * std::pow(x / 2, 2 * m + nu) /
           (std::tgamma(m + 1.0) * std::tgamma(m + nu + 1));
  return sum;
}

TEST(BeamBuckling, SelfWeightCantileverBucklesAtGreenhillsLoad) {
  // Greenhill (Timoshenko & Gere §2.13): a vertical cantilever under its own weight q per length
  // buckles at q L³/EI = (3z/2)², z the first zero of J_{−1/3}. Gravity goes through
  // timoshenko_gravity_load, and N varies linearly inside every element.
  const double z = lowest_root([](double x) { return bessel_j(-1.0 / 3, x); }, 3.0);
  const Section s = eb_circle(0.02);
  Model m;
  const int mat = m.add_material(kSteel);
  const int sec = m.add_section(s);
  const int a = m.add_node(Vec3::Zero()), b = m.add_node(Vec3(0, 0, kL));
  m.add_beam_chain(a, b, 32, mat, sec, Vec3::UnitX());
  m.add_clamp("root", a);
  BucklingLoad load;
  load.gravity = Vec3(0, 0, -9.81);
  BucklingOptions o;
  o.n_modes = 2;  // a round rod: the two bending planes buckle together
  BucklingData d;
  compute_buckling(m, load, o, d);
  const double q = kSteel.rho * s.A * 9.81;
  const double ref = 2.25 * z * z * kSteel.E * s.Iz / (q * kL * kL * kL);
  const double dev = std::abs(d.load_factors.at(0) - ref) / ref;
  RecordProperty("z", sci(z));
  RecordProperty("deviation", sci(dev));
  EXPECT_NEAR(2.25 * z * z, 7.837, 5e-4);  // the textbook's 7.837
  EXPECT_LT(dev, 1e-6);                    // 32 Hermite elements; measured below
}

TEST(BeamBuckling, MechanismIsRefusedByName) {
  Column c = make_column({{kL, eb_circle(0.02), 4}}, true);
  c.model.supports[0].fixed[0] = false;  // nothing holds the column axially
  BucklingData d;
  EXPECT_THROW(compute_buckling(c.model, c.load, BucklingOptions{}, d), SingularStiffness);
}

TEST(BeamBuckling, TangentBeyondTheFirstBucklingLoadIsRefusedButItsModesAreNot) {
  Column c = make_column({{kL, eb_circle(0.02), 8}}, true);
  const double lambda = first_load_factor(c);
  c.load.nodal *= 1.5 * lambda;
  c.load.reference_node = c.nodes[c.nodes.size() / 2];
  BucklingOptions o;
  o.n_modes = 1;
  BucklingData d;
  EXPECT_THROW(compute_buckling(c.model, c.load, o, d), SolverError);
  o.platform_tangent = false;
  compute_buckling(c.model, c.load, o, d);
  EXPECT_NEAR(d.load_factors.at(0) * 1.5, 1.0, 1e-10);  // linear in the load: round-off only
}

TEST(BeamBuckling, NonPositiveDefiniteStiffnessIsRefusedNotSolved) {
  // A superelement of stiffness −2 K_beam in parallel with the column's beams: no mechanism
  // (the diagnosis counts rigid motions only), but K is indefinite; CHOLMOD's factorization of
  // the static solve refuses it before any K_G or mode is formed.
  Column c = make_column({{kL, eb_circle(0.02), 1}}, true);
  const BeamElement& b = c.model.beams[0];
  SuperElement se;
  se.name = "negative";
  se.nodes = {b.node_a, b.node_b};
  se.K_local = -2.0 * MatX(timoshenko_global_stiffness(c.model, b));
  se.x_local = {c.model.nodes[b.node_a].x, c.model.nodes[b.node_b].x};
  c.model.add_superelement(se);
  BucklingData d;
  try {
    compute_buckling(c.model, c.load, BucklingOptions{}, d);
    ADD_FAILURE() << "an indefinite K was solved";
  } catch (const SolverError& e) {
    EXPECT_NE(std::string(e.what()).find("not positive definite"), std::string::npos) << e.what();
  }
}

TEST(BeamBuckling, ZeroLoadIsRefused) {
  Column c = make_column({{kL, eb_circle(0.02), 4}}, true);
  c.load.nodal.setZero();
  BucklingData d;
  EXPECT_THROW(compute_buckling(c.model, c.load, BucklingOptions{}, d), InputError);
}

}  // namespace
}  // namespace stiffx::fem
