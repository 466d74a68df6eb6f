// Sweeps: a point of a sweep is a single run at that pose; threads, workspace reuse and shards
// do not change a single bit; unreachable poses are recorded and the sweep goes on.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/errors.hpp"
#include "crossval/beam_builder.hpp"
#include "crossval/case.hpp"
#include "crossval/mesh_level.hpp"
#include "crossval/output/sweep_csv.hpp"
#include "crossval/output/sweep_json.hpp"
#include "crossval/output/sweep_vts.hpp"
#include "crossval/run.hpp"
#include "crossval/stages/sweep.hpp"
#include "crossval/sweep_part.hpp"
#include "fem/platform_stiffness.hpp"
#include "tests/crossval/test_files.hpp"

using stiffx::test::read_file;

using namespace stiffx;
using namespace stiffx::crossval;

namespace {
const std::string kCases = std::string(STIFFX_SOURCE_DIR) + "/cases/";

// The Zhang case with a small grid of its own (5 × 5 over ±40°), so the tests do not depend on
// the sizes the case file chooses for the paper's figures.
Case zhang_with_grid(int n) {
  std::string text = read_file(kCases + "zhang2018_2rpu2spr_home.yaml");
  text = text.substr(0, text.find("\nsweep:"));
  text += "\nsweep:\n  - name: t\n    grid:\n      alpha: [-40, 40, " + std::to_string(n) +
          "]\n      beta: [-40, 40, " + std::to_string(n) + "]\n";
  return load_case_from_string(text, kCases + "zhang2018_2rpu2spr_home.yaml");
}

SweepOptions three_models(int threads) {
  SweepOptions o;
  o.models = {};
  o.models[index_of(ModelKind::analytic)] = true;
  o.models[index_of(ModelKind::paper_method)] = true;
  o.models[index_of(ModelKind::beam)] = true;
  o.n_threads = threads;
  return o;
}

void expect_identical(const SweepRun& a, const SweepRun& b) {
  ASSERT_EQ(a.points.size(), b.points.size());
  for (std::size_t i = 0; i < a.points.size(); ++i) {
    const SweepPoint &p = a.points[i], &q = b.points[i];
    EXPECT_EQ(p.index, q.index);
    EXPECT_EQ(p.status, q.status);
    EXPECT_TRUE((p.coordinates.array() == q.coordinates.array()).all());
    for (ModelKind m : kModelKinds) {
      EXPECT_EQ(p.model(m).status, q.model(m).status);
      // Bit for bit: == on every entry, not a tolerance.
      EXPECT_TRUE((p.model(m).K.array() == q.model(m).K.array()).all())
          << "point " << i << " model " << to_string(m);
      EXPECT_TRUE((p.model(m).C.array() == q.model(m).C.array()).all());
    }
  }
}
}  // namespace

TEST(Sweep, GridPointEqualsSingleRunAtThatPose) {
  // The sweep reuses one solver workspace per worker and evaluates the pose from the sweep's
  // PoseSpec; a single `stiffx run` builds everything fresh from Case::poses. Both solve the same
  // pose and the same SPD systems: agreement to 1e-12 of |K| (round-off of a reused symbolic
  // analysis would be the only difference, and there is none expected).
  const Case c = zhang_with_grid(5);
  const SweepSpec& s = c.sweeps.at(0);
  const SweepRun r = run_sweep(c, s, three_models(1));
  for (int idx : {0, 7, 12, 24}) {  // corners, an off-axis point, the centre
    Case single = c;
    single.poses = {*s.points[static_cast<std::size_t>(idx)].pose};
    single.variants.clear();
    single.checks.clear();
    RunOptions ro;
    ro.models = three_models(1).models;
    ro.attribution = false;
    const CaseRun run = run_case(single, ro);
    for (ModelKind m : {ModelKind::analytic, ModelKind::paper_method, ModelKind::beam}) {
      const Mat6& Ks = r.points[static_cast<std::size_t>(idx)].model(m).K;
      const Mat6& K1 = run.first().model(m).K;
      ASSERT_TRUE(run.first().model(m).available()) << to_string(m);
      EXPECT_LE((Ks - K1).cwiseAbs().maxCoeff(), 1e-12 * K1.cwiseAbs().maxCoeff())
          << "point " << idx << " model " << to_string(m);
    }
  }
}

TEST(Sweep, CentreOfTheGridIsTheHomePoseOfTheCase) {
  // alpha = beta = 0 at z = 853 mm is the case's own home pose: its beam K33 equals the one the
  // single-pose baseline pins (the same solve, 1e-12).
  const Case c = zhang_with_grid(5);
  const SweepRun r = run_sweep(c, c.sweeps[0], three_models(1));
  RunOptions ro;
  ro.models = {true, true, false, true};
  const CaseRun run = run_case(c, ro);
  const Mat6& K = r.points[12].model(ModelKind::beam).K;
  EXPECT_NEAR(K(2, 2), run.first().model(ModelKind::beam).K(2, 2), 1e-12 * K(2, 2));
}

TEST(Sweep, ParallelResultsAreBitIdenticalToSerial) {
  const Case c = zhang_with_grid(7);
  const SweepRun serial = run_sweep(c, c.sweeps[0], three_models(1));
  const SweepRun parallel = run_sweep(c, c.sweeps[0], three_models(2));
  EXPECT_EQ(parallel.n_threads, 2);
  expect_identical(serial, parallel);
  EXPECT_EQ(sweep_json(serial), sweep_json(parallel));
}

TEST(Sweep, WorkspaceReuseIsBitIdenticalToFreshAnalysis) {
  const Case c = zhang_with_grid(5);
  SweepOptions fresh = three_models(1);
  fresh.reuse_workspace = false;
  expect_identical(run_sweep(c, c.sweeps[0], three_models(1)), run_sweep(c, c.sweeps[0], fresh));
}

TEST(Sweep, ShardsMergedEqualTheUnshardedSweepByteForByte) {
  // Each shard is written to JSON and read back, as `--shard` and `--merge` do through files.
  const Case c = zhang_with_grid(5);
  const SweepRun whole = run_sweep(c, c.sweeps[0], three_models(2));
  std::vector<SweepRun> parts;
  for (int i : {2, 0, 1}) {  // out of order on purpose
    SweepOptions o = three_models(1);
    o.shard = i;
    o.n_shards = 3;
    const SweepRun part = run_sweep(c, c.sweeps[0], o);
    EXPECT_TRUE(part.checks.empty());
    parts.push_back(read_sweep_part(sweep_json(part), c, "part.json"));
  }
  const SweepRun merged = merge_sweeps(parts);
  expect_identical(whole, merged);
  EXPECT_EQ(sweep_json(whole), sweep_json(merged));
  // The identity fields are among the identical bytes: the merged run's identity is the
  // unsharded run's (shard 0 of 1, the same digests, mesh level and values checksum).
  const SweepIdentity a = read_sweep_identity(sweep_json(whole), "whole");
  const SweepIdentity b = read_sweep_identity(sweep_json(merged), "merged");
  check_same_run(a, b);
  EXPECT_EQ(a.values_checksum, b.values_checksum);
  EXPECT_EQ(b.shard, 0);
  EXPECT_EQ(b.n_shards, 1);
  EXPECT_EQ(b.mesh_level, "default");
  EXPECT_EQ(b.case_digest, case_digest(c));
  EXPECT_EQ(sweep_csv(whole), sweep_csv(merged));
  EXPECT_EQ(sweep_vts(whole), sweep_vts(merged));
}

TEST(Sweep, MergeRefusesAMissingOrRepeatedShard) {
  const Case c = zhang_with_grid(3);
  SweepOptions o = three_models(1);
  o.n_shards = 2;
  const SweepRun p0 = run_sweep(c, c.sweeps[0], o);
  EXPECT_THROW(merge_sweeps({p0}), InputError);
  EXPECT_THROW(merge_sweeps({p0, p0}), InputError);
}

TEST(Sweep, UnreachablePoseIsRecordedAndTheSweepGoesOn) {
  // Gu type I: legs of fixed length (0.39-0.48 m) on vertical rails; a platform 5 m to the side
  // of the rails is out of reach of every leg, the trajectory's own points are reachable.
  std::string text = read_file(kCases + "gu2020_type1_4_2prr.yaml");
  text = text.substr(0, text.find("\nsweep:"));  // the case's own sweeps are not under test
  text +=
      "\nsweep:\n  - name: reach\n    trajectory:\n      points: [{x: 0, y: -1.3377}, {x: 5, y: "
      "-1.3}, {x: 0.05, y: -1.3}]\n";
  const Case c = load_case_from_string(text, kCases + "gu2020_type1_4_2prr.yaml");
  const SweepRun r = run_sweep(c, c.sweeps[0], three_models(1));
  ASSERT_EQ(r.points.size(), 3u);
  EXPECT_TRUE(r.points[0].placed);
  EXPECT_FALSE(r.points[1].placed);
  EXPECT_NE(r.points[1].status.find("unreachable"), std::string::npos) << r.points[1].status;
  EXPECT_FALSE(r.points[1].model(ModelKind::beam).available());
  EXPECT_TRUE(r.points[2].placed);
  EXPECT_TRUE(r.points[2].model(ModelKind::beam).available());
  EXPECT_NE(sweep_csv(r).find("unreachable"), std::string::npos);
}

TEST(Sweep, TrajectoryOfGuEq39MatchesTheCasePoseAtTEqualsOne) {
  // x = -0.15 + 0.15 t, y = 1.338 sin(0.3957 t - 1.9897): at t = 1, x = 0 and y = 1.338
  // sin(-1.594) (the case's own pose rounds it to -1.3377 m); the pose solve meets the given
  // coordinates to its closure tolerance (1e-12 m here is far above its residual).
  std::string text = read_file(kCases + "gu2020_type1_4_2prr.yaml");
  text = text.substr(0, text.find("\nsweep:"));  // the case's own sweeps are not under test
  text +=
      "\nsweep:\n  - name: eq39\n    trajectory:\n      t: [0, 2, 3]\n      x: {offset: -0.15, "
      "slope: 0.15}\n      y: {amplitude: 1.338, frequency: 0.3957, phase: -1.9897}\n";
  const Case c = load_case_from_string(text, kCases + "gu2020_type1_4_2prr.yaml");
  const SweepRun r = run_sweep(c, c.sweeps[0], three_models(1));
  ASSERT_TRUE(r.points[1].placed);
  EXPECT_NEAR(r.points[1].coordinates[0], 0.0, 1e-12);
  EXPECT_NEAR(r.points[1].coordinates[1], 1.338 * std::sin(0.3957 - 1.9897), 1e-12);
  const SweepIntegrals g = sweep_integrals(r, ModelKind::beam);
  EXPECT_EQ(g.n_points, 3);
  EXPECT_GT(g.asi, 0);
}

TEST(Sweep, DesignSweepChangesTheSectionAndScalesAxialStiffness) {
  // K33 of the Zhang home pose is 4 EA/l (z/l)²: with the rod diameter doubled, A and K33 grow
  // 4× exactly (shear does not enter K33), independently of everything else in the model.
  std::string text = read_file(kCases + "zhang2018_2rpu2spr_home.yaml");
  text = text.substr(0, text.find("\nsweep:"));
  text += "\nsweep:\n  - name: d\n    design: {sections: [rod30], field: d, values: [30, 60]}\n";
  const Case c = load_case_from_string(text, kCases + "zhang2018_2rpu2spr_home.yaml");
  const SweepRun r = run_sweep(c, c.sweeps[0], three_models(1));
  for (ModelKind m : {ModelKind::analytic, ModelKind::beam}) {
    const double k1 = r.points[0].model(m).K(2, 2), k2 = r.points[1].model(m).K(2, 2);
    EXPECT_NEAR(k2 / k1, 4.0, 1e-9) << to_string(m);
  }
}

TEST(Sweep, LoaderRefusesABandThatContainsZero) {
  std::string text = read_file(kCases + "zhang2018_2rpu2spr_home.yaml");
  text = text.substr(0, text.find("\nsweep:"));
  text +=
      "\nsweep:\n  - name: s\n    grid: {alpha: [-10, 10, 3]}\n    checks:\n      - {name: c, "
      "kind: symmetric, axis: alpha, model: beam, quantity: \"K[1,1]\", claim: x, why: "
      "\"a band around zero\", expect_deviation: [-0.1, 0.1]}\n";
  EXPECT_THROW(load_case_from_string(text, "t.yaml"), InputError);
}

TEST(Sweep, SymmetryCheckFindsTheMirrorOfAnAxis) {
  // Zhang's mechanism is symmetric under y → −y (chains 2 and 4 mirror each other, 1 and 3 lie
  // in the xz plane), so K11 at (α, β) equals K11 at (−α, β); the check's statistic is round-off.
  std::string text = read_file(kCases + "zhang2018_2rpu2spr_home.yaml");
  text = text.substr(0, text.find("\nsweep:"));
  text +=
      "\nsweep:\n  - name: s\n    grid: {alpha: [-20, 20, 5], beta: [-20, 20, 3]}\n    "
      "checks:\n      - {name: c, kind: symmetric, axis: alpha, model: analytic, quantity: "
      "\"K[1,1]\", claim: x, why: \"mirror symmetry of the mechanism\", tolerance: 1e-9}\n";
  const Case c = load_case_from_string(text, "t.yaml");
  const SweepRun r = run_sweep(c, c.sweeps[0], three_models(1));
  ASSERT_EQ(r.checks.size(), 1u);
  EXPECT_TRUE(r.checks[0].evaluated) << r.checks[0].detail;
  EXPECT_TRUE(r.checks[0].passed) << r.checks[0].value << " " << r.checks[0].detail;
}

TEST(SweepCli, ShardsThenMergeWriteTheSameFilesAsOneRun) {
  // End to end through the command line and the file system, as an array job would do it.
  const std::string dir = ::testing::TempDir() + "stiffx_sweep_cli";
  const std::string bin = STIFFX_BIN;
  const std::string cs = kCases + "zhang2018_2rpu2spr_home.yaml";
  const std::string sw = " --sweep fig6_7_eigenvalues_vs_height ";
  ASSERT_EQ(std::system(("rm -rf " + dir).c_str()), 0);
  ASSERT_EQ(std::system((bin + " sweep " + cs + sw + "--out " + dir + "/whole >/dev/null").c_str()),
            0);
  for (int i = 0; i < 2; ++i)
    ASSERT_EQ(std::system((bin + " sweep " + cs + sw + "--threads 1 --shard " + std::to_string(i) +
                           "/2 --out " + dir + "/parts >/dev/null")
                              .c_str()),
              0);
  const std::string name = "zhang2018_2rpu2spr_home_sweep_fig6_7_eigenvalues_vs_height";
  ASSERT_EQ(std::system((bin + " sweep --merge " + dir + "/parts/" + name + "_part1of2 " + dir +
                         "/parts/" + name + "_part0of2 --out " + dir + "/merged >/dev/null")
                            .c_str()),
            0);
  for (const char* f : {"sweep.json", "sweep.csv", "sweep.vts", "report.html"})
    EXPECT_EQ(read_file(dir + "/whole/" + name + "/" + f),
              read_file(dir + "/merged/" + name + "/" + f))
        << f;
  EXPECT_FALSE(read_file(dir + "/whole/" + name + "/sweep.csv").empty());
}

TEST(SweepCli, BadShardIsACommandLineError) {
  const std::string cmd = std::string(STIFFX_BIN) + " sweep " + kCases +
                          "zhang2018_2rpu2spr_home.yaml --shard 3/3 --out /tmp >/dev/null 2>&1";
  const int rc = std::system(cmd.c_str());
  EXPECT_EQ(WEXITSTATUS(rc), 2);
}

TEST(Sweep, CommandLineSweepEqualsTheSameSweepDeclaredInTheCaseFile) {
  // `stiffx sweep CASE --define ENTRY` declares a sweep outside the file: it must be the sweep the
  // file would declare with that entry, bit for bit at every point (one parser, one run).
  const std::string entry = "{name: d, design: {sections: [rod30], field: d, range: [20, 40, 3]}}";
  const std::string file = kCases + "zhang2018_2rpu2spr_home.yaml";
  const Case defined = load_case(file, {entry});
  ASSERT_EQ(defined.defined_sweeps.size(), 1u);
  ASSERT_EQ(defined.sweeps.back().name, "d");
  std::string text = read_file(file);
  text = text.substr(0, text.find("\nsweep:")) + "\nsweep:\n  - " + entry + "\n";
  const Case in_file = load_case_from_string(text, file);
  const SweepRun a = run_sweep(defined, defined.sweeps.back(), three_models(1));
  const SweepRun b = run_sweep(in_file, in_file.sweeps[0], three_models(1));
  expect_identical(a, b);
  EXPECT_EQ(a.points.size(), 3u);
}

TEST(Sweep, CommandLineSweepErrorsNameTheDefineAndTheField) {
  const std::string file = kCases + "zhang2018_2rpu2spr_home.yaml";
  const auto message = [&](const std::vector<std::string>& d) {
    try {
      load_case(file, d);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message({"{name: ok, grid: {alpha: [-1, 1, 3]}}", "{name: x, grid: {alfa: [0, 1, 2]}}"})
                .find("--define 2:1: field 'grid"),
            std::string::npos);
  EXPECT_NE(message({"{name: fig4_alpha_beta, grid: {alpha: [-1, 1, 3]}}"})
                .find("duplicate sweep name 'fig4_alpha_beta'"),
            std::string::npos);
  EXPECT_NE(message({"[1, 2"}).find("--define 1"), std::string::npos);
  EXPECT_NE(message({"just words"}).find("expected one sweep entry as a YAML mapping"),
            std::string::npos);
}

TEST(SweepCli, ShardsOfACommandLineSweepMergeToTheUnshardedOne) {
  // The parts record the --define text, so --merge re-declares the sweep without being told.
  const std::string dir = ::testing::TempDir() + "stiffx_sweep_cli_define";
  const std::string bin = STIFFX_BIN;
  const std::string cs = kCases + "zhang2018_2rpu_spr_home.yaml";
  const std::string def =
      " --define '{name: d, design: {sections: [rod30], field: d, "
      "range: [20, 40, 5]}}' ";
  ASSERT_EQ(std::system(("rm -rf " + dir).c_str()), 0);
  ASSERT_EQ(
      std::system((bin + " sweep " + cs + def + "--out " + dir + "/whole >/dev/null").c_str()), 0);
  for (int i = 0; i < 2; ++i)
    ASSERT_EQ(std::system((bin + " sweep " + cs + def + "--shard " + std::to_string(i) +
                           "/2 --out " + dir + "/parts >/dev/null")
                              .c_str()),
              0);
  const std::string name = "zhang2018_2rpu_spr_home_sweep_d";
  ASSERT_EQ(std::system((bin + " sweep --merge " + dir + "/parts/" + name + "_part0of2 " + dir +
                         "/parts/" + name + "_part1of2 --out " + dir + "/merged >/dev/null")
                            .c_str()),
            0);
  for (const char* f : {"sweep.json", "sweep.csv"})
    EXPECT_EQ(read_file(dir + "/whole/" + name + "/" + f),
              read_file(dir + "/merged/" + name + "/" + f))
        << f;
  EXPECT_NE(read_file(dir + "/whole/" + name + "/sweep.json").find("defined_sweeps"),
            std::string::npos);
  // Only the declared sweep ran (the case file's fig8 sweep was not asked for).
  EXPECT_FALSE(
      std::ifstream(dir + "/whole/zhang2018_2rpu_spr_home_sweep_fig8_alpha_beta/sweep.json"));
}

TEST(Sweep, PointsAboveTheSingularityConditionAreReportedAndStillEvaluated) {
  // singularity_condition flags the points whose exact model's dimensionless K (rotations scaled
  // by the platform radius r = 0.278 m) has cond above it. A second computation of that number
  // from each point's K (eigenvalues of D K D) must flag exactly the same points, and a flagged
  // point keeps every model's K: the sweep goes on.
  std::string text = read_file(kCases + "zhang2018_2rpu2spr_home.yaml");
  text = text.substr(0, text.find("\nsweep:"));
  const std::string grid =
      "\nsweep:\n  - name: t\n    grid: {alpha: [-40, 40, 5], beta: [-40, 40, 5]}\n";
  const Case probe = load_case_from_string(text + grid + "    singularity_condition: 10\n",
                                           kCases + "zhang2018_2rpu2spr_home.yaml");
  const SweepRun all = run_sweep(probe, probe.sweeps[0], three_models(1));
  std::vector<double> cond;
  for (const SweepPoint& p : all.points) {
    const Mat6& K = p.model(ModelKind::analytic).K;
    Vec6 d;
    d << 1, 1, 1, 1 / 0.278, 1 / 0.278, 1 / 0.278;
    const Eigen::SelfAdjointEigenSolver<Mat6> eig(d.asDiagonal() * K * d.asDiagonal());
    cond.push_back(eig.eigenvalues().maxCoeff() / eig.eigenvalues().minCoeff());
    // 1e-9: the same symmetric 6×6 eigenproblem solved twice (symmetrized or not).
    EXPECT_NEAR(p.condition, cond.back(), 1e-9 * cond.back());
    EXPECT_TRUE(p.near_singular);  // every pose of this mechanism has cond > 10
  }
  // A limit between the smallest and the largest condition over the grid flags some, not all.
  std::vector<double> sorted = cond;
  std::sort(sorted.begin(), sorted.end());
  const double limit = std::sqrt(sorted.front() * sorted.back());
  ASSERT_GT(sorted.back(), 1.5 * sorted.front());
  std::ostringstream lim;
  lim.precision(17);
  lim << limit;
  const Case c =
      load_case_from_string(text + grid + "    singularity_condition: " + lim.str() + "\n",
                            kCases + "zhang2018_2rpu2spr_home.yaml");
  const SweepRun r = run_sweep(c, c.sweeps[0], three_models(1));
  int flagged = 0;
  for (std::size_t i = 0; i < r.points.size(); ++i) {
    const SweepPoint& p = r.points[i];
    EXPECT_EQ(p.near_singular, cond[i] > limit) << i;
    flagged += p.near_singular ? 1 : 0;
    if (p.near_singular) {
      EXPECT_EQ(p.status.rfind("near a singularity", 0), 0u) << p.status;
    }
    for (ModelKind m : {ModelKind::analytic, ModelKind::paper_method, ModelKind::beam})
      EXPECT_TRUE(p.model(m).available()) << i << " " << to_string(m);
  }
  EXPECT_GT(flagged, 0);
  EXPECT_LT(flagged, static_cast<int>(r.points.size()));
  // Read back through sweep.json (shards and --merge): the same flags and conditions.
  const SweepRun back = read_sweep_part(sweep_json(r), c, "t.json");
  for (std::size_t i = 0; i < r.points.size(); ++i) {
    EXPECT_EQ(back.points[i].near_singular, r.points[i].near_singular);
    EXPECT_EQ(back.points[i].condition, r.points[i].condition);
  }
}

namespace {
// The Stewart case with 100 mm cylinders, swept through z = 0, where the platform lies in the
// base plane and every leg is horizontal: exactly singular (no leg resists z, θx or θy), the
// coordinates being exact there. z = ±10 mm is near that singularity (dimensionless condition
// 1.5e3–1.6e3 measured), z = ±20 mm further (3.7e2–4.0e2); the limit 1e3 lies between.
Case stewart_through_the_flat_singularity() {
  std::string text = read_file(kCases + "stewart_6sps.yaml");
  for (std::size_t at = text.find("length: 400}"); at != std::string::npos;
       at = text.find("length: 400}", at))
    text.replace(at, 12, "length: 100}");
  text +=
      "\nsweep:\n  - name: flat\n    grid: {z: [-20, 20, 5], gamma: [-10, 10, 3]}\n"
      "    fixed: {x: 0, y: 0}\n    singularity_condition: 1000\n";
  return load_case_from_string(text, kCases + "stewart_6sps.yaml");
}

// The beam model at point i in a fresh workspace, by the full diagnosis (the SVD at every pose)
// or with the rank certificate: K, or the sweep's status text of a singular model, and whether
// the certificate settled the diagnosis.
struct BeamAtPoint {
  Mat6 K = Mat6::Zero();
  std::string status = "ok";
  bool certified = false;
};
BeamAtPoint beam_at(const Case& c, const SweepSpec& s, std::size_t i, bool rank_certificate) {
  const Placement pl = solve_pose(c, *s.points[i].pose);
  BeamOptions bo;
  bo.elements_per_segment = beam_elements_per_segment(c.mesh, MeshLevel::standard);
  const BeamModel bm = build_beam_model(c, pl, bo);
  fem::PlatformStiffnessOptions so;
  so.twist_path = false;
  so.mechanism.rank_certificate = rank_certificate;
  fem::PlatformStiffnessData data;
  BeamAtPoint out;
  try {
    fem::compute_platform_stiffness(bm.model, bm.reference_node, so, data);
  } catch (const SingularStiffness& e) {
    out.status = std::string("singular here: ") + e.what();
    return out;
  }
  out.K = data.K;
  out.certified = data.mechanisms.certified;
  return out;
}
}  // namespace

TEST(Sweep, SingularPoseInsideTheGridIsReportedWithItsFreeTwistAsByTheFullDiagnosis) {
  // The sweep settles most poses by the rank certificate (fem/mechanism.hpp) instead of the SVD.
  // Every point must still be what the full diagnosis says: bit for bit the same K where the
  // model is sound, and at the singular poses the same SingularStiffness text, naming the free
  // motions, the joints and the twist of the body that moves most.
  const Case c = stewart_through_the_flat_singularity();
  const SweepSpec& s = c.sweeps.at(0);
  const SweepRun r = run_sweep(c, s, three_models(1));
  ASSERT_EQ(r.points.size(), 15u);
  int n_singular = 0, n_near = 0;
  for (std::size_t i = 0; i < r.points.size(); ++i) {
    const SweepPoint& p = r.points[i];
    const double z = p.coordinates(2);
    const BeamAtPoint full = beam_at(c, s, i, false), fast = beam_at(c, s, i, true);
    const Mat6& K = full.K;
    const std::string& status = full.status;
    EXPECT_FALSE(full.certified);
    EXPECT_EQ(fast.status, full.status) << i;
    // Far from the singularity the certificate settles the pose (no SVD); next to it, the SVD.
    if (std::abs(z) > 0.015) {
      EXPECT_TRUE(fast.certified) << i;
    }
    if (z == 0) {
      EXPECT_FALSE(fast.certified) << i;
    }
    EXPECT_TRUE((fast.K.array() == K.array()).all()) << i;
    const ModelStatus& beam = p.model(ModelKind::beam).status;
    if (z == 0) {
      ++n_singular;
      EXPECT_FALSE(p.model(ModelKind::beam).available()) << i;
      EXPECT_EQ(beam.text(), status) << i;
      EXPECT_EQ(status.rfind("singular here: mechanism: 3 unrestrained zero-energy motion(s) "
                             "(after suppressing 6 idle mode(s))",
                             0),
                0u)
          << status;
      EXPECT_NE(status.find("; twist of body "), std::string::npos) << status;
      EXPECT_NE(status.find("ω·L = ("), std::string::npos) << status;
      EXPECT_FALSE(p.model(ModelKind::analytic).available()) << i;  // singular there too
      continue;
    }
    ASSERT_EQ(status, "ok") << i;
    ASSERT_TRUE(p.model(ModelKind::beam).available()) << i << " " << beam.text();
    EXPECT_TRUE((p.model(ModelKind::beam).K.array() == K.array()).all()) << i;  // bit for bit
    EXPECT_EQ(p.near_singular, std::abs(z) < 0.015) << i << " condition " << p.condition;
    if (p.near_singular) {
      ++n_near;
      EXPECT_EQ(p.status.rfind("near a singularity: condition number ", 0), 0u) << p.status;
    }
  }
  EXPECT_EQ(n_singular, 3);
  EXPECT_EQ(n_near, 6);
}
