// Natural frequencies of beams against closed forms (fem/modal.hpp with the Timoshenko-consistent
// beam mass, fem/element/beam_mass.hpp). References are the textbook frequency equations, written
// here from the formulas (Blevins, "Formulas for natural frequency and mode shape", tables 8-1
// and 12-1; Timoshenko 1921 for the shear beam), never from the element code.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/constants.hpp"
#include "core/errors.hpp"
#include "fem/modal.hpp"
#include "fem_test_support.hpp"

/// A deviation as text for RecordProperty (std::to_string prints 6 fixed decimals).
namespace stiffx::fem {
using test::kSteel;
using test::sci;
namespace {

/// Which dofs of every node stay free in a planar test (the others are held by supports, so
/// one family of modes is isolated).
struct Rod {
  Model model;
  std::vector<int> nodes;
};

/// A beam of n elements from the origin along x, length L; `free` lists the dofs [ux uy uz θx θy
/// θz] left free at every node; `clamp_root` clamps node 0 entirely, `pin_ends` holds uy at both
/// ends (simply supported in the x-y plane).
Rod make_rod(int n, double L, const Section& s, const std::array<bool, 6>& free, bool clamp_root,
             bool pin_ends = false) {
  Rod r;
  const int mat = r.model.add_material(kSteel);
  const int sec = r.model.add_section(s);
  const int a = r.model.add_node(Vec3::Zero());
  const int b = r.model.add_node(Vec3(L, 0, 0));
  r.nodes = r.model.add_beam_chain(a, b, n, mat, sec, Vec3::UnitY());
  for (std::size_t i = 0; i < r.nodes.size(); ++i) {
    Support sup;
    sup.name = "plane" + std::to_string(i);
    sup.node = r.nodes[i];
    for (int k = 0; k < 6; ++k) sup.fixed[k] = !free[k];
    if (clamp_root && i == 0) sup.fixed.fill(true);
    if (pin_ends && (i == 0 || i + 1 == r.nodes.size())) sup.fixed[1] = true;
    r.model.add_support(sup);
  }
  return r;
}

std::vector<double> omegas(const Model& m, int n_modes, const MassOptions& mass = {}) {
  ModalOptions o;
  o.n_modes = n_modes;
  o.mass = mass;
  ModalData d;
  compute_modes(m, o, d);
  std::vector<double> w;
  for (double l : d.omega2) w.push_back(std::sqrt(l));
  return w;
}

double max_rel_dev(const std::vector<double>& fe, const std::vector<double>& ref) {
  double dev = 0;
  for (std::size_t i = 0; i < ref.size(); ++i)
    dev = std::max(dev, std::abs(fe[i] - ref[i]) / ref[i]);
  return dev;
}

const double kL = 1.0;
// Shear-rigid circle (Euler–Bernoulli): shear areas ≤ 0.
Section eb_circle(double d) {
  const Section c = Section::circle(d, kSteel.nu);
  return Section::general(c.A, c.Iy, c.Iz, c.J, 0, 0);
}
MassOptions eb_mass() {
  MassOptions m;
  m.rotary_inertia = false;  // the Euler–Bernoulli frequency equation has none
  return m;
}

/// Cantilever bending, x-y plane: ω_k = (β_k L)² √(EI/(ρAL⁴)), cos βL cosh βL = −1.
std::vector<double> cantilever_bending(const Section& s, int n) {
  const double bl[] = {1.87510406871196, 4.69409113297418, 7.85475743823761, 10.9955407348755,
                       14.1371683910465};
  std::vector<double> w;
  for (int k = 0; k < n; ++k)
    w.push_back(bl[k] * bl[k] * std::sqrt(kSteel.E * s.Iz / (kSteel.rho * s.A)) / (kL * kL));
  return w;
}

TEST(Modal, CantileverFirstBendingFrequenciesEqualEulerBernoulliClosedForm) {
  const Section s = eb_circle(0.02);
  const Rod r = make_rod(200, kL, s, {false, true, false, false, false, true}, true);
  const std::vector<double> fe = omegas(r.model, 5, eb_mass());
  // Hermite elements with consistent mass converge as h⁴: at 200 elements mode 5 (β L = 14.1)
  // is ~1e-9 off; 1e-6 is the figure, well above both that and the 1e-14 roots' digits.
  RecordProperty("deviation", sci(max_rel_dev(fe, cantilever_bending(s, 5))));
  EXPECT_LT(max_rel_dev(fe, cantilever_bending(s, 5)), 1e-6);
}

TEST(Modal, CantileverBendingFrequencyConvergesAtFourthOrder) {
  const Section s = eb_circle(0.02);
  std::vector<double> err;
  for (int n : {4, 8, 16}) {
    const Rod r = make_rod(n, kL, s, {false, true, false, false, false, true}, true);
    err.push_back(max_rel_dev(omegas(r.model, 2, eb_mass()), cantilever_bending(s, 2)));
  }
  const double p1 = std::log2(err[0] / err[1]), p2 = std::log2(err[1] / err[2]);
  RecordProperty("order_4_8", sci(p1));
  RecordProperty("order_8_16", sci(p2));
  // Cubic Hermite + consistent mass: eigenvalue error O(h^(2(p+1−m))) = O(h⁴) (Strang & Fix §6);
  // the coarse pair is still pre-asymptotic for mode 2, hence the band.
  EXPECT_NEAR(p2, 4.0, 0.3) << "errors " << err[0] << " " << err[1] << " " << err[2];
  EXPECT_GT(p1, 3.5) << "errors " << err[0] << " " << err[1] << " " << err[2];
}

/// Fixed-free rod: ω_k = (2k − 1)π/(2L) · c, c = √(E/ρ) axial, √(GJ/(ρ I_p)) torsion.
std::vector<double> fixed_free_rod(double c, int n) {
  std::vector<double> w;
  for (int k = 1; k <= n; ++k) w.push_back((2 * k - 1) * kPi / (2 * kL) * c);
  return w;
}

TEST(Modal, AxialRodFrequenciesEqualClosedFormAndConvergeAtSecondOrder) {
  const Section s = Section::circle(0.02, kSteel.nu);
  const double c = std::sqrt(kSteel.E / kSteel.rho);
  const Rod fine = make_rod(2000, kL, s, {true, false, false, false, false, false}, true);
  // Linear elements, consistent mass: ω_h/ω − 1 ≈ (kh)²/24 = 6.4e-7 for mode 3 at 2000
  // elements (k = 5π/2L), under the 1e-6.
  const double dev = max_rel_dev(omegas(fine.model, 3), fixed_free_rod(c, 3));
  RecordProperty("deviation", sci(dev));
  EXPECT_LT(dev, 1e-6);
  std::vector<double> err;
  for (int n : {8, 16, 32}) {
    const Rod r = make_rod(n, kL, s, {true, false, false, false, false, false}, true);
    err.push_back(max_rel_dev(omegas(r.model, 1), fixed_free_rod(c, 1)));
  }
  RecordProperty("order", sci(std::log2(err[1] / err[2])));
  EXPECT_NEAR(std::log2(err[1] / err[2]), 2.0, 0.05);  // (kh)²/24: second order
}

TEST(Modal, TorsionalRodFrequenciesEqualClosedForm) {
  const Section s = Section::circle(0.02, kSteel.nu);  // J = I_p for a circle
  const double c = std::sqrt(kSteel.G * s.J / (kSteel.rho * (s.Iy + s.Iz)));
  const Rod r = make_rod(2000, kL, s, {false, false, false, true, false, false}, true);
  EXPECT_LT(max_rel_dev(omegas(r.model, 3), fixed_free_rod(c, 3)), 1e-6);  // as the axial rod
}

/// Simply supported Timoshenko beam in the x-y plane, lower branch for k = mπ/L: the roots x = ω²
/// of det [[κGAk² − ρAω², −κGAk], [κGAk, −(EIk² + κGA − ρIω²)]] = 0 (w = sin kx, ψ = cos kx).
std::vector<double> timoshenko_simply_supported(const Section& s, int n_modes) {
  const double E = kSteel.E, rho = kSteel.rho, I = s.Iz, A = s.A, kGA = s.ky * kSteel.G * A;
  std::vector<double> ref;
  for (int m = 1; m <= n_modes; ++m) {
    const double k = m * kPi / kL;
    const double qa = rho * A * rho * I;
    const double qb = -(kGA * k * k * rho * I + rho * A * (E * I * k * k + kGA));
    const double qc = kGA * k * k * (E * I * k * k + kGA) - kGA * kGA * k * k;
    ref.push_back(std::sqrt((-qb - std::sqrt(qb * qb - 4 * qa * qc)) / (2 * qa)));
  }
  return ref;
}

TEST(Modal, StubbySimplySupportedBeamEqualsTimoshenkoFrequencyEquation) {
  // L/h = 5: shear and rotary inertia lower ω₁ by ~10% against Euler–Bernoulli.
  const double h = 0.2;
  const Section s = Section::rectangle(h, h, kSteel.nu);
  const std::vector<double> ref = timoshenko_simply_supported(s, 3);
  // The interdependent shapes make the shear strain constant per element, so the eigenvalue
  // error is O(h²) once shear matters (not h⁴ as Euler–Bernoulli): measured below. At 1600
  // elements it is ~6e-7, under the 1e-6.
  const Rod fine = make_rod(1600, kL, s, {false, true, false, false, false, true}, false, true);
  const std::vector<double> fe = omegas(fine.model, 3);
  RecordProperty("deviation", sci(max_rel_dev(fe, ref)));
  EXPECT_LT(max_rel_dev(fe, ref), 1e-6);
  std::vector<double> err;
  for (int n : {25, 50, 100}) {
    const Rod r = make_rod(n, kL, s, {false, true, false, false, false, true}, false, true);
    err.push_back(max_rel_dev(omegas(r.model, 1), {ref[0]}));
  }
  RecordProperty("order_50_100", sci(std::log2(err[1] / err[2])));
  EXPECT_NEAR(std::log2(err[1] / err[2]), 2.0, 0.1) << err[0] << " " << err[1] << " " << err[2];
  // The correction is real: Euler–Bernoulli is ≥ 5% off already for mode 1.
  const double eb1 = kPi * kPi * std::sqrt(kSteel.E * s.Iz / (kSteel.rho * s.A)) / (kL * kL);
  EXPECT_GT((eb1 - fe[0]) / fe[0], 0.05);
}

TEST(Modal, FreeFreeBeamHasSixZeroModesThenEulerBernoulliBending) {
  const Section s = eb_circle(0.02);
  Model m;
  const int mat = m.add_material(kSteel);
  const int sec = m.add_section(s);
  const int a = m.add_node(Vec3::Zero()), b = m.add_node(Vec3(kL, 0, 0));
  m.add_beam_chain(a, b, 200, mat, sec, Vec3::UnitY());
  const double bl[] = {4.73004074486270, 7.85320462409584, 10.9956078380017};
  const double scale = std::sqrt(kSteel.E * s.Iz / (kSteel.rho * s.A)) / (kL * kL);
  ModalOptions o;
  o.n_modes = 12;
  o.mass = eb_mass();
  o.diagnose_mechanisms = false;  // deliberately free
  o.allow_zero_modes = true;
  o.shift = -std::pow(0.5 * bl[0] * bl[0] * scale, 2);  // below 0, about ω₇²/4
  ModalData d;
  compute_modes(m, o, d);
  const double w7 = bl[0] * bl[0] * scale;
  for (int i = 0; i < 6; ++i)  // ω² of a rigid-body mode is round-off of K: ≤ 1e-8 ω₇²
    EXPECT_LT(std::abs(d.omega2[i]), 1e-8 * w7 * w7) << "mode " << i + 1;
  for (int i = 6; i < 12; ++i) {
    const double ref = bl[(i - 6) / 2] * bl[(i - 6) / 2] * scale;  // y and z pairs (circle)
    EXPECT_LT(std::abs(std::sqrt(d.omega2[i]) - ref) / ref, 1e-6) << "mode " << i + 1;
  }
}

TEST(Modal, ResidualsAreAtRoundOffAndShapesMassNormalized) {
  const Section s = Section::circle(0.02, kSteel.nu);
  const Rod r = make_rod(20, kL, s, {true, true, true, true, true, true}, true);
  ModalOptions o;
  o.n_modes = 8;
  ModalData d;
  compute_modes(r.model, o, d);
  for (int i = 0; i < o.n_modes; ++i) {
    EXPECT_LT(d.residual[i], 1e-12);  // backward-stable factor, converged Lanczos: ~1e-15
    const VecX phi = d.shapes.col(i);
    EXPECT_NEAR(phi.dot(d.M_full * phi), 1.0, 1e-12);
  }
}

TEST(Modal, ModelWithoutMassIsRefusedNotGivenZeros) {
  Material massless = kSteel;
  massless.rho = 0;
  Model m;
  const int mat = m.add_material(massless);
  const int sec = m.add_section(Section::circle(0.02, kSteel.nu));
  const int a = m.add_node(Vec3::Zero()), b = m.add_node(Vec3(kL, 0, 0));
  m.add_beam_chain(a, b, 4, mat, sec, Vec3::UnitY());
  m.add_clamp("root", a);
  ModalData d;
  EXPECT_THROW(compute_modes(m, ModalOptions{}, d), InputError);
}

TEST(Modal, MechanismIsRefusedByName) {
  Model m;
  const int mat = m.add_material(kSteel);
  const int sec = m.add_section(Section::circle(0.02, kSteel.nu));
  const int a = m.add_node(Vec3::Zero()), b = m.add_node(Vec3(kL, 0, 0));
  m.add_beam_chain(a, b, 4, mat, sec, Vec3::UnitY());  // no support: six rigid-body modes
  ModalData d;
  EXPECT_THROW(compute_modes(m, ModalOptions{}, d), SingularStiffness);
}

}  // namespace
}  // namespace stiffx::fem

namespace stiffx::fem {
namespace {
TEST(Modal, CondensationOntoMassiveDofsEqualsLanczos) {
  // Two algorithms on one model: exact condensation (dense) and shift-invert Lanczos.
  const Rod r = make_rod(30, kL, Section::circle(0.02, kSteel.nu),
                         {true, true, true, true, true, true}, true);
  ModalOptions dense, lanczos;
  dense.n_modes = lanczos.n_modes = 8;
  dense.dense_max_massive_dofs = 1000;  // force the condensation (180 massive dofs)
  lanczos.dense_max_massive_dofs = 0;
  ModalData a, b;
  compute_modes(r.model, dense, a);
  compute_modes(r.model, lanczos, b);
  ASSERT_TRUE(a.dense_condensation);
  ASSERT_FALSE(b.dense_condensation);
  // The condensation inverts the 180×180 flexibility block: its error is ~cond(K)·ε, with
  // cond(K) ~ 1e7 for this clamped rod (measured: 3e-10 … 2e-9), hence 1e-8; Lanczos itself is at
  // the round-off of its residual (ResidualsAreAtRoundOff…).
  for (int i = 0; i < 8; ++i)
    EXPECT_NEAR(a.omega2[i], b.omega2[i], 1e-8 * b.omega2[i]) << "mode " << i + 1;
}
}  // namespace
}  // namespace stiffx::fem

namespace stiffx::fem {
namespace {
// The Sturm count (fem/modal.hpp): the inertia of K − σM counts the eigenvalues below σ
// (Sylvester's law), independently of the Lanczos run that found them.

/// A planar cantilever (uy, θz free): bending modes only, all simple (no degenerate pairs).
Rod planar_cantilever() {
  return make_rod(40, kL, eb_circle(0.02), {false, true, false, false, false, true}, true);
}

TEST(Modal, SturmCountEqualsTheModesFoundOnAPlanarCantilever) {
  const Rod r = planar_cantilever();
  ModalOptions o;
  o.n_modes = 6;
  ModalData d;
  compute_modes(r.model, o, d);
  ASSERT_TRUE(d.sturm.computed);
  EXPECT_TRUE(d.sturm.passed());
  EXPECT_EQ(d.sturm.negative, 6);
  EXPECT_EQ(d.sturm.found, 6);
  EXPECT_EQ(d.sturm.zero, 0);
  EXPECT_NEAR(d.sturm.sigma, d.omega2[5] * (1 + o.sturm_margin), 1e-12 * d.omega2[5]);
  // σ between modes 3 and 4 (the closed-form gaps are ×2.8 apart): exactly 3 below it.
  const SturmCount mid = sturm_count(d, {d.omega2[0], d.omega2[1], d.omega2[2]}, 0.5);
  EXPECT_EQ(mid.negative, 3);
  EXPECT_TRUE(mid.passed());
}

TEST(Modal, SturmCountFailsWhenAFoundModeIsDropped) {
  const Rod r = planar_cantilever();
  ModalOptions o;
  o.n_modes = 6;
  ModalData d;
  compute_modes(r.model, o, d);
  std::vector<double> skipped = d.omega2;
  skipped.erase(skipped.begin() + 1);  // mode 2 "missed" by the eigen-solver
  const SturmCount s = sturm_count(d, skipped, o.sturm_margin);
  EXPECT_EQ(s.negative, 6);
  EXPECT_EQ(s.found, 5);
  EXPECT_TRUE(s.missed);
  EXPECT_FALSE(s.passed());
  // The failure compute_modes raises names the counts.
  try {
    check_sturm(s);
    ADD_FAILURE() << "no SolverError";
  } catch (const SolverError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("has 6 negative pivots"), std::string::npos) << what;
    EXPECT_NE(what.find("but 5 modes were found"), std::string::npos) << what;
    EXPECT_NE(what.find("1 mode(s) missed"), std::string::npos) << what;
  }
}

TEST(Modal, SturmCountAcceptsADegeneratePairCutByTheModeCountAndReportsThePartner) {
  // A round clamped rod: bending in y and z are one exactly degenerate pair. Asking for 1 mode
  // cuts it: 2 eigenvalues below σ, 1 found, and the count at λ_1 (1 − margin) finds none
  // missing below, so the run passes and names the partner.
  const Rod r = make_rod(20, kL, Section::circle(0.02, kSteel.nu),
                         {true, true, true, true, true, true}, true);
  ModalOptions o;
  o.n_modes = 1;
  ModalData d;
  compute_modes(r.model, o, d);
  EXPECT_TRUE(d.sturm.passed());
  EXPECT_EQ(d.sturm.negative, 2);
  EXPECT_EQ(d.sturm.cut_cluster_partners, 1);
}

TEST(Modal, RelativeResidualsAreReportedAndBoundTheEigenvalueErrorAgainstADenseSolve) {
  const Rod r = make_rod(8, kL, eb_circle(0.02), {false, true, false, false, false, true}, true);
  ModalOptions o;
  o.n_modes = 6;
  ModalData d;
  compute_modes(r.model, o, d);
  // Second algorithm: the dense generalized eigen-solve of the same reduced K and M (16 dofs), in
  // long double: its error ~ε_80 · λ_max/λ_1 ≈ 1e-19 · 1e6 stays far below the residuals (in
  // double the dense solve itself is off by 3e-11 for mode 1, ten times its ρ).
  using MatL = Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>;
  const MatL K = MatX(full_from_upper(d.assembly.K)).cast<long double>();
  const MatL M = MatX(d.M_reduced).cast<long double>();
  const Eigen::GeneralizedSelfAdjointEigenSolver<MatL> dense(K, M);
  for (int i = 0; i < 6; ++i) {
    const long double ref = dense.eigenvalues()(i);
    const double err = static_cast<double>(std::abs(d.omega2[i] - ref) / ref);
    RecordProperty("relative_residual_" + std::to_string(i + 1), sci(d.relative_residual[i]));
    EXPECT_GT(d.relative_residual[i], 0.0);
    RecordProperty("eigenvalue_error_" + std::to_string(i + 1), sci(err));
    EXPECT_LT(d.relative_residual[i], 1e-10);  // converged Lanczos: measured 6e-16 … 2.5e-12
    // |λ − λ_ref| / λ ≤ ρ (measured 0.3–0.9 ρ), plus the 1e-14 λ's own rounding can add.
    EXPECT_LE(err, d.relative_residual[i] + 1e-14) << "mode " << i + 1;
  }
}

TEST(Modal, RelativeResidualAboveTheGateIsASolverError) {
  const Rod r = planar_cantilever();
  ModalOptions o;
  o.n_modes = 3;
  o.relative_residual_tolerance = 1e-30;  // below round-off: no mode can pass
  ModalData d;
  EXPECT_THROW(compute_modes(r.model, o, d), SolverError);
}
}  // namespace
}  // namespace stiffx::fem
