// Solid round cantilever on real gmsh tet10 meshes against the Timoshenko closed form at 4 mesh
// levels: observed order of convergence, Richardson extrapolation with its GCI. Heavy (≈5 s in
// Release, ~1 min under ASan): label `heavy`, skipped when STIFFX_SKIP_HEAVY is set.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "solid_fixture.hpp"

namespace stiffx {
namespace {

using namespace testing_solid;

TEST(SolidCantilever, TipDeflectionAndRotationConvergeToTimoshenkoWithObservedOrderAndGci) {
  if (std::getenv("STIFFX_SKIP_HEAVY")) GTEST_SKIP() << "STIFFX_SKIP_HEAVY is set";
  const double D = 0.02, L = 0.2;  // L/D = 10
  const Mat6 C_exact = timoshenko_tip_compliance(L, D);
  // 4 levels, coarse → fine; the finest has a few thousand dofs.
  const double hs[4] = {0.012, 0.0085, 0.006, 0.0042};
  std::vector<Level> lv;
  for (double h : hs) lv.push_back(solve_level(L, D, h));
  std::printf(
      "  level  h_eff[mm]   dofs   dev(C_xx)   dev(C_x,thy)  dev(C_thy)  dev(C_zz)  dev(C_thz)\n");
  for (const Level& l : lv) {
    auto dev = [&](int i, int j) { return l.C(i, j) / C_exact(i, j) - 1; };
    std::printf("  %6.2f %9.3f %7d %+10.3e %+12.3e %+11.3e %+10.3e %+10.3e\n", l.h * 1e3,
                l.h_eff * 1e3, l.n_dofs, dev(0, 0), dev(0, 4), dev(4, 4), dev(2, 2), dev(5, 5));
  }
  ASSERT_LT(lv.back().n_dofs, 40000);
  // Force-loaded tip deflection C_xx and moment-loaded rotation C_θyθy.
  for (auto [i, j] : {std::pair{0, 0}, std::pair{4, 4}, std::pair{0, 4}}) {
    const Richardson r = richardson(lv[3].h_eff, lv[2].h_eff, lv[1].h_eff, lv[3].C(i, j),
                                    lv[2].C(i, j), lv[1].C(i, j));
    const double dev_extrap = r.f_extrapolated / C_exact(i, j) - 1;
    std::printf(
        "  C(%d,%d): observed order p = %.2f, Richardson = %.6e (Timoshenko %.6e, dev "
        "%+.3e), GCI_fine = %.2e\n",
        i, j, r.p, r.f_extrapolated, C_exact(i, j), dev_extrap, r.gci_fine);
    // tet10 converges as h⁴ in energy for smooth solutions, but the edge where the clamped end
    // face meets the free lateral surface (and the rigid tip face's rim) carries a stress
    // singularity r^(λ−1), λ ≈ 0.6–0.7, which caps the order of energy-type outputs near 2λ ≈
    // 1.2–1.4 on quasi-uniform meshes. Measured: p ≈ 0.9–1.2. Require 0.5 < p < 4: converging,
    // and not the spurious p ≫ 4 of levels in the pre-asymptotic range.
    EXPECT_GT(r.p, 0.5);
    EXPECT_LT(r.p, 4.0);
    // The discretization error band of the finest mesh (GCI, safety factor 1.25) is below 1%.
    EXPECT_LT(r.gci_fine, 0.01);
    // The extrapolated solid is stiffer than Timoshenko by the clamped-end effect — within 3%
    // at L/D = 10 (Poisson restraint + warping restraint at the clamp; the next test shows the
    // gap is an end effect).
    EXPECT_LT(dev_extrap, 0.0);
    EXPECT_GT(dev_extrap, -0.03);
  }
  // Axial and torsion: exact for Saint-Venant away from the ends; within 2% on the finest mesh.
  EXPECT_NEAR(lv[3].C(2, 2) / C_exact(2, 2), 1.0, 0.02);
  EXPECT_NEAR(lv[3].C(5, 5) / C_exact(5, 5), 1.0, 0.02);
}

}  // namespace
}  // namespace stiffx
