// The limbs' intensities under an applied wrench (analytic/limb_loads.hpp): the elastic
// distribution, checked on a redundant (7-leg) platform against K⁻¹ computed here.
#include "analytic/limb_loads.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "analytic/screw.hpp"
#include "core/constants.hpp"
#include "core/errors.hpp"
#include "core/spatial.hpp"
#include "limb_builders.hpp"

namespace stiffx::analytic {
using test::joint;
using test::sps_leg;
namespace {

/// cases/stewart_6sps.yaml at home (m), and a seventh leg across the hexagons.
const Vec3 kBase[7] = {{0.4829629, -0.1294095, 0},
                       {0.4829629, 0.1294095, 0},
                       {-0.1294095, 0.4829629, 0},
                       {-0.3535534, 0.3535534, 0},
                       {-0.3535534, -0.3535534, 0},
                       {-0.1294095, -0.4829629, 0},
                       {0.45, 0.3, 0}};
const Vec3 kPlatform[7] = {{0.2121320, -0.2121320, 0.6},
                           {0.2121320, 0.2121320, 0.6},
                           {0.0776457, 0.2897777, 0.6},
                           {-0.2897777, 0.0776457, 0.6},
                           {-0.2897777, -0.0776457, 0.6},
                           {0.0776457, -0.2897777, 0.6},
                           {-0.1, 0.25, 0.6}};

TEST(LimbLoads, RedundantPlatformSharesTheLoadByStiffnessNotByPseudoInverse) {
  // Seven S-P-S legs (one redundant), stiffnesses spread by 4×: t_i = k_i s_iᵀ K⁻¹ w with
  // K = Σ k_i s_i s_iᵀ, computed here from the leg lines alone.
  ScrewModel model;
  model.reference_point = Vec3(0.01, 0.02, 0.6);
  MatX S(6, 7);
  VecX k(7);
  for (int i = 0; i < 7; ++i) {
    const Vec3 B = kBase[static_cast<std::size_t>(i)], A = kPlatform[static_cast<std::size_t>(i)];
    k[i] = 1e7 * (1 + 0.5 * i);
    model.limbs.push_back(sps_leg("leg" + std::to_string(i + 1), B, A, k[i]));
    S.col(i) = wrench_along_line(A, A - B, 0, model.reference_point);
  }
  const Wrench w = (Wrench() << 200, -100, -1000, 30, 20, -40).finished();
  const LimbLoads loads = compute_limb_loads(model, w);
  const Mat6 K = S * k.asDiagonal() * S.transpose();
  const VecX t = k.asDiagonal() * (S.transpose() * K.ldlt().solve(w));
  Wrench sum = Wrench::Zero();
  double err = 0;
  for (int i = 0; i < 7; ++i) {
    sum += loads.limb_wrenches[static_cast<std::size_t>(i)];
    err =
        std::max(err, (loads.limb_wrenches[static_cast<std::size_t>(i)] - t[i] * S.col(i)).norm());
  }
  std::printf("[ measured ] redundant: |sum - w| %.2e, max |w_L - t s| %.2e (relative to |w|)\n",
              (sum - w).norm() / w.norm(), err / w.norm());
  // Round-off of a 6×6 solve with cond(K) ~ 1e2 on forces of ~1e3 N: 1e-9 relative is safe.
  EXPECT_LT((sum - w).norm(), 1e-9 * w.norm());
  EXPECT_LT(err, 1e-9 * w.norm());
  // The minimum-norm (pseudo-inverse) split would differ: the legs are not equally stiff.
  const VecX t_pinv = S.completeOrthogonalDecomposition().solve(w);
  EXPECT_GT((t - t_pinv).norm(), 1e-3 * t.norm());
}

TEST(LimbLoads, NonFiniteWrenchIsRefused) {
  ScrewModel model;
  model.limbs.push_back(sps_leg("leg", Vec3(0.5, 0, 0), Vec3(0.3, 0, 0.6), 1e7));
  Wrench w = Wrench::Zero();
  w[0] = std::nan("");
  EXPECT_THROW(compute_limb_loads(model, w), InputError);
}

}  // namespace
}  // namespace stiffx::analytic
