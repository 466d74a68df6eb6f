// Superelements (fem/element/superelement.hpp) and the two-node condensation
// (fem/condensation.hpp) on beam bodies, where the Timoshenko element is exact.
#include <gtest/gtest.h>

#include <cmath>
#include <utility>

#include "core/errors.hpp"
#include "core/spatial.hpp"
#include "fem/condensation.hpp"
#include "fem/element/superelement.hpp"
#include "fem/element/timoshenko_beam.hpp"
#include "fem/model.hpp"
#include "fem/platform_stiffness.hpp"

namespace stiffx::fem {
namespace {

Material steel() {
  return Material::from_E_nu("steel", 210e9, 0.3);
}

double rel_max(const MatX& A, const MatX& B) {
  return (A - B).cwiseAbs().maxCoeff() / B.cwiseAbs().maxCoeff();
}

// A free beam chain of n elements from a to b (the body to condense).
Model beam_body(const Vec3& a, const Vec3& b, int n, const Section& s, int* na, int* nb) {
  Model m;
  const int mat = m.add_material(steel());
  const int sec = m.add_section(s);
  *na = m.add_node(a);
  *nb = m.add_node(b);
  m.add_beam_chain(*na, *nb, n, mat, sec, Vec3(0.3, 1, 0.2));
  return m;
}

// A prismatic Timoshenko member is represented exactly by one element, so eight of them in
// series condense onto the ends to the one-element 12×12: the condensation is exact up to the
// round-off of a factorization of a well-conditioned 42-dof system (cond ~1e6 in these units:
// 1e-10 leaves a margin of 1e2 over ε·cond).
TEST(Superelement, CondensedBeamChainEqualsTheTimoshenkoElementClosedForm) {
  const Section s = Section::rectangle(0.03, 0.05, 0.3);
  const Vec3 a(0.1, -0.2, 0.3), b(0.5, 0.4, 1.1);
  int na = -1, nb = -1;
  Model body = beam_body(a, b, 8, s, &na, &nb);
  const CondensedBody cb = condense_two_node_body(body, na, nb);

  Model one = beam_body(a, b, 1, s, &na, &nb);
  const MatX K_ref = timoshenko_global_stiffness(one, one.beams[0]);
  EXPECT_LT(rel_max(cb.K, K_ref), 1e-10);
  EXPECT_EQ(cb.rigid_body.n_zero_modes, 6);
  EXPECT_GT(cb.rigid_body.smallest_nonzero, 0.0);
  EXPECT_LT(cb.rigid_body.asymmetry, 1e-14);
}

// The cantilever compliance closed form equals the element's own (exact for end loads), and its
// polynomial transport law holds for a negative length change too (used to adjust a condensed
// link's length).
TEST(Superelement, CantileverComplianceClosedFormAndItsLengthTransport) {
  const Material mat = steel();
  const Section s = Section::tube(0.05, 0.04, 0.3);
  const double L = 0.7;
  const Mat12 K = timoshenko_local_stiffness(mat, s, L);
  const Mat6 C_elem = Mat6(K.bottomRightCorner<6, 6>()).inverse();
  EXPECT_LT(rel_max(timoshenko_cantilever_compliance(mat, s, L), C_elem), 1e-10);
  for (const double dL : {0.15, -0.2}) {
    Mat6 H = Mat6::Identity();  // wrench at the new tip → wrench at the old tip
    H.block<3, 3>(3, 0) = skew(Vec3(dL, 0, 0));
    const Mat6 C = H.transpose() * timoshenko_cantilever_compliance(mat, s, L) * H +
                   timoshenko_cantilever_compliance(mat, s, dL);
    EXPECT_LT(rel_max(C, timoshenko_cantilever_compliance(mat, s, L + dL)), 1e-12) << dL;
  }
}

// A superelement in a model: two condensed links in series (different placements of one local
// K), assembled with a revolute-free spring connector and solved, equal the beam model.
TEST(Superelement, AssembledSuperelementsReproduceTheFullBeamModel) {
  const Section s = Section::circle(0.03, 0.3);
  const Vec3 p0(0, 0, 0), p1(0.2, 0.1, 0.6), p2(0.5, -0.1, 0.9);
  auto build = [&](bool condensed) {
    Model m;
    const int mat = m.add_material(steel());
    const int sec = m.add_section(s);
    const int g = m.add_node(p0);
    m.add_clamp("ground", g);
    const int n1a = m.add_node(p0), n1b = m.add_node(p1), n2a = m.add_node(p1),
              n2b = m.add_node(p2);
    m.add_connector(Connector::fixed("base", g, n1a));
    m.add_connector(Connector::actuated_revolute("knee", n1b, n2a, Vec3(1, 1, 0), 5e4));
    for (const auto& [a, b] : {std::pair<int, int>{n1a, n1b}, std::pair<int, int>{n2a, n2b}}) {
      if (!condensed) {
        m.add_beam_chain(a, b, 6, mat, sec, Vec3(0, 0, 1));
        continue;
      }
      // Condense in a local frame (axis z from the origin), then place by rotation.
      const double L = (m.nodes[b].x - m.nodes[a].x).norm();
      int la = -1, lb = -1;
      Model link = beam_body(Vec3::Zero(), Vec3(0, 0, L), 6, s, &la, &lb);
      const CondensedBody cb = condense_two_node_body(std::move(link), la, lb);
      SuperElement se;
      se.name = "link";
      se.nodes = {a, b};
      se.K_local = cb.K;
      se.x_local = {Vec3::Zero(), Vec3(0, 0, L)};
      const Vec3 ez = (m.nodes[b].x - m.nodes[a].x) / L;
      const Vec3 ex = (Vec3(0, 0, 1) - ez.z() * ez).normalized();
      se.R_base_local.col(0) = ex;
      se.R_base_local.col(1) = ez.cross(ex);
      se.R_base_local.col(2) = ez;
      m.add_superelement(se);
    }
    return std::make_pair(m, n2b);
  };
  // The beam chain's orientation hint and the local frame differ; a round section makes the
  // two models the same structure.
  auto [full, tip_f] = build(false);
  auto [cond, tip_c] = build(true);
  PlatformStiffnessData df, dc;
  compute_platform_stiffness(full, tip_f, {}, df);
  compute_platform_stiffness(cond, tip_c, {}, dc);
  EXPECT_LT(rel_max(dc.K, df.K), 1e-9);
  EXPECT_LT(dc.twist_path_deviation, 1e-9);
}

TEST(Superelement, ValidateRefusesASuperelementPlacedAtTheWrongGeometry) {
  Model m;
  const int a = m.add_node(Vec3::Zero()), b = m.add_node(Vec3(0, 0, 1.0));
  SuperElement se;
  se.name = "misplaced";
  se.nodes = {a, b};
  se.K_local = MatX::Zero(12, 12);
  se.x_local = {Vec3::Zero(), Vec3(0, 0, 0.9)};
  m.add_superelement(se);
  EXPECT_THROW(validate_model(m), InputError);
}

}  // namespace
}  // namespace stiffx::fem
