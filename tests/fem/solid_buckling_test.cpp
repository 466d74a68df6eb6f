// Linear buckling of solid (tet10) models through compute_buckling (fem/buckling.hpp with the
// solids' stress stiffness, fem/element/tet10_stress_stiffness.hpp): a slender clamped-free
// column against Euler with Engesser's shear correction (Timoshenko & Gere, "Theory of Elastic
// Stability", 2nd ed., §2.1 and §2.13, written here from the book) and its convergence with the
// mesh; CalculiX *BUCKLE on the identical mesh (ccx must run: a missing or failing ccx fails the
// test); the load factors' 1/|load| scaling.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "core/constants.hpp"
#include "core/errors.hpp"
#include "fem/buckling.hpp"
#include "fem/dof_map.hpp"
#include "fem/element/tet10.hpp"
#include "fem/io/ccx.hpp"
#include "structured_column.hpp"
#include "tests/fem/fem_test_support.hpp"

namespace stiffx::fem {
using test::kSteel;
using test::sci;
namespace {

// 50 × 75 mm section, 1 m long: slenderness L/r = 1/(0.05/√12) ≈ 69 about the weak (x) axis.
constexpr double kB = 0.05, kH = 0.075, kL = 1.0;

/// Engesser's shear-corrected Euler load of the clamped-free column about its weak axis:
/// P_e = π² E I / (2L)², I = h b³/12; 1/P = 1/P_e + 1/(κ G A), κ = 10(1+ν)/(12+11ν) (Cowper).
double engesser_cantilever_load() {
  const double I = kH * kB * kB * kB / 12, A = kB * kH, nu = kSteel.nu;
  const double Pe = kPi * kPi * kSteel.E * I / (4 * kL * kL);
  const double kappa = 10 * (1 + nu) / (12 + 11 * nu);
  return 1.0 / (1.0 / Pe + 1.0 / (kappa * kSteel.G * A));
}

std::vector<double> stiffx_factors(const testing::StructuredColumn& c, int n_modes, double scale,
                                   int* n_dofs = nullptr) {
  BucklingLoad load;
  load.nodal = scale * c.load;
  BucklingOptions o;
  o.n_modes = n_modes;
  o.platform_tangent = false;
  BucklingData d;
  compute_buckling(c.model, load, o, d);
  if (n_dofs) *n_dofs = d.statics.n_reduced_dofs;
  return d.load_factors;
}

/// The initial-displacement matrix K_1(u) of a tet10 model (full dofs, dense): the part of the
/// total-Lagrangian tangent ∂²Π(u) = ∫ ∂Eᵀ D ∂E + S : ∂²E that is linear in u besides K_σ,
/// K_1(δ₁, δ₂) = ∫ ε(δ₁) : D : η(u, δ₂) + η(u, δ₁) : D : ε(δ₂), η(u, δ) = sym(H(u)ᵀ H(δ)),
/// on the 4-point rule. Written here from the Green–Lagrange strain, not from the element code.
MatX initial_displacement_matrix(const Model& model, const VecX& u) {
  const int n = 3 * static_cast<int>(model.nodes.size());
  MatX K1 = MatX::Zero(n, n);
  const Mat6 D = isotropic_elasticity_matrix(model.materials[0].E, model.materials[0].nu);
  const auto voigt = [](const Mat3& e) {
    Vec6 v;
    v << e(0, 0), e(1, 1), e(2, 2), 2 * e(0, 1), 2 * e(1, 2), 2 * e(2, 0);
    return v;
  };
  for (const SolidElement& s : model.solids) {
    Tet10Nodes X;
    Eigen::Matrix<double, 3, 10> U;
    for (int a = 0; a < 10; ++a) {
      X.col(a) = model.nodes[s.nodes[a]].x;
      U.col(a) = u.segment<3>(3 * s.nodes[a]);
    }
    Eigen::Matrix<double, 30, 30> Ke = Eigen::Matrix<double, 30, 30>::Zero();
    for (const auto& q : tet_rule_4point()) {
      const Eigen::Matrix<double, 10, 3> dN = tet10_shape_derivatives(q.xi);
      const Mat3 J = X * dN;
      const Eigen::Matrix<double, 10, 3> G = dN * J.inverse();
      const Mat3 Hu = U * G;
      Eigen::Matrix<double, 6, 30> Be, Bn;
      for (int a = 0; a < 10; ++a)
        for (int i = 0; i < 3; ++i) {
          const Mat3 Hd = Vec3::Unit(i) * G.row(a);  // H(δ) of the unit dof (a, i)
          Be.col(3 * a + i) = voigt(0.5 * (Hd + Hd.transpose()));
          const Mat3 HtH = Hu.transpose() * Hd;
          Bn.col(3 * a + i) = voigt(0.5 * (HtH + HtH.transpose()));
        }
      Ke += q.weight * J.determinant() * (Be.transpose() * D * Bn + Bn.transpose() * D * Be);
    }
    for (int a = 0; a < 30; ++a)
      for (int b = 0; b < 30; ++b)
        K1(3 * s.nodes[a / 3] + a % 3, 3 * s.nodes[b / 3] + b % 3) += Ke(a, b);
  }
  return K1;
}

/// Lowest positive λ of (K + λ G) φ = 0 (dense: L⁻¹(−G)L⁻ᵀ, K = LLᵀ), ascending.
std::vector<double> dense_factors(const MatX& K, const MatX& G, int n_modes) {
  const Eigen::LLT<MatX> llt(K);
  const MatX Li = llt.matrixL().solve(MatX::Identity(K.rows(), K.cols()));
  const MatX M = -Li * G * Li.transpose();
  const Eigen::SelfAdjointEigenSolver<MatX> es(0.5 * (M + M.transpose()), Eigen::EigenvaluesOnly);
  std::vector<double> out;
  for (int i = static_cast<int>(K.rows()) - 1; i >= 0 && static_cast<int>(out.size()) < n_modes;
       --i)
    if (es.eigenvalues()(i) > 0) out.push_back(1.0 / es.eigenvalues()(i));
  return out;
}

TEST(SolidBuckling, Tet10CantileverColumnConvergesToEulerWithShearCorrection) {
  const double P_ref = engesser_cantilever_load();
  const int meshes[3][3] = {{1, 2, 10}, {2, 3, 20}, {4, 6, 40}};
  std::vector<double> err;
  for (const auto& m : meshes) {
    const testing::StructuredColumn c =
        testing::structured_column(kB, kH, kL, m[0], m[1], m[2], kSteel);
    ASSERT_EQ(build_dof_map(c.model).n_dofs, c.load.size());
    int n = 0;
    const double P = stiffx_factors(c, 1, 1.0, &n)[0];
    err.push_back(P / P_ref - 1);
    std::printf(
        "  %2d x %d x %2d hexes (%5d tets, %6d dofs): P_cr = %.7g N, Engesser %.7g N, "
        "rel. dev %+.3e\n",
        m[0], m[1], m[2], c.n_tets, n, P, P_ref, err.back());
  }
  RecordProperty("deviation_finest", sci(err.back()));
  // The tet10 column converges from above (a stiffer discretization buckles later) ...
  EXPECT_GT(err[0], err[1]);
  EXPECT_GT(err[1], err[2]);
  // ... at about the second order in h (measured: successive differences 1.03e-2, 2.45e-3,
  // ratio 4.2 for halving h; the clamped edge singularity keeps it from the h⁴ of smooth
  // problems) ...
  EXPECT_GT((err[0] - err[1]) / (err[1] - err[2]), 3.0);
  // ... to a 3D limit above the shear-corrected beam (measured 3.9e-3 on the finest mesh,
  // Richardson limit ≈ 3.1e-3): the clamped face also holds its Poisson contraction and
  // warping, which a beam's clamp does not. There is no closed form for that gap: 5e-3 is the
  // measured value plus margin; a wrong K_σ (sign, factor, a lost stress component) is off by
  // far more.
  EXPECT_LT(std::abs(err[2]), 5e-3);
}

TEST(SolidBuckling, LoadFactorsScaleAsTheInverseOfTheLoad) {
  const testing::StructuredColumn c = testing::structured_column(kB, kH, kL, 1, 2, 10, kSteel);
  const std::vector<double> l1 = stiffx_factors(c, 3, 1.0), l3c = stiffx_factors(c, 3, 3.0);
  ASSERT_EQ(l1.size(), l3c.size());
  double dev = 0;
  for (std::size_t i = 0; i < l1.size(); ++i) dev = std::max(dev, std::abs(3 * l3c[i] / l1[i] - 1));
  std::printf("  max |3 lambda(3P) / lambda(P) - 1| = %.3e\n", dev);
  for (std::size_t i = 0; i < l1.size(); ++i)
    // K_G is linear in u, u linear in the load: exact up to the Lanczos tolerance (1e-12).
    EXPECT_NEAR(3 * l3c[i], l1[i], 1e-10 * l1[i]) << "mode " << i + 1;
}

/// ccx *BUCKLE's factors for `c` under `scale` × its tip load, rescaled to the unit load.
std::vector<double> ccx_factors(const testing::StructuredColumn& c, int n_modes, double scale,
                                const std::string& name, double* seconds = nullptr) {
  const std::string dir = ::testing::TempDir() + "stiffx_ccx_buckle";
  ::mkdir(dir.c_str(), 0755);
  const std::string inp = dir + "/" + name + ".inp";
  CcxDeckOptions deck;
  deck.buckle_modes = n_modes;
  std::vector<std::pair<int, Wrench>> loads = c.tip_loads;
  for (auto& l : loads) l.second *= scale;
  write_ccx_deck(c.model, {{"tip", loads}}, inp, deck);
  const CcxRun run = run_ccx(inp, 1);
  if (seconds) *seconds = run.wall_seconds;
  std::vector<double> f = read_ccx_dat_buckling_factors(run.dat_path);
  for (double& x : f) x *= scale;
  return f;
}

double max_relative_deviation(const std::vector<double>& a, const std::vector<double>& ref, int n) {
  double dev = 0;
  for (int i = 0; i < n; ++i) dev = std::max(dev, std::abs(a[i] - ref[i]) / ref[i]);
  return dev;
}

// ccx 2.20 (arpackbu.c) starts its shift-invert Lanczos in ARPACK's buckling mode at σ = 1:
// with factors λ ~ 4e5 every ν = λ/(λ − σ) lies within 3e-6 of 1, and λ = σν/(ν − 1) loses
// about five digits (the log shows "sigma=1.000000" and no second shift). Its factors under a
// 1 N load are therefore off by up to ~3e-4 (measured: 2e-5 to 3e-4, both signs, mesh- and
// mode-dependent; the *BUCKLE accuracy field does not change them). The comparison is made with
// the load scaled so that λ_ccx ≈ 50 (scale from Engesser's estimate, not from stiffx's
// result), where σ = 1 is a good shift; λ is rescaled to the unit load (linearity, tested
// above).
TEST(SolidBuckling, Tet10ColumnFactorsEqualCalculixBuckleOnTheSameMesh) {
  const testing::StructuredColumn c = testing::structured_column(kB, kH, kL, 2, 3, 20, kSteel);
  const int n_modes = 4;
  const std::vector<double> ours = stiffx_factors(c, n_modes, 1.0);
  double seconds = 0;
  const std::vector<double> ccx =
      ccx_factors(c, n_modes, engesser_cantilever_load() / 50, "column_buckle", &seconds);
  const std::vector<double> ccx_unit = ccx_factors(c, n_modes, 1.0, "column_buckle_unit");
  ASSERT_GE(ccx.size(), static_cast<std::size_t>(n_modes));
  for (int i = 0; i < n_modes; ++i)
    std::printf("  mode %d: stiffx %.10g, ccx %.7e (1 N load: %.7e)\n", i + 1, ours[i], ccx[i],
                ccx_unit[i]);
  const double dev = max_relative_deviation(ours, ccx, n_modes);
  const double dev_unit = max_relative_deviation(ours, ccx_unit, n_modes);
  std::printf(
      "  max |lambda - lambda_ccx| / lambda_ccx = %.3e (1 N load in ccx: %.3e; ccx %.2f s)\n", dev,
      dev_unit, seconds);
  RecordProperty("deviation", sci(dev));
  RecordProperty("deviation_ccx_unit_load", sci(dev_unit));
  // ccx prints the factor in E14.7 (5e-8 relative); both stress recoveries are σ = D B u at the
  // same 4 points (e_c3d.f: K_σ from stx at the integration points), the statics agree.
  EXPECT_LT(dev, 1e-6);
  // The documented σ = 1 loss of ccx (above): well above its print precision, below 1e-3.
  EXPECT_LT(dev_unit, 1e-3);
}

// The deviation is not ccx adding the initial-displacement matrix K_1(u) (a total-Lagrangian
// tangent at the prebuckling state): that variant moves the factors by 3e-5 to 8e-4 on this
// mesh, ccx by less than 1e-6 from the K_σ-only factors.
TEST(SolidBuckling, CalculixBuckleHasNoInitialDisplacementTerms) {
  const testing::StructuredColumn c = testing::structured_column(kB, kH, kL, 1, 2, 10, kSteel);
  const int n_modes = 4;
  BucklingLoad load;
  load.nodal = c.load;
  BucklingOptions o;
  o.n_modes = n_modes;
  o.platform_tangent = false;
  BucklingData d;
  compute_buckling(c.model, load, o, d);
  const SparseMatrix& T = d.statics.reduction.T;
  const MatX K1 = MatX(T.transpose()) * initial_displacement_matrix(c.model, d.u) * MatX(T);
  const std::vector<double> with_k1 = dense_factors(MatX(d.K), MatX(d.K_G) + K1, n_modes);
  const std::vector<double> dense = dense_factors(MatX(d.K), MatX(d.K_G), n_modes);
  const std::vector<double> ccx =
      ccx_factors(c, n_modes, engesser_cantilever_load() / 50, "column_buckle_coarse");
  for (int i = 0; i < n_modes; ++i)
    std::printf("  mode %d: K_sigma %.10g (dense %.10g), K_sigma + K_1 %.10g, ccx %.7e\n", i + 1,
                d.load_factors[i], dense[i], with_k1[i], ccx[i]);
  // Lanczos against the dense solve of the same pencil: both converged to ~1e-12.
  EXPECT_LT(max_relative_deviation(d.load_factors, dense, n_modes), 1e-9);
  EXPECT_LT(max_relative_deviation(d.load_factors, ccx, n_modes), 1e-6);
  EXPECT_GT(max_relative_deviation(with_k1, ccx, n_modes), 1e-5);
}

// The tip load through a coupling of the top face to a 6-DOF reference node at its centre,
// RBE2 and RBE3 (both exported as *EQUATION rows), against ccx. ccx linearizes its MPCs in the
// buckling step (*EQUATION; *RIGID BODY gives the same factors to 1e-7, tried by hand), so it
// has no second-order arm terms. stiffx's RBE2 arm terms (fem/buckling.hpp) act here through
// the in-plane forces by which the rigid face holds the top's Poisson expansion (self-
// equilibrated, Σ F_s·d_s ≠ 0): a linearized MPC leaves them fixed in direction while the body
// rotates. Measured: without the arm terms stiffx equals ccx to 1.1e-7; with them the factors
// rise by up to 1.0e-2 (λ₁ by 0.87%), and λ₁ lands 1.5e-5 above the free top face's (nodal
// load, no coupling), as a slightly stiffer end should; without them it would sit 0.86% below.
TEST(SolidBuckling, Tet10ColumnWithCoupledTipEqualsCalculixUpToTheRigidArmTerms) {
  const testing::StructuredColumn c0 = testing::structured_column(kB, kH, kL, 2, 3, 20, kSteel);
  for (const bool rigid : {true, false}) {
    testing::StructuredColumn c = c0;
    const int r = c.model.add_node(Vec3(kB / 2, kH / 2, kL), 6);
    std::vector<int> top;
    for (int n = 0; n < r; ++n)
      if (c.model.nodes[n].x.z() > kL * (1 - 1e-12)) top.push_back(n);
    if (rigid)
      c.model.add_rigid_coupling({"tip", r, top});
    else
      c.model.add_distributing_coupling({"tip", r, top, {}});
    BucklingLoad load;
    load.reference_node = r;
    load.reference_wrench << 0, 0, -1, 0, 0, 0;
    BucklingOptions o;
    o.n_modes = 4;
    o.platform_tangent = false;
    BucklingData d;
    compute_buckling(c.model, load, o, d);
    o.rigid_offset_terms = false;
    BucklingData d0;
    compute_buckling(c.model, load, o, d0);
    const double scale = engesser_cantilever_load() / 50;
    const std::string dir = ::testing::TempDir() + "stiffx_ccx_buckle";
    ::mkdir(dir.c_str(), 0755);
    const std::string inp = dir + (rigid ? "/column_rbe2.inp" : "/column_rbe3.inp");
    CcxDeckOptions deck;
    deck.buckle_modes = 4;
    deck.rigid_style = CcxRigidStyle::equation;
    write_ccx_deck(c.model, {{"tip", {{r, scale * load.reference_wrench}}}}, inp, deck);
    std::vector<double> ccx = read_ccx_dat_buckling_factors(run_ccx(inp, 1).dat_path);
    for (double& x : ccx) x *= scale;
    const double dev = max_relative_deviation(d.load_factors, ccx, 4);
    const double dev0 = max_relative_deviation(d0.load_factors, ccx, 4);
    std::printf("  %s: lambda_1 %.10g (no arm terms %.10g), ccx %.7e; max dev %.3e (%.3e)\n",
                rigid ? "RBE2" : "RBE3", d.load_factors[0], d0.load_factors[0], ccx[0], dev, dev0);
    RecordProperty(rigid ? "deviation_rbe2" : "deviation_rbe3", sci(dev));
    RecordProperty(rigid ? "deviation_rbe2_no_arm_terms" : "deviation_rbe3_no_arm_terms",
                   sci(dev0));
    // The same pencil as ccx's: its print precision (5e-8) plus margin.
    EXPECT_LT(dev0, 1e-6);
    if (rigid) {
      // The arm terms' share (measured 1.02e-2, see above).
      EXPECT_GT(dev, 5e-3);
      EXPECT_LT(dev, 2e-2);
      const double free_top = stiffx_factors(c0, 1, 1.0)[0];
      EXPECT_NEAR(d.load_factors[0], free_top, 1e-4 * free_top);
    } else {
      EXPECT_LT(dev, 1e-6);  // RBE3 has no arm terms: the same pencil
    }
  }
}

TEST(SolidBuckling, BuckleDeckTakesExactlyOneLoadCaseAndTheReaderNeedsTheTable) {
  const testing::StructuredColumn c = testing::structured_column(kB, kH, kL, 1, 1, 2, kSteel);
  const std::string dir = ::testing::TempDir() + "stiffx_ccx_buckle";
  ::mkdir(dir.c_str(), 0755);
  CcxDeckOptions deck;
  deck.buckle_modes = 2;
  EXPECT_THROW(write_ccx_deck(c.model, {}, dir + "/none.inp", deck), InputError);
  EXPECT_THROW(
      write_ccx_deck(c.model, {{"a", c.tip_loads}, {"b", c.tip_loads}}, dir + "/two.inp", deck),
      InputError);
  // A .dat without the buckling table (a static step's) is refused by name.
  const std::string dat = dir + "/static_only.dat";
  {
    std::ofstream os(dat);
    os << "\n displacements (vx,vy,vz) for set NALLMODEL and time  0.1000000E+01\n\n"
       << "         1  0.000000E+00  0.000000E+00  0.000000E+00\n";
  }
  EXPECT_THROW(read_ccx_dat_buckling_factors(dat), InputError);
  // The layout ccx 2.20 prints (copied from a run): heading, blank lines, "mode factor" rows.
  {
    std::ofstream os(dat);
    os << "\n     B U C K L I N G   F A C T O R   O U T P U T\n\n MODE NO       BUCKLING\n"
       << "                FACTOR\n\n      1   0.7297422E+06\n      2   0.7297493E+06\n";
  }
  EXPECT_EQ(read_ccx_dat_buckling_factors(dat), (std::vector<double>{0.7297422e6, 0.7297493e6}));
}

}  // namespace
}  // namespace stiffx::fem
