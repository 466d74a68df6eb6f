// Sweep parts and `stiffx sweep --merge`: a part carries its identity (stiffx build,
// resolved case and sweep, models, mesh level, shard, points, a checksum of the values), and
// --merge refuses every part that is not of the run being merged, each refusal with its phrase.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/errors.hpp"
#include "crossval/case.hpp"
#include "crossval/output/sweep_json.hpp"
#include "crossval/stages/sweep.hpp"
#include "crossval/sweep_part.hpp"
#include "tests/crossval/test_files.hpp"

using stiffx::test::read_file;

using namespace stiffx;
using namespace stiffx::crossval;
using json = nlohmann::json;

namespace {

const std::string kCases = std::string(STIFFX_SOURCE_DIR) + "/cases/";
const std::string kZhang = kCases + "zhang2018_2rpu2spr_home.yaml";

// The Zhang case without its sweeps, then `sweeps` (YAML list entries) and `edit` applied.
Case zhang_with(const std::string& sweeps, const std::string& from = "",
                const std::string& to = "") {
  std::string text = read_file(kZhang);
  text = text.substr(0, text.find("\nsweep:"));
  if (!from.empty()) {
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
  }
  return load_case_from_string(text + "\nsweep:\n" + sweeps, kZhang);
}

const std::string kGrid = "  - name: t\n    grid: {alpha: [-40, 40, 3], beta: [-40, 40, 3]}\n";

SweepOptions analytic_only(int shard = 0, int n_shards = 1) {
  SweepOptions o;
  o.models = {};
  o.models[index_of(ModelKind::analytic)] = true;
  o.models[index_of(ModelKind::paper_method)] = true;
  o.n_threads = 1;
  o.shard = shard;
  o.n_shards = n_shards;
  return o;
}

std::string part_text(const Case& c, int shard, int n_shards, SweepOptions o = analytic_only()) {
  o.shard = shard;
  o.n_shards = n_shards;
  return sweep_json(run_sweep(c, c.sweeps.at(0), o));
}

// The message of the InputError `f` throws ("no error" when it does not).
std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

// A part's text with one edit of its JSON (the checksum left as written).
std::string edited(const std::string& text, const std::function<void(json&)>& edit) {
  json j = json::parse(text);
  edit(j);
  return j.dump(1) + "\n";
}

#define EXPECT_PHRASE(message, phrase) \
  EXPECT_NE((message).find(phrase), std::string::npos) << (message)

}  // namespace

TEST(SweepPart, RecordsItsIdentity) {
  const Case c = zhang_with(kGrid);
  SweepOptions o = analytic_only();
  o.mesh_level = MeshLevel::quick;
  const std::string text = part_text(c, 1, 2, o);
  const SweepIdentity id = read_sweep_identity(text, "p.json");
  EXPECT_EQ(id.format, "stiffx-sweep-3");
  EXPECT_EQ(id.stiffx_version, stiffx_version());
  EXPECT_EQ(id.stiffx_commit, stiffx_commit());
  EXPECT_FALSE(id.stiffx_commit.empty());
  EXPECT_EQ(id.case_digest, case_digest(c));
  EXPECT_EQ(id.sweep_digest, sweep_digest(c.sweeps[0]));
  EXPECT_EQ(id.mesh_level, "quick");
  EXPECT_EQ(id.shard, 1);
  EXPECT_EQ(id.n_shards, 2);
  EXPECT_EQ(id.n_points_total, 9u);
  EXPECT_EQ((std::vector<std::string>{"analytic", "paper_method"}), id.models);
  const SweepRun back = read_sweep_part(text, c, "p.json");
  EXPECT_EQ(back.mesh_level, MeshLevel::quick);
  EXPECT_EQ(back.points.size(), 4u);  // points 1, 3, 5, 7
  EXPECT_EQ(id.values_checksum, values_checksum(back));
}

TEST(SweepPart, DigestsChangeWithTheResolvedCaseAndSweep) {
  const Case c = zhang_with(kGrid);
  const Case stiffer = zhang_with(kGrid, "E: 2.06e11", "E: 2.06e10");
  const Case moved = zhang_with(kGrid, "z: 853", "z: 854");
  EXPECT_NE(case_digest(c), case_digest(stiffer));
  EXPECT_EQ(sweep_digest(c.sweeps[0]), sweep_digest(stiffer.sweeps[0]));
  EXPECT_NE(case_digest(c), case_digest(moved));
  const Case variant = zhang_with(kGrid, "chain2.U: {type: R, axis: [1, 0, 0]}",
                                  "chain2.U: {type: R, axis: [0, 1, 0]}");
  EXPECT_NE(case_digest(c), case_digest(variant));
  const Case regridded =
      zhang_with("  - name: t\n    grid: {alpha: [-30, 30, 3], beta: [-40, 40, 3]}\n");
  EXPECT_EQ(case_digest(c), case_digest(regridded));
  EXPECT_NE(sweep_digest(c.sweeps[0]), sweep_digest(regridded.sweeps[0]));
}

TEST(SweepMerge, PartsOfDifferentCasesAreRefusedNamingBothAndTheField) {
  // Same case name, sweep and count; E = 20.6 GPa against 206 GPa.
  const Case c = zhang_with(kGrid);
  const Case soft = zhang_with(kGrid, "E: 2.06e11", "E: 2.06e10");
  const SweepIdentity a = read_sweep_identity(part_text(c, 0, 2), "a.json");
  const SweepIdentity b = read_sweep_identity(part_text(soft, 1, 2), "b.json");
  const std::string m = error_of([&] { check_same_run(a, b); });
  EXPECT_PHRASE(m, "parts a.json and b.json differ in case_digest");
  EXPECT_PHRASE(m, "field 'case_digest'");
  // And against the case as loaded now.
  const std::string n = error_of([&] { read_sweep_part(part_text(soft, 1, 2), c, "b.json"); });
  EXPECT_PHRASE(n, "b.json: field 'case_digest': expected " + case_digest(c));
  EXPECT_PHRASE(n, "resolves differently now than when this part was written");
}

TEST(SweepMerge, APartOfACaseEditedSinceIsRefusedNotRelabelled) {
  // Parts computed for z 500-700 mm; the case then says 400-800 mm with the same count.
  const std::string old_sweep = "  - name: t\n    grid: {z: [500, 700, 3]}\n";
  const Case before = zhang_with(old_sweep);
  const Case after = zhang_with("  - name: t\n    grid: {z: [400, 800, 3]}\n");
  const std::string part = part_text(before, 0, 2);
  const std::string m = error_of([&] { read_sweep_part(part, after, "p.json"); });
  EXPECT_PHRASE(m, "p.json: field 'sweep_digest'");
  EXPECT_PHRASE(m, "resolves differently now");
}

TEST(SweepMerge, PartsOfTwoDefineTextsAreRefused) {
  const std::string d1 = "{name: d, grid: {alpha: [-10, 10, 3]}}";
  const std::string d2 = "{name: d, grid: {alpha: [-20, 20, 3]}}";
  const Case c1 = load_case(kZhang, {d1});
  const Case c2 = load_case(kZhang, {d2});
  SweepOptions o = analytic_only(0, 2);
  const SweepIdentity a = read_sweep_identity(sweep_json(run_sweep(c1, c1.sweeps.back(), o)), "a");
  o.shard = 1;
  const SweepIdentity b = read_sweep_identity(sweep_json(run_sweep(c2, c2.sweeps.back(), o)), "b");
  EXPECT_PHRASE(error_of([&] { check_same_run(a, b); }), "parts a and b differ in defined_sweeps");
}

TEST(SweepMerge, AnEditedValueIsRefused) {
  const Case c = zhang_with(kGrid);
  const std::string part = part_text(c, 0, 1);
  // K doubled, C unchanged: not inverse.
  const std::string doubled = edited(part, [](json& j) {
    for (auto& row : j["points"][4]["models"]["analytic"]["K"])
      for (auto& v : row) v = 2 * v.get<double>();
  });
  const std::string m = error_of([&] { read_sweep_part(doubled, c, "p.json"); });
  EXPECT_PHRASE(m, "field 'points[4].models.analytic': expected K and C inverse to round-off");
  // A change that keeps K and C inverse: the checksum.
  const std::string status = edited(part, [](json& j) { j["points"][2]["status"] = "fine"; });
  EXPECT_PHRASE(error_of([&] { read_sweep_part(status, c, "p.json"); }),
                "field 'values_checksum': expected");
}

TEST(SweepMerge, DuplicatedMissingAndOutOfRangePointsAreRefused) {
  const Case c = zhang_with(kGrid);
  const std::string part = part_text(c, 0, 1);
  // Point 0 twice, point 3 missing: the count is right.
  const std::string dup = edited(part, [](json& j) { j["points"][3] = j["points"][0]; });
  EXPECT_PHRASE(error_of([&] { read_sweep_part(dup, c, "p.json"); }),
                "field 'points[3].index': expected each point once, found point 0 again");
  // 2^32 + 1 would wrap to 1 in an int.
  const std::string wrap = edited(part, [](json& j) { j["points"][1]["index"] = 4294967297ULL; });
  EXPECT_PHRASE(error_of([&] { read_sweep_part(wrap, c, "p.json"); }),
                "field 'points[1].index': expected an integer in [0, 8], found 4294967297");
  const std::string frac = edited(part, [](json& j) { j["points"][1]["index"] = 1.5; });
  EXPECT_PHRASE(error_of([&] { read_sweep_part(frac, c, "p.json"); }),
                "expected an integer in [0, 8], found 1.5");
  // A point of another shard.
  const std::string other = part_text(c, 1, 3);
  const std::string moved = edited(other, [](json& j) { j["points"][0]["index"] = 2; });
  EXPECT_PHRASE(error_of([&] { read_sweep_part(moved, c, "p.json"); }),
                "expected a point of shard 1/3 (index % 3 == 1), found point 2");
  // A missing point across parts: join of shards 0 and 1 of 2 with point 3 dropped from shard 1.
  std::vector<SweepRun> parts = {read_sweep_part(part_text(c, 0, 2), c, "a"),
                                 read_sweep_part(part_text(c, 1, 2), c, "b")};
  parts[1].points.erase(parts[1].points.begin() + 1);
  EXPECT_PHRASE(error_of([&] { join_sweep_parts(parts); }),
                "merge: point 3 is in no part (a missing point; shard 1/2)");
  parts[1].points.push_back(parts[0].points[0]);
  EXPECT_PHRASE(error_of([&] { join_sweep_parts(parts); }),
                "merge: point 0 is in both a and b (a duplicated point)");
}

TEST(SweepMerge, EveryShardIntegerIsValidated) {
  const Case c = zhang_with(kGrid);
  const std::string part = part_text(c, 1, 3);
  const auto refuse = [&](const char* key, const json& v, const std::string& phrase) {
    const std::string t = edited(part, [&](json& j) { j[key] = v; });
    EXPECT_PHRASE(error_of([&] { read_sweep_identity(t, "p.json"); }), phrase) << key << v;
    EXPECT_PHRASE(error_of([&] { read_sweep_part(t, c, "p.json"); }), phrase) << key << v;
  };
  refuse("n_shards", 0, "field 'n_shards': expected an integer in [1, 2147483647], found 0");
  refuse("n_shards", -1, "field 'n_shards': expected an integer in [1, 2147483647], found -1");
  refuse("n_shards", 4294967299ULL, "found 4294967299");
  refuse("shard", -1, "field 'shard': expected an integer in [0, 2], found -1");
  refuse("shard", 5, "field 'shard': expected an integer in [0, 2], found 5");
  refuse("n_points_total", 0, "field 'n_points_total': expected an integer in [1, 250000]");
  refuse("shard", "1", "field 'shard': expected an integer in [0, 2], found \"1\"");
  // A well-formed part whose shard index does not match its points.
  const std::string t = edited(part, [](json& j) { j["shard"] = 2; });
  EXPECT_PHRASE(error_of([&] { read_sweep_part(t, c, "p.json"); }),
                "expected a point of shard 2/3");
}

TEST(SweepMerge, MeshLevelsModelsAndBuildsDoNotMix) {
  const Case c = zhang_with(kGrid);
  SweepOptions quick = analytic_only(), fine = analytic_only();
  quick.mesh_level = MeshLevel::quick;
  fine.mesh_level = MeshLevel::fine;
  const SweepIdentity a = read_sweep_identity(part_text(c, 0, 2, quick), "a");
  const SweepIdentity b = read_sweep_identity(part_text(c, 1, 2, fine), "b");
  EXPECT_PHRASE(error_of([&] { check_same_run(a, b); }),
                "parts a and b differ in mesh_level (quick against fine)");
  SweepOptions one = analytic_only();
  one.models[index_of(ModelKind::paper_method)] = false;
  const SweepIdentity d = read_sweep_identity(part_text(c, 1, 2, one), "d");
  EXPECT_PHRASE(error_of([&] { check_same_run(a, d); }), "differ in models");
  const std::string other_build =
      edited(part_text(c, 0, 2), [](json& j) { j["stiffx_commit"] = "0000000"; });
  EXPECT_PHRASE(error_of([&] { read_sweep_part(other_build, c, "p.json"); }),
                "field 'stiffx_commit': expected " + std::string(stiffx_commit()) +
                    ", found 0000000: this part was written by another stiffx build");
  const std::string old_format =
      edited(part_text(c, 0, 2), [](json& j) { j["format"] = "stiffx-sweep-2"; });
  EXPECT_PHRASE(error_of([&] { read_sweep_identity(old_format, "p.json"); }),
                "field 'format': expected stiffx-sweep-3, found 'stiffx-sweep-2'");
}

TEST(SweepMerge, MalformedPartsAreInputErrors) {
  const Case c = zhang_with(kGrid);
  EXPECT_PHRASE(error_of([&] { read_sweep_identity("{", "p.json"); }),
                "expected a stiffx sweep.json, found malformed JSON");
  EXPECT_PHRASE(error_of([&] { read_sweep_identity("[]", "p.json"); }),
                "expected a JSON object, found array");
  const std::string part = part_text(c, 0, 1);
  const std::string no_points = edited(part, [](json& j) { j.erase("points"); });
  EXPECT_PHRASE(error_of([&] { read_sweep_part(no_points, c, "p.json"); }),
                "field 'points': missing");
  const std::string short_k =
      edited(part, [](json& j) { j["points"][0]["models"]["analytic"]["K"].erase(0); });
  EXPECT_PHRASE(
      error_of([&] { read_sweep_part(short_k, c, "p.json"); }),
      "field 'points[0].models.analytic.K': expected a 6×6 matrix as 6 rows of 6 numbers");
  const std::string short_row =
      edited(part, [](json& j) { j["points"][0]["models"]["analytic"]["C"][2].erase(5); });
  EXPECT_PHRASE(error_of([&] { read_sweep_part(short_row, c, "p.json"); }),
                "field 'points[0].models.analytic.C[2]': expected a row of 6 numbers");
  // The flat layout of stiffx-sweep-2 (36 numbers) is not read as a matrix.
  const std::string flat = edited(part, [](json& j) {
    json& k = j["points"][0]["models"]["analytic"]["K"];
    json a = json::array();
    for (const json& row : k)
      for (const json& v : row) a.push_back(v);
    k = a;
  });
  EXPECT_PHRASE(error_of([&] { read_sweep_part(flat, c, "p.json"); }),
                "field 'points[0].models.analytic.K': expected a 6×6 matrix");
}

TEST(SweepMerge, PartFilesAreReadLikeCaseFiles) {
  const std::string dir = ::testing::TempDir() + "stiffx_part_files";
  ASSERT_EQ(std::system(("rm -rf " + dir + " && mkdir -p " + dir).c_str()), 0);
  const std::string fifo = dir + "/fifo.json";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_PHRASE(error_of([&] { read_sweep_part_text(fifo); }),
                "expected a regular sweep part, found a FIFO (named pipe)");
  EXPECT_PHRASE(error_of([&] { read_sweep_part_text("/dev/zero"); }),
                "expected a regular sweep part, found a character device");
  EXPECT_PHRASE(error_of([&] { read_sweep_part_text(dir); }),
                "expected a regular sweep part, found a directory");
  const std::string big = dir + "/big.json";
  std::ofstream(big).put('{');
  ASSERT_EQ(::truncate(big.c_str(), static_cast<off_t>(kMaxSweepPartBytes + 1)), 0);
  EXPECT_PHRASE(error_of([&] { read_sweep_part_text(big); }),
                "expected a sweep part of at most 268435456 bytes, found 268435457 bytes");
}

TEST(SweepMerge, KAndCOfEveryModelAreInverseWellInsideTheRoundOffBound) {
  // The bound of inverse_residual (crossval/sweep_part.cpp) against the residuals measured on a
  // grid of the Zhang case with the three sweep models: residual / (n·ε·κ(Kd)) stays below 1,
  // so the bound (64·n·ε·κ², at most 0.5) is not what the measured residuals sit against.
  const Case c = zhang_with("  - name: t\n    grid: {alpha: [-40, 40, 5], beta: [-40, 40, 5]}\n");
  SweepOptions o = analytic_only();
  o.models[index_of(ModelKind::beam)] = true;
  const SweepRun r = run_sweep(c, c.sweeps[0], o);
  double worst = 0;
  int n = 0;
  for (const SweepPoint& p : r.points)
    for (ModelKind m : {ModelKind::analytic, ModelKind::paper_method, ModelKind::beam}) {
      const SweepModelValue& v = p.model(m);
      if (!v.available()) continue;
      const InverseResidual ir = inverse_residual(v.K, v.C);
      EXPECT_LE(ir.residual, ir.bound) << p.index << " " << to_string(m);
      // κ from the bound 64·n·ε·κ² (an underestimate where the cap of 0.5 applies: the ratio
      // is then overestimated).
      const double kappa2 = ir.bound / (64 * 6 * std::numeric_limits<double>::epsilon());
      worst = std::max(
          worst, ir.residual / (6 * std::numeric_limits<double>::epsilon() * std::sqrt(kappa2)));
      ++n;
    }
  EXPECT_GE(n, 60);  // 25 points × 3 models, a few may be unavailable at the grid's corners
  EXPECT_LT(worst, 1.0);
  std::cout << "largest residual / (n eps kappa): " << worst << "\n";
  Mat6 K = r.points[0].model(ModelKind::beam).K;
  EXPECT_GT(inverse_residual(2 * K, r.points[0].model(ModelKind::beam).C).residual, 0.5);
}

TEST(SweepMerge, LessThanOtherRefusesASweepOverOtherPoses) {
  // Zhang Fig 8 compares the 2RPU-SPR with the 2RPU-2SPR point by point: a sweep of the other
  // case over other poses (same count) must not be compared.
  const Case spr = load_case(kCases + "zhang2018_2rpu_spr_home.yaml");
  const SweepSpec* fig8 = nullptr;
  for (const auto& s : spr.sweeps)
    if (s.name == "fig8_alpha_beta") fig8 = &s;
  ASSERT_TRUE(fig8);
  const SweepRun r = run_sweep(spr, *fig8, analytic_only());
  const Case other = zhang_with(
      "  - name: fig4_alpha_beta\n    grid: {alpha: [-20, 20, 9], beta: [-40, 40, 9]}\n"
      "    fixed: {z: 853}\n");
  const SweepRun o = run_sweep(other, other.sweeps[0], analytic_only());
  SweepRun checked = r;
  evaluate_sweep_checks(checked, {&o});
  bool seen = false;
  for (const SweepCheckResult& k : checked.checks)
    if (k.spec->name == "fig8_k_z_below_redundant") {
      seen = true;
      EXPECT_FALSE(k.evaluated);
      EXPECT_FALSE(k.passed);
      EXPECT_PHRASE(
          k.detail,
          "not over the same points: sweep 'fig4_alpha_beta' has other values on axis alpha");
    }
  EXPECT_TRUE(seen);
  // Over the same poses it is evaluated.
  const Case same = zhang_with(
      "  - name: fig4_alpha_beta\n    grid: {alpha: [-40, 40, 9], beta: [-40, 40, 9]}\n"
      "    fixed: {z: 853}\n");
  const SweepRun s = run_sweep(same, same.sweeps[0], analytic_only());
  evaluate_sweep_checks(checked, {&s});
  for (const SweepCheckResult& k : checked.checks)
    if (k.spec->name == "fig8_k_z_below_redundant") {
      EXPECT_TRUE(k.evaluated) << k.detail;
    }
}

namespace {

// stiffx with `args` under `timeout 120` (a blocking read fails the test instead of hanging it).
int run(const std::string& args) {
  const int rc = std::system(("timeout 120 " + std::string(STIFFX_BIN) + " " + args).c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

}  // namespace

TEST(SweepMergeCli, MergeTakesNoDefineModelsOrMesh) {
  const std::string dir = ::testing::TempDir() + "stiffx_merge_opts";
  ASSERT_EQ(std::system(("rm -rf " + dir + " && mkdir -p " + dir).c_str()), 0);
  for (const char* opt : {"--define '{name: d, grid: {alpha: [-1, 1, 3]}}'", "--models analytic",
                          "--mesh fine", "--mesh default"}) {
    EXPECT_EQ(run("sweep --merge " + dir + " " + opt + " --out " + dir + " 2>" + dir + "/err"), 2)
        << opt;
    EXPECT_PHRASE(read_file(dir + "/err"), "--merge takes part results only") << opt;
  }
}

TEST(SweepMergeCli, AFifoOrDevZeroPartIsRefusedWithoutBlocking) {
  const std::string dir = ::testing::TempDir() + "stiffx_merge_fifo";
  ASSERT_EQ(std::system(("rm -rf " + dir + " && mkdir -p " + dir).c_str()), 0);
  ASSERT_EQ(::mkfifo((dir + "/p.json").c_str(), 0600), 0);
  EXPECT_EQ(run("sweep --merge " + dir + "/p.json --out " + dir + " 2>" + dir + "/err"), 1);
  EXPECT_PHRASE(read_file(dir + "/err"),
                "expected a regular sweep part, found a FIFO (named pipe)");
  EXPECT_EQ(run("sweep --merge /dev/zero --out " + dir + " 2>" + dir + "/err"), 1);
  EXPECT_PHRASE(read_file(dir + "/err"), "expected a regular sweep part, found a character device");
}

TEST(SweepMergeCli, PartsOfTwoSweepsOfOneCaseMergeIntoTwoSweeps) {
  // The README's `stiffx sweep --merge parts/*_part*of8`, here with two sweeps and 2 shards.
  const std::string dir = ::testing::TempDir() + "stiffx_merge_two";
  const std::string defs =
      " --models analytic --define '{name: a, grid: {alpha: [-10, 10, 5]}}' --define '{name: b, "
      "grid: {beta: [-10, 10, 3]}}' ";
  ASSERT_EQ(std::system(("rm -rf " + dir).c_str()), 0);
  ASSERT_EQ(run("sweep " + kZhang + defs + "--out " + dir + "/whole >/dev/null"), 0);
  for (const char* s : {"0/2", "1/2"})
    ASSERT_EQ(
        run("sweep " + kZhang + defs + "--shard " + s + " --out " + dir + "/parts >/dev/null"), 0);
  ASSERT_EQ(run("sweep --merge " + dir + "/parts/*_part*of2 --out " + dir + "/merged >/dev/null"),
            0);
  for (const char* name : {"zhang2018_2rpu2spr_home_sweep_a", "zhang2018_2rpu2spr_home_sweep_b"})
    for (const char* f : {"sweep.json", "sweep.csv"}) {
      const std::string whole = read_file(dir + "/whole/" + name + "/" + f);
      EXPECT_FALSE(whole.empty()) << name << f;
      EXPECT_EQ(whole, read_file(dir + "/merged/" + name + "/" + f)) << name << " " << f;
    }
  // One part of sweep a missing: refused, and nothing merged is written for either sweep.
  ASSERT_EQ(std::system(("rm -rf " + dir + "/merged").c_str()), 0);
  EXPECT_EQ(run("sweep --merge " + dir + "/parts/*_sweep_a_part0of2 " + dir +
                "/parts/*_sweep_b_part*of2 --out " + dir + "/merged 2>" + dir + "/err"),
            1);
  EXPECT_PHRASE(read_file(dir + "/err"), "merge: shard 1/2 is missing");
  EXPECT_FALSE(std::ifstream(dir + "/merged/zhang2018_2rpu2spr_home_sweep_b/sweep.json"));
}

TEST(SweepMergeCli, ACaseEditedBetweenOrAfterTheShardsIsRefused) {
  // The case: shard 0 at E = 206 GPa, the file edited to 20.6 GPa, shard 1; then both
  // shards at 206 GPa and the file edited before the merge.
  const std::string dir = ::testing::TempDir() + "stiffx_merge_edited";
  const std::string cs = dir + "/z.yaml";
  const std::string def = " --models analytic --define '{name: f, grid: {alpha: [-10, 10, 3]}}' ";
  const auto write_case = [&](const std::string& E) {
    std::string text = read_file(kZhang);
    text.replace(text.find("E: 2.06e11"), 10, "E: " + E);
    std::ofstream(cs) << text;
  };
  const auto shard = [&](const char* s) {
    return run("sweep " + cs + def + "--shard " + s + " --out " + dir + "/parts >/dev/null");
  };
  const std::string merge =
      "sweep --merge " + dir + "/parts/*_part*of2 --out " + dir + "/m >/dev/null 2>" + dir + "/err";
  ASSERT_EQ(std::system(("rm -rf " + dir + " && mkdir -p " + dir).c_str()), 0);
  write_case("2.06e11");
  ASSERT_EQ(shard("0/2"), 0);
  write_case("2.06e10");
  ASSERT_EQ(shard("1/2"), 0);
  EXPECT_EQ(run(merge), 1);
  EXPECT_PHRASE(read_file(dir + "/err"), "_part0of2/sweep.json and " + dir +
                                             "/parts/zhang2018_2rpu2spr_home_sweep_f_part1of2/"
                                             "sweep.json differ in case_digest");
  write_case("2.06e11");
  ASSERT_EQ(shard("1/2"), 0);
  write_case("2.1e11");
  EXPECT_EQ(run(merge), 1);
  EXPECT_PHRASE(read_file(dir + "/err"),
                "resolves differently now than when this part was written");
  EXPECT_FALSE(std::ifstream(dir + "/m/zhang2018_2rpu2spr_home_sweep_f/sweep.json"));
  write_case("2.06e11");
  EXPECT_EQ(run(merge), 0);
}
