// The condensed solid model (crossval/condensed_builder.hpp): superelements condensed once per
// sweep against full solid solves at the same poses.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>

#include "crossval/case.hpp"
#include "crossval/condensed_builder.hpp"
#include "crossval/stages/models.hpp"
#include "crossval/stages/place.hpp"
#include "crossval/stages/sweep.hpp"

using namespace stiffx;
using namespace stiffx::crossval;

namespace {
const std::string kCases = std::string(STIFFX_SOURCE_DIR) + "/cases/";

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The case with its own sweep `t` over the listed points (YAML flow maps, the case's units)
// instead of the case's sweeps.
Case with_points(const std::string& file, const std::string& points) {
  std::string text = read(kCases + file);
  const auto s = text.find("\nsweep:");
  if (s != std::string::npos) {
    // Keep what follows the sweep block (checks and others) out: the test needs none of it.
    text = text.substr(0, s);
  }
  text += "\nsweep:\n  - name: t\n    trajectory: {points: [" + points + "]}\n";
  return load_case_from_string(text, kCases + file);
}

SweepOptions solid_both(int threads) {
  SweepOptions o;
  o.models = {};
  o.models[index_of(ModelKind::solid)] = true;
  o.models[index_of(ModelKind::solid_condensed)] = true;
  o.mesh_level = MeshLevel::quick;
  o.n_threads = threads;
  return o;
}

// max |A − B| / max |B|: the entry-wise deviation on the scale of the largest entry.
double rel_max(const Mat6& A, const Mat6& B) {
  return (A - B).cwiseAbs().maxCoeff() / B.cwiseAbs().maxCoeff();
}
// max over the diagonal of |A_ii − B_ii| / |B_ii|.
double rel_diag(const Mat6& A, const Mat6& B) {
  double d = 0;
  for (int i = 0; i < 6; ++i) d = std::max(d, std::abs(A(i, i) - B(i, i)) / std::abs(B(i, i)));
  return d;
}

// Gu type I: every leg is a solid round of fixed length (the sliders move on their rails).
const char* kGuPoints =
    "{x: -0.15, y: -1.35}, {x: -0.05, y: -1.25}, {x: 0, y: -1.3377}, {x: 0.08, y: -1.3}, "
    "{x: 0.15, y: -1.22}";
}  // namespace

// Linear statics: the condensed model is the full solid model with each link's interior
// eliminated first (one factorization per link, cached across the poses), then the joints and
// the platform; the full solve eliminates everything in one factorization. The two differ by
// round-off only: ~ε · cond of the link systems (tet10 with rigid end faces: cond ~1e10, see
// fem/platform_stiffness) in the condensed 6×6 compliance of each link, which reaches K's
// largest entries as ~1e-13 – 1e-11 (measured below); 1e-8 is the bound and leaves a
// margin of 1e3, while a modelling difference (a lost coupling, a wrong frame, a different mesh)
// would show as 1e-3 or more.
TEST(CondensedSolid, CondensedSolidEqualsFullSolidSolveAtFivePoses) {
  const Case c = with_points("gu2020_type1_4_2prr.yaml", kGuPoints);
  const SweepRun r = run_sweep(c, c.sweeps.at(0), solid_both(1));
  ASSERT_EQ(r.points.size(), 5u);
  double worst = 0;
  for (const SweepPoint& p : r.points) {
    ASSERT_TRUE(p.model(ModelKind::solid).available) << p.model(ModelKind::solid).status;
    ASSERT_TRUE(p.model(ModelKind::solid_condensed).available)
        << p.model(ModelKind::solid_condensed).status;
    const double dev = rel_max(p.model(ModelKind::solid_condensed).K, p.model(ModelKind::solid).K);
    worst = std::max(worst, dev);
    EXPECT_LT(dev, 1e-8) << "point " << p.index;
    EXPECT_LT(rel_max(p.model(ModelKind::solid_condensed).C, p.model(ModelKind::solid).C), 1e-8);
  }
  std::cout << "[ measured ] condensed vs full solid, Gu type I, 5 poses: max |dK|/max|K| = "
            << worst << "\n";
}

// Fixed-length links are condensed at their own length (no adjustment), once per distinct
// (section, length) over all poses: Gu type I's 8 legs have 4 lengths.
TEST(CondensedSolid, FixedLengthLinksAreCondensedExactlyAndOncePerLength) {
  const Case c = with_points("gu2020_type1_4_2prr.yaml", kGuPoints);
  RunOptions ro;
  SuperElementCache cache;
  CondensedOptions co;
  co.level = MeshLevel::quick;
  for (std::size_t i = 0; i < c.sweeps[0].points.size(); ++i) {
    const PoseRun pose = place_pose(c, *c.sweeps[0].points[i].pose, static_cast<int>(i), ro);
    const CondensedSolidModel cm = build_condensed_model(c, pose.placement, cache, co);
    EXPECT_EQ(cm.n_exact, 8);
    EXPECT_EQ(cm.n_length_adjusted, 0);
  }
  EXPECT_EQ(cache.n_built(), 4);
}

namespace {
// The Stewart 6-SPS: each leg a fixed cylinder (400 mm) and a piston rod of the rest of the
// leg length (telescopic); poses around home (mm, deg).
const char* kStewartPoints =
    "{z: 560}, {z: 600, alpha: 5}, {x: 30, z: 640, beta: -4}, {y: -25, z: 620, gamma: 6}, "
    "{x: -20, y: 15, z: 580, alpha: -3, beta: 3}";

struct Deviation {
  double k_max = 0, k_diag = 0, max_dL = 0;
};

// Condensed (with `length_step`) against the full solid at every point of the case's sweep t.
Deviation telescopic_deviation(const Case& c, double length_step, int n_points) {
  RunOptions ro;
  ro.models = {};
  ro.models[index_of(ModelKind::solid)] = true;
  ro.mesh_level = MeshLevel::quick;
  ro.keep_solid_model = false;
  SuperElementCache cache;
  CondensedOptions co;
  co.level = MeshLevel::quick;
  co.length_step = length_step;
  Deviation d;
  for (int i = 0; i < n_points; ++i) {
    PoseRun pose = place_pose(c, *c.sweeps[0].points[static_cast<std::size_t>(i)].pose, i, ro);
    compute_solid_model(c, ro, pose);
    EXPECT_TRUE(pose.model(ModelKind::solid).available) << pose.model(ModelKind::solid).status;
    const CondensedSolidModel cm = build_condensed_model(c, pose.placement, cache, co);
    fem::PlatformStiffnessData data;
    const FeResult r = solve_condensed(cm, data);
    d.k_max = std::max(d.k_max, rel_max(r.K, pose.model(ModelKind::solid).K));
    d.k_diag = std::max(d.k_diag, rel_diag(r.K, pose.model(ModelKind::solid).K));
    d.max_dL = std::max(d.max_dL, cm.max_length_change);
  }
  return d;
}
}  // namespace

// With length_step 0 every distinct rod length is condensed at its own length: exact again, so
// the telescopic legs' condensed model equals the full solid to round-off (as for fixed links).
TEST(CondensedSolid, ExactLengthStepMakesTelescopicLegsEqualTheFullSolid) {
  const Case c = with_points("stewart_6sps.yaml", kStewartPoints);
  const Deviation d = telescopic_deviation(c, 0.0, 2);
  std::cout << "[ measured ] Stewart, length step 0: max |dK|/max|K| = " << d.k_max << "\n";
  EXPECT_LT(d.k_max, 1e-8);
  EXPECT_EQ(d.max_dL, 0.0);
}

// The length-adjusted telescopic rod (default step: the rod condensed at lengths on a 1 d grid,
// the pose's length reached by a Timoshenko length change of at most d/2), against full solid
// solves at five poses of the Stewart 6-SPS (cylinder exact, rod adjusted) and of Zhang's
// 2RPU-2SPR (each leg one rod whose length changes). What the adjustment misses is the solid's
// own deviation from beam theory over the length change (the end zones and the mesh are those of
// L_ref): a fraction of the solid-vs-beam difference (~1 %, tests/meshes) times |ΔL| / L.
TEST(CondensedSolid, TelescopicLegsLengthAdjustedDeviationIsWithinItsMeasuredBand) {
  const Case stewart = with_points("stewart_6sps.yaml", kStewartPoints);
  const Deviation ds = telescopic_deviation(stewart, 1.0, 5);
  const Case zhang = with_points("zhang2018_2rpu2spr_home.yaml",
                                 "{alpha: -30, beta: 10}, {alpha: 0, beta: 0}, {alpha: 20, beta: "
                                 "-20}, {alpha: 35, beta: 35}, {alpha: -10, beta: -40}");
  const Deviation dz = telescopic_deviation(zhang, 1.0, 5);
  std::cout << "[ measured ] length-adjusted, Stewart: max |dK|/max|K| = " << ds.k_max
            << ", max diag = " << ds.k_diag << ", max |dL| = " << ds.max_dL
            << " m; Zhang: " << dz.k_max << ", diag " << dz.k_diag << ", |dL| " << dz.max_dL
            << " m\n";
  // Measured (quick mesh, 2026-12-15): Stewart 3.6e-5 of max |K| (3.8e-5 on the diagonal),
  // |ΔL| ≤ 12 mm of ~300 mm rods; Zhang 3.7e-4 of max |K|, 1.7e-3 on the diagonal (the softest
  // rotational K_ii), |ΔL| ≤ 15 mm of ~850 mm legs. Expected size: the change of length misses
  // the solid's deviation from beam theory over ΔL (≤ 1.1 %, tests/meshes) and the rod is meshed
  // at L_ref instead of L (a different gmsh mesh: ~1e-5 of K between meshes of one geometry at
  // this level, measured on Gu type I). Bands: a lower bound 1e4 above round-off (the exact
  // mode's 1e-12: the deviation is the approximation's, not noise) and an upper bound 3–5× the
  // measured value, so a change of the method either way fails.
  EXPECT_GT(ds.k_max, 1e-8);
  EXPECT_LT(ds.k_max, 2e-4);
  EXPECT_GT(dz.k_max, 1e-8);
  EXPECT_LT(dz.k_max, 2e-3);
  EXPECT_LT(dz.k_diag, 6e-3);
  EXPECT_LE(ds.max_dL, 0.5 * 0.025 + 1e-12);  // |ΔL| ≤ step/2 = d/2 (rod d 25 mm)
  EXPECT_LE(dz.max_dL, 0.5 * 0.030 + 1e-12);  // Zhang rod30
}

// Workers share the sweep's cache; an entry depends on its key only, so which thread (or pose)
// built it does not change a bit of any point.
TEST(CondensedSolid, CondensedSweepOnTwoThreadsIsBitIdenticalToSerial) {
  const Case c = with_points("zhang2018_2rpu2spr_home.yaml",
                             "{alpha: -30, beta: 10}, {alpha: 0, beta: 0}, {alpha: 20, beta: -20}, "
                             "{alpha: 35, beta: 35}, {alpha: -10, beta: -40}, {alpha: 5, beta: 5}");
  SweepOptions o = solid_both(1);
  o.models[index_of(ModelKind::solid)] = false;
  const SweepRun serial = run_sweep(c, c.sweeps.at(0), o);
  o.n_threads = 2;
  const SweepRun parallel = run_sweep(c, c.sweeps.at(0), o);
  ASSERT_EQ(serial.points.size(), parallel.points.size());
  for (std::size_t i = 0; i < serial.points.size(); ++i) {
    const auto& a = serial.points[i].model(ModelKind::solid_condensed);
    const auto& b = parallel.points[i].model(ModelKind::solid_condensed);
    ASSERT_TRUE(a.available) << a.status;
    EXPECT_TRUE((a.K.array() == b.K.array()).all()) << "point " << i;
    EXPECT_TRUE((a.C.array() == b.C.array()).all()) << "point " << i;
  }
}
