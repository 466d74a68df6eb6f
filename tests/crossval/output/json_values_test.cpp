// The one JSON encoding of matrices (crossval/output/json_values.cpp): 6 rows of 6 numbers, null
// where not finite, the same in results.json and sweep.json.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "crossval/case.hpp"
#include "crossval/output/json_values.hpp"
#include "crossval/output/results_json.hpp"
#include "crossval/output/sweep_json.hpp"
#include "crossval/run.hpp"
#include "crossval/stages/sweep.hpp"
#include "tests/crossval/test_files.hpp"

using namespace stiffx;
using namespace stiffx::crossval;
using json = nlohmann::json;

TEST(JsonValues, AMatrixIsSixRowsWithRowIThenColumnKAndNullWhereNotFinite) {
  Mat6 M;
  for (int i = 0; i < 6; ++i)
    for (int k = 0; k < 6; ++k) M(i, k) = 10 * i + k + 0.25;
  M(2, 3) = std::numeric_limits<double>::quiet_NaN();
  M(4, 1) = std::numeric_limits<double>::infinity();
  // Through text and back, as numpy's json + np.array or MATLAB's jsondecode read it.
  const json j = json::parse(matrix_json(M).dump());
  ASSERT_TRUE(j.is_array());
  ASSERT_EQ(j.size(), 6u);
  for (int i = 0; i < 6; ++i) {
    ASSERT_EQ(j[i].size(), 6u);
    for (int k = 0; k < 6; ++k) {
      if (std::isfinite(M(i, k)))
        EXPECT_EQ(j[i][k].get<double>(), M(i, k));  // exact: nlohmann writes round-trip digits
      else
        EXPECT_TRUE(j[i][k].is_null()) << i << "," << k;
    }
  }
}

TEST(JsonValues, ResultsJsonAndSweepJsonEncodeTheSameKTheSameWay) {
  // The Zhang case at its home pose (z = 853 mm), and a one-point sweep at the same pose.
  const std::string file = std::string(STIFFX_SOURCE_DIR) + "/cases/zhang2018_2rpu2spr_home.yaml";
  const Case c =
      load_case(file, {"{name: one, grid: {alpha: [0, 0, 1]}, fixed: {beta: 0, z: 853}}"});
  RunOptions ro;
  ro.models = {true, false, false};
  const json results = json::parse(results_json(run_case(c, ro)).dump());
  SweepOptions so;
  so.models = {};
  so.models[index_of(ModelKind::analytic)] = true;
  so.n_threads = 1;
  const json sweep = json::parse(sweep_json(run_sweep(c, c.sweeps.back(), so)));
  const json& a = results.at("models").at("analytic").at("K");
  const json& b = sweep.at("points").at(0).at("models").at("analytic").at("K");
  ASSERT_EQ(a.size(), 6u);
  ASSERT_EQ(b.size(), 6u);
  double scale = 0;
  for (int i = 0; i < 6; ++i) scale = std::max(scale, std::abs(a[i][i].get<double>()));
  for (int i = 0; i < 6; ++i) {
    ASSERT_TRUE(a[i].is_array() && b[i].is_array()) << "row " << i;
    ASSERT_EQ(b[i].size(), 6u);
    // The same pose reached two ways (given, and solved from the sweep's coordinates): equal to
    // round-off of the pose solve and of K (1e-12 of the largest diagonal).
    for (int k = 0; k < 6; ++k)
      EXPECT_NEAR(a[i][k].get<double>(), b[i][k].get<double>(), 1e-12 * scale) << i << "," << k;
  }
}
