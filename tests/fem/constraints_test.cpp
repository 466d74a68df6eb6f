// Elimination constraints: recursive resolution, cycles and double slaves (the direct reduced
// assembly is checked in reduced_assembly_test.cpp).
#include "fem/constraints.hpp"

#include <gtest/gtest.h>

#include "core/errors.hpp"

namespace stiffx::fem {
namespace {

TEST(ConstraintSet, SlaveOfSlaveResolvesToIndependentDofs) {
  ConstraintSet s(5);
  s.add({"c0", 0, {{1, 2.0}, {2, 1.0}}});  // u0 = 2 u1 + u2
  s.add({"c1", 1, {{3, 3.0}}});            // u1 = 3 u3
  const std::vector<MpcTerm> r = s.resolve(0);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].dof, 2);
  EXPECT_EQ(r[0].coef, 1.0);
  EXPECT_EQ(r[1].dof, 3);
  EXPECT_EQ(r[1].coef, 6.0);
  const Reduction red = build_reduction(s);
  EXPECT_EQ(red.n_reduced, 3);
  EXPECT_EQ(red.reduced_of_full[0], -1);
  EXPECT_EQ(red.T.coeff(0, red.reduced_of_full[3]), 6.0);
}

TEST(ConstraintSet, DoubleSlaveIsRejectedNamingBothConstraints) {
  ConstraintSet s(4);
  s.add({"support A", 2, {}});
  try {
    s.add({"coupling B", 2, {{0, 1.0}}});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("support A"), std::string::npos) << w;
    EXPECT_NE(w.find("coupling B"), std::string::npos) << w;
  }
}

TEST(ConstraintSet, CycleIsRejectedNamingTheConstraintsOnIt) {
  ConstraintSet s(3);
  s.add({"first", 0, {{1, 1.0}}});
  s.add({"second", 1, {{0, 1.0}}});
  try {
    s.resolve(0);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("first"), std::string::npos) << w;
    EXPECT_NE(w.find("second"), std::string::npos) << w;
  }
}

TEST(ConstraintSet, RigidRowsPreferTheGivenSlavesAndDropRedundantRows) {
  ConstraintSet s(4);
  // Rows: u0 - u2 = 0, u1 - u3 = 0, and their sum (redundant).
  s.add_rigid_rows("j", {{{0, 1}, {2, -1}}, {{1, 1}, {3, -1}}, {{0, 1}, {1, 1}, {2, -1}, {3, -1}}},
                   {{2, 3}});
  EXPECT_EQ(s.slave_constraint(0), -1);
  EXPECT_GE(s.slave_constraint(2), 0);
  EXPECT_GE(s.slave_constraint(3), 0);
  EXPECT_EQ(s.redundant_rows().size(), 1u);
  // u2 = u0 (a zero-coefficient term on u1 may be kept: patterns are topology-only).
  for (const MpcTerm& t : s.resolve(2)) EXPECT_NEAR(t.coef, t.dof == 0 ? 1.0 : 0.0, 1e-15);
  for (const MpcTerm& t : s.resolve(3)) EXPECT_NEAR(t.coef, t.dof == 1 ? 1.0 : 0.0, 1e-15);
}

}  // namespace
}  // namespace stiffx::fem
