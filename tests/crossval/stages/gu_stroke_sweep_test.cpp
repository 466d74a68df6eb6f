// Gu 2020 Figs 11–13 from the case files (docs/architecture.md, "Sweeps"): the hydraulic cylinder
// as a case block, a design sweep over its stroke with the trajectory of eq 39 at every value, the
// path averages and their RVR — a second path to analytic/gu2020_study's indices, and the loader's
// refusals of the new fields.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "analytic/gu2020_study.hpp"
#include "analytic/hydraulic.hpp"
#include "core/errors.hpp"
#include "crossval/case.hpp"
#include "crossval/output/sweep_csv.hpp"
#include "crossval/pose.hpp"
#include "crossval/stages/sweep.hpp"
#include "tests/crossval/case_mutation.hpp"
#include "tests/crossval/test_files.hpp"

using stiffx::test::read_file;

using namespace stiffx;
using namespace stiffx::crossval;
namespace gu = stiffx::analytic::gu2020;

namespace {
const std::string kCases = std::string(STIFFX_SOURCE_DIR) + "/cases/";

// The case file without its own sweeps, checks and comparisons, plus `sweep` (YAML text).
Case gu_case(const std::string& file, const std::string& sweep) {
  std::string text = read_file(kCases + file);
  text = text.substr(0, text.find("\nsweep:"));
  return load_case_from_string(text + "\nsweep:\n" + sweep, kCases + file);
}

// A stroke sweep over L = 0.30 … 0.60 m (analytic/gu2020_study's default_stroke_sweep) with n
// samples of eq 39 at every stroke.
std::string stroke_sweep(int n) {
  return "  - name: s\n    actuators: hydraulic\n    design: {hydraulic: stroke, range: [0.30, "
         "0.60, 16], unit: m}\n    trajectory:\n      t: [0, 2, " +
         std::to_string(n) +
         "]\n      x: {offset: -0.15, slope: 0.15}\n      y: {amplitude: 1.338, frequency: "
         "0.3957, phase: -1.9897}\n";
}

SweepOptions models(std::initializer_list<ModelKind> ms) {
  SweepOptions o;
  o.models = {};
  for (ModelKind m : ms) o.models[index_of(m)] = true;
  o.n_threads = 1;
  return o;
}

double rel(double a, double b) {
  return std::abs(a - b) / std::abs(b);
}

// The case path against gu2020_study's, index by index and RVR by RVR.
// 1e-9 relative: both evaluate analytic/gu2020's K at the same poses (the case's pose solve
// meets eq 39's coordinates to its 1e-13 closure residual, the stroke values differ by round-off
// of 0.30 + 0.30 i/15 against 0.30 + 0.02 i) with the same trapezoidal path average; any
// difference in the cylinder, the layout or the path would show at 1e-3 or more.
void expect_same_profile(const SweepRun& r, const std::vector<gu::TrajectoryIndices>& ref) {
  const SweepProfile p = sweep_profile(r, ModelKind::paper_method);
  ASSERT_EQ(p.at.size(), ref.size());
  for (std::size_t i = 0; i < ref.size(); ++i) {
    EXPECT_LT(rel(p.at[i].asi, ref[i].asi), 1e-9) << "L = " << ref[i].stroke;
    EXPECT_LT(rel(p.at[i].csi, ref[i].csi), 1e-9) << "L = " << ref[i].stroke;
    EXPECT_LT(rel(p.at[i].tlsi, ref[i].tlsi), 1e-9) << "L = " << ref[i].stroke;
    EXPECT_LT(rel(p.at[i].tasi, ref[i].tasi), 1e-9) << "L = " << ref[i].stroke;
    EXPECT_LT(rel(p.at[i].ksi, ref[i].ksi), 1e-9) << "L = " << ref[i].stroke;
  }
  const gu::IndexRvr rv = gu::compute_index_rvr(ref);
  // RVRs are in percent: 1e-6 points is 1e-9 relative of ~100 %.
  EXPECT_NEAR(p.rvr_asi, rv.asi, 1e-6);
  EXPECT_NEAR(p.rvr_csi, rv.csi, 1e-6);
  EXPECT_NEAR(p.rvr_tlsi, rv.tlsi, 1e-6);
  EXPECT_NEAR(p.rvr_tasi, rv.tasi, 1e-6);
  EXPECT_NEAR(p.rvr_ksi, rv.ksi, 1e-6);
}

InputError load_error(const std::string& file, const std::string& from, const std::string& to) {
  return test_support::mutated_case_error(kCases + file, from, to);
}

}  // namespace

TEST(GuStrokeSweep, TypeOneCaseFileSweepReproducesGu2020StudyIndicesAndRvr) {
  // 41 samples, as tests/analytic/gu2020_claims_test.cpp (converged to 2e-4 on ASI/CSI).
  const Case c = gu_case("gu2020_type1_4_2prr.yaml", stroke_sweep(41));
  ASSERT_TRUE(c.sweeps[0].has_profile());
  const SweepRun r = run_sweep(c, c.sweeps[0], models({ModelKind::paper_method}));
  const auto ref = gu::sweep_cylinder_stroke(gu::MechanismType::type1_4_2prr, gu::Gu2020Params{},
                                             gu::default_stroke_sweep(), 41);
  expect_same_profile(r, ref);
  // readings.md (independent re-implementation): type I RVR ASI 54.4 %, CSI 0.0 %.
  const SweepProfile p = sweep_profile(r, ModelKind::paper_method);
  EXPECT_NEAR(p.rvr_asi, 54.4, 0.05);
  EXPECT_LT(p.rvr_csi, 1e-9);
}

TEST(GuStrokeSweep, TypeTwoCaseFileSweepEqualsGu2020StudyWithTheLayoutOfTheCasesStroke) {
  // The case keeps type II's pivots and barrel at L = 0.38 m (Gu2020Params::layout_cylinder);
  // gu2020_study's default moves them with the stroke. Same layout: same numbers.
  const Case c = gu_case("gu2020_type2_4_2rpr.yaml", stroke_sweep(41));
  const SweepRun r = run_sweep(c, c.sweeps[0], models({ModelKind::paper_method}));
  gu::Gu2020Params fixed;
  fixed.layout_cylinder = fixed.cylinder;
  const auto ref = gu::sweep_cylinder_stroke(gu::MechanismType::type2_4_2rpr, fixed,
                                             gu::default_stroke_sweep(), 41);
  expect_same_profile(r, ref);
  // The moving layout is what gives readings.md's 55.9 % / 210.9 %: the case's CSI is flat.
  const gu::IndexRvr moving = gu::compute_index_rvr(gu::sweep_cylinder_stroke(
      gu::MechanismType::type2_4_2rpr, gu::Gu2020Params{}, gu::default_stroke_sweep(), 41));
  EXPECT_NEAR(moving.asi, 55.9, 0.05);
  EXPECT_NEAR(moving.csi, 210.9, 0.05);
  const SweepProfile p = sweep_profile(r, ModelKind::paper_method);
  EXPECT_LT(p.rvr_csi, 1e-9);
  EXPECT_GT(p.rvr_asi, 50.0);
}

TEST(GuStrokeSweep, ExactAndBeamModelsAgreeOnTheProfileAndTakeTheCylindersStiffness) {
  // With the hydraulic actuator the case's own models (exact screw model, beam FE) sweep too;
  // they share the placed spring, so their ASI profiles agree as their K do at one pose (the
  // case's check beam_k_y_equals_analytic: 1e-8; ASI is carried by the actuation lines).
  const Case c = gu_case("gu2020_type1_4_2prr.yaml", stroke_sweep(5));
  const SweepRun r = run_sweep(c, c.sweeps[0], models({ModelKind::analytic, ModelKind::beam}));
  const SweepProfile a = sweep_profile(r, ModelKind::analytic);
  const SweepProfile b = sweep_profile(r, ModelKind::beam);
  for (std::size_t i = 0; i < a.at.size(); ++i) EXPECT_LT(rel(b.at[i].asi, a.at[i].asi), 1e-8);
  EXPECT_GT(a.rvr_asi, 40.0);  // the stroke reaches the case's models (measured 53.6 %)
}

TEST(GuStrokeSweep, HydraulicActuatorTakesTheCylinderStiffnessAtThePapersPistonTravel) {
  // At the case's pose t1 the placed slider joints carry k_a(x) of Table A1's cylinder at the
  // piston travel analytic/gu2020 computes for the same leg (1e-9 m: both from the same
  // geometry, the case's points listed to 1e-7 m or better are exact here).
  const Case c = gu_case("gu2020_type1_4_2prr.yaml", stroke_sweep(3));
  const Case& h = *c.sweeps[0].design_cases[4];  // L = 0.38 m, the printed stroke
  ASSERT_NEAR(h.hydraulic.cylinder.L, 0.38, 1e-12);
  const Placement pl = solve_pose(h, h.poses[0]);
  const gu::Gu2020Model m = gu::make_model(gu::MechanismType::type1_4_2prr);
  const gu::Gu2020Geometry geo = gu::compute_geometry(m, {0.0, -1.3377, 0.0});
  for (std::size_t i = 0; i < 8; ++i) {
    const PlacedJoint& j = pl.limbs[i].joints[0];
    ASSERT_TRUE(j.spec->hydraulic);
    EXPECT_NEAR(j.piston_travel, geo.legs[i].piston_travel, 1e-9) << pl.limbs[i].spec->name;
    EXPECT_DOUBLE_EQ(j.actuator_stiffness,
                     analytic::hydraulic_axial_stiffness(h.hydraulic.cylinder, j.piston_travel));
  }
  // The case's own pose keeps the constant of its joints (the baseline single-pose model).
  EXPECT_FALSE(c.limbs[0].joints[0].hydraulic);
  EXPECT_DOUBLE_EQ(c.limbs[0].joints[0].actuator_stiffness, 1.18995e7);
}

TEST(GuStrokeSweep, PoseNeedingPistonTravelBeyondTheStrokeIsUnreachableAndTheSweepGoesOn) {
  // 0.40 m below the home pose every type I slider must descend ~0.4 m: more than the travel
  // left (0.177 m) in a 0.38 m stroke.
  const Case c = gu_case("gu2020_type1_4_2prr.yaml",
                         "  - name: s\n    actuators: hydraulic\n    trajectory:\n      points: "
                         "[{x: 0, y: -1.3377}, {x: 0, y: -1.7}]\n");
  const SweepRun r = run_sweep(c, c.sweeps[0], models({ModelKind::analytic}));
  EXPECT_TRUE(r.points[0].placed);
  ASSERT_FALSE(r.points[1].placed);
  EXPECT_NE(r.points[1].status.find("outside the stroke"), std::string::npos) << r.points[1].status;
}

TEST(GuStrokeSweep, ProfileChecksFindATurningPointAndTheRvrOfTheValuesAsSwept) {
  // Design values in sweep order 0.30, 0.60, 0.30 m: ASI rises then falls back, a turning point
  // at the middle value; its RVR is that of the two distinct strokes.
  const std::string sw =
      "  - name: s\n    actuators: hydraulic\n    design: {hydraulic: stroke, values: [0.30, "
      "0.60, 0.30], unit: m}\n    trajectory:\n      t: [0, 2, 5]\n      x: {offset: -0.15, "
      "slope: 0.15}\n      y: {amplitude: 1.338, frequency: 0.3957, phase: -1.9897}\n    "
      "checks:\n      - {name: tp, kind: turning_point, model: paper_method, quantity: path_asi, "
      "at: {stroke: 0.6}, claim: c, why: \"exact location\", tolerance: 1.0e-12}\n      - {name: "
      "up, kind: monotonic, axis: stroke, direction: increasing, model: paper_method, quantity: "
      "path_asi, claim: c, why: \"falls back\", tolerance: 0}\n      - {name: rv, kind: rvr, "
      "model: paper_method, quantity: path_asi, paper: 20, claim: c, why: \"the paper's value\", "
      "tolerance: 1}\n";
  const Case c = gu_case("gu2020_type1_4_2prr.yaml", sw);
  const SweepRun r = run_sweep(c, c.sweeps[0], models({ModelKind::paper_method}));
  ASSERT_EQ(r.checks.size(), 3u);
  EXPECT_TRUE(r.checks[0].evaluated && r.checks[0].passed) << r.checks[0].detail;
  EXPECT_EQ(r.checks[0].value, 0.0) << r.checks[0].detail;
  EXPECT_FALSE(r.checks[1].passed) << "ASI falls back from 0.60 to 0.30 m: " << r.checks[1].detail;
  EXPECT_GT(r.checks[1].value, 0.1);
  const SweepProfile p = sweep_profile(r, ModelKind::paper_method);
  const double rvr = (p.at[1].asi - p.at[0].asi) / p.at[0].asi * 100;
  EXPECT_NEAR(p.rvr_asi, rvr, 1e-9);
  EXPECT_NEAR(r.checks[2].value, std::abs(rvr - 20) / 20, 1e-12);
}

TEST(GuStrokeSweep, MonotoneProfileHasNoTurningPointAndTheStatisticIsTheSweptSpan) {
  const std::string sw =
      "  - name: s\n    actuators: hydraulic\n    design: {hydraulic: stroke, values: [0.30, "
      "0.45, 0.60], unit: m}\n    trajectory:\n      t: [0, 2, 3]\n      x: {offset: -0.15, "
      "slope: 0.15}\n      y: {amplitude: 1.338, frequency: 0.3957, phase: -1.9897}\n    "
      "checks:\n      - {name: tp, kind: turning_point, model: paper_method, quantity: path_asi, "
      "at: {stroke: 0.5}, claim: c, why: \"none expected\", expect_deviation: [0.29, 0.31]}\n";
  const Case c = gu_case("gu2020_type1_4_2prr.yaml", sw);
  const SweepRun r = run_sweep(c, c.sweeps[0], models({ModelKind::paper_method}));
  ASSERT_TRUE(r.checks[0].evaluated);
  EXPECT_NEAR(r.checks[0].value, 0.30, 1e-12);
  EXPECT_TRUE(r.checks[0].passed);
  EXPECT_NE(r.checks[0].detail.find("no turning point"), std::string::npos);
}

TEST(GuStrokeSweep, LoaderRefusesProfileQuantitiesAndCheckKindsWhereTheyDoNotApply) {
  const std::string f = "gu2020_type1_4_2prr.yaml";
  // path_asi on a grid sweep (no design values to run along).
  InputError e = load_error(f, "quantity: \"|dt|\"", "quantity: path_asi");
  EXPECT_NE(std::string(e.what()).find("needs a design sweep with a trajectory"), std::string::npos)
      << e.what();
  EXPECT_NE(std::string(e.what()).find("quantity"), std::string::npos) << e.what();
  // an rvr check of a point quantity.
  e = load_error(f, "kind: rvr\n        model: paper_method\n        quantity: path_asi",
                 "kind: rvr\n        model: paper_method\n        quantity: ksi");
  EXPECT_NE(std::string(e.what()).find("needs a profile quantity"), std::string::npos) << e.what();
  // `paper` on a check that is not an rvr.
  e = load_error(f, "        direction: increasing\n        model: paper_method\n",
                 "        direction: increasing\n        paper: 3\n        model: paper_method\n");
  EXPECT_NE(std::string(e.what()).find("belongs to an rvr check"), std::string::npos) << e.what();
  // a hydraulic design sweep naming its field twice.
  e = load_error(f, "      hydraulic: stroke\n", "      hydraulic: stroke\n      field: L\n");
  EXPECT_NE(std::string(e.what()).find("hydraulic: <field>"), std::string::npos) << e.what();
  // a design value the cylinder cannot take (a stroke below its dead length L1).
  e = load_error(f, "range: [0.30, 0.60, 16]", "range: [0.01, 0.60, 16]");
  EXPECT_NE(std::string(e.what()).find("hydraulic.stroke"), std::string::npos) << e.what();
  // the paper's RVR outside (0, 1e6] %.
  e = load_error(f, "paper: 23.5", "paper: -23.5");
  EXPECT_NE(std::string(e.what()).find("expected a value in [1e-06, 1e+06] %"), std::string::npos)
      << e.what();
}

TEST(GuStrokeSweep, ShardedProfileMergesToTheUnshardedProfileBitForBit) {
  // The profile is derived from the points' K only, so shards joined back write the same bytes.
  const Case c = gu_case("gu2020_type2_4_2rpr.yaml", stroke_sweep(5));
  SweepOptions o = models({ModelKind::paper_method, ModelKind::analytic});
  const SweepRun whole = run_sweep(c, c.sweeps[0], o);
  std::vector<SweepRun> parts;
  for (int i = 0; i < 3; ++i) {
    o.shard = 2 - i;  // out of order
    o.n_shards = 3;
    parts.push_back(run_sweep(c, c.sweeps[0], o));
  }
  const SweepRun merged = merge_sweeps(parts);
  EXPECT_EQ(sweep_profile_csv(merged), sweep_profile_csv(whole));
}
