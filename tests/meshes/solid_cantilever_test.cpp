// Solid round cantilever on real gmsh tet10 meshes: the clamped-end (Poisson restraint)
// deviation from the Timoshenko closed form shrinks as L/D grows. The convergence study is in
// solid_convergence_heavy_test.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "fem/platform_stiffness.hpp"
#include "solid_fixture.hpp"

namespace stiffx {
namespace {

using namespace testing_solid;

TEST(SolidCantilever, ClampedEndDeviationFromTimoshenkoShrinksAsLengthOverDiameterGrows) {
  // The built-in end also stops the Poisson contraction of the section (and its warping), a
  // local stiffening over ~one diameter that beam theory omits. Its share of the tip deflection
  // falls as L/D grows.
  const double D = 0.02;
  double previous = 0;
  for (double ratio : {3.0, 6.0, 12.0}) {
    const double L = ratio * D;
    const Level l = solve_level(L, D, 0.006);
    const double dev = l.C(0, 0) / timoshenko_tip_compliance(L, D)(0, 0) - 1;
    std::printf("  L/D = %4.1f  dofs %6d  deviation of tip deflection %+.4f\n", ratio, l.n_dofs,
                dev);
    EXPECT_LT(dev, 0.0);
    if (previous != 0) {
      EXPECT_LT(std::abs(dev), 0.7 * std::abs(previous));
      // An end effect of fixed length scale (~D) makes dev ∝ D/L: doubling L/D halves it
      // (within 25%, the mesh and the shear share vary slightly with L).
      EXPECT_NEAR(dev / previous, 0.5, 0.125);
    }
    previous = dev;
  }
}

}  // namespace
}  // namespace stiffx
