#include <gtest/gtest.h>

#include <random>

#include "core/errors.hpp"
#include "core/spatial.hpp"
#include "fem/solid_assembly.hpp"

namespace stiffx::fem {
namespace {

// A face of 7 nodes scattered in the plane z = 0.3 (not symmetric), reference node off the
// centroid and off the plane.
Model face_model(std::vector<double> weights = {}) {
  Model m;
  const double xy[7][2] = {{0.01, 0.0},    {0.03, 0.012},  {-0.02, 0.025}, {-0.015, -0.02},
                           {0.004, -0.03}, {0.025, -0.01}, {-0.03, 0.002}};
  DistributingCoupling c;
  c.name = "face";
  for (const auto& p : xy) c.nodes.push_back(m.add_node(Vec3(p[0], p[1], 0.3), 3));
  c.reference_node = m.add_node(Vec3(0.005, -0.004, 0.32), 6);
  c.weights = std::move(weights);
  m.distributing_couplings.push_back(c);
  return m;
}

TEST(Rbe3, ReferenceNodeFollowsEveryRigidMotionOfTheFaceExactly) {
  for (const auto& w : {std::vector<double>{}, std::vector<double>{1, 2, 0.5, 3, 1, 0.2, 4}}) {
    const Model m = face_model(w);
    const DistributingCoupling& c = m.distributing_couplings[0];
    const auto G = distributing_coupling_matrix(m, c);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int trial = 0; trial < 5; ++trial) {
      const Vec3 v(u(rng), u(rng), u(rng)), th(u(rng), u(rng), u(rng));
      const Vec3 xr = m.nodes[c.reference_node].x;
      Eigen::VectorXd uf(3 * c.nodes.size());
      for (std::size_t i = 0; i < c.nodes.size(); ++i)
        uf.segment<3>(3 * i) = v + th.cross(m.nodes[c.nodes[i]].x - xr);
      Vec6 expected;
      expected << v, th;
      // Rigid motion reproduced to round-off (coefficients ~1/|d| ≈ 50, sums of ~20 terms).
      EXPECT_LT((G * uf - expected).norm(), 1e-12 * expected.norm());
    }
  }
}

TEST(Rbe3, NodalForcesAreStaticallyEquivalentToTheReferenceWrench) {
  // The load at the reference node reaches the face as f = Gᵀ W; its resultant and its moment
  // about the reference node must equal W exactly (the "applied resultant" of RBE3).
  const Model m = face_model({1, 2, 0.5, 3, 1, 0.2, 4});
  const DistributingCoupling& c = m.distributing_couplings[0];
  const auto G = distributing_coupling_matrix(m, c);
  const Vec3 xr = m.nodes[c.reference_node].x;
  for (int k = 0; k < 6; ++k) {
    const Wrench W = Wrench::Unit(k);
    const Eigen::VectorXd f = G.transpose() * W;
    Vec3 F = Vec3::Zero(), M = Vec3::Zero();
    for (std::size_t i = 0; i < c.nodes.size(); ++i) {
      F += f.segment<3>(3 * i);
      M += (m.nodes[c.nodes[i]].x - xr).cross(Vec3(f.segment<3>(3 * i)));
    }
    EXPECT_LT((F - W.head<3>()).norm(), 1e-12);
    EXPECT_LT((M - W.tail<3>()).norm(), 1e-12);
  }
}

TEST(Rbe3, EqualWeightsGiveTheNodalMeanTranslation) {
  const Model m = face_model();
  const DistributingCoupling& c = m.distributing_couplings[0];
  const auto G = distributing_coupling_matrix(m, c);
  // A uniform translation moves the reference node by the same amount.
  const double n = static_cast<double>(c.nodes.size());
  Eigen::VectorXd uf = Eigen::VectorXd::Zero(3 * c.nodes.size());
  for (std::size_t i = 0; i < c.nodes.size(); ++i) uf(3 * i + 2) = 1.0;  // all move +z by 1
  EXPECT_NEAR((G * uf)(2), 1.0, 1e-14);
  uf.setZero();
  uf(2) = 1.0;  // only node 0 moves along z
  // The weighted-mean translation, i.e. the motion of the centroid, is 1/n of it.
  const Vec6 r = G * uf;
  Vec3 c0 = Vec3::Zero();
  for (int id : c.nodes) c0 += m.nodes[id].x / n;
  const Vec3 xr = m.nodes[c.reference_node].x;
  // translation of the centroid = u_r + θ × (c − x_r)
  const Vec3 uc = r.head<3>() + Vec3(r.tail<3>()).cross(c0 - xr);
  EXPECT_NEAR(uc(2), 1.0 / n, 1e-14);
}

TEST(Rbe3, CollinearNodesOrBadWeightsAreInputErrors) {
  Model m;
  DistributingCoupling c;
  c.name = "line";
  for (int i = 0; i < 4; ++i) c.nodes.push_back(m.add_node(Vec3(0.01 * i, 0, 0), 3));
  c.reference_node = m.add_node(Vec3::Zero(), 6);
  EXPECT_THROW(distributing_coupling_matrix(m, c), InputError);
  Model f = face_model({1, 1, 1});
  EXPECT_THROW(distributing_coupling_matrix(f, f.distributing_couplings[0]), InputError);
  Model g = face_model({1, 1, 1, -1, 1, 1, 1});
  EXPECT_THROW(distributing_coupling_matrix(g, g.distributing_couplings[0]), InputError);
}

}  // namespace
}  // namespace stiffx::fem
