// The same numbers (docs/outputs.md, "results.json"): every case's results.json of the models that
// need no mesh (analytic, beam, paper_method, paper_matrix; attribution on, no modes) against the
// copy recorded in tests/data/recorded/. A change of any number beyond round-off, of any text, of
// a key or of the layout fails here; a deliberate change is recorded again with
// STIFFX_RECORD_OUTPUTS=1 (the test then rewrites the files and fails once, so that the diff is
// committed and explained).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "crossval/case.hpp"
#include "crossval/output/results_json.hpp"
#include "crossval/output/sweep_json.hpp"
#include "crossval/run.hpp"
#include "crossval/stages/sweep.hpp"
#include "tests/crossval/test_files.hpp"

using namespace stiffx;
using namespace stiffx::crossval;
using json = nlohmann::json;
namespace fs = std::filesystem;

namespace {

const fs::path kSource = STIFFX_SOURCE_DIR;

// The text with the checkout's path replaced (the path is the machine's, not the result's).
json without_source_path(std::string text) {
  const std::string src = kSource.string();
  for (auto at = text.find(src); at != std::string::npos; at = text.find(src, at))
    text.replace(at, src.size(), "<source>");
  return json::parse(text);
}

// The run recorded: no solid model (its mesh is gmsh's and its cost the main job's), no modes.
json run_json(const std::string& case_file) {
  RunOptions o;
  o.models = {true, true, false, true, true, false};
  o.modes = 0;
  o.coupling_attribution = false;
  json j = without_source_path(results_json(run_case(load_case(case_file), o)).dump(1));
  j.erase("stiffx_version");  // the build's identity changes with every commit
  j.erase("stiffx_commit");
  return j;
}

// Every sweep of a case with the models that need no mesh (analytic and the paper's method), its
// sweep.json without the build's identity (version and commit change with every commit).
json sweeps_json(const std::string& case_file) {
  const Case c = load_case(case_file);
  json all = json::object();
  for (const SweepSpec& s : c.sweeps) {
    SweepOptions o;
    o.models = {};
    o.models[index_of(ModelKind::analytic)] = true;
    o.models[index_of(ModelKind::paper_method)] = true;
    o.n_threads = 1;
    json j = without_source_path(sweep_json(run_sweep(c, s, o)));
    j.erase("stiffx_version");
    j.erase("stiffx_commit");
    // K and C of every point are left out (4.4 MB for the 8 sweeps): each point's `indices` keep
    // K_ii, 1/C_ii, the eigenvalue extremes, the indices and the deflections, and the full
    // matrices are held by the results.json records and the merge tests.
    for (json& p : j.at("points"))
      for (auto& [model, v] : p.at("models").items()) v.erase("K"), v.erase("C");
    all[s.name] = j;
  }
  return all;
}

// The largest |number| among the direct elements of an array (a matrix row's scale).
double array_scale(const json& a) {
  double s = 0;
  for (const json& v : a)
    if (v.is_number()) s = std::max(s, std::abs(v.get<double>()));
  return s;
}

// Equal but for round-off: numbers to 1e-12 of the larger magnitude in their array (a K or C
// row mixes 1e7 diagonals with 1e-9 round-off off-diagonals; the models are deterministic to
// ~1e-15, measured identical bytes across runs and BLAS thread counts, so 1e-12 is a margin for
// another libm or BLAS build, not for a change); everything else exactly.
void expect_same(const json& a, const json& b, const std::string& path, double scale,
                 int* reported) {
  if (*reported > 20) return;
  const auto fail = [&](const std::string& what) {
    ++*reported;
    ADD_FAILURE() << path << ": " << what;
  };
  if (a.is_number() && b.is_number()) {
    const double x = a.get<double>(), y = b.get<double>();
    // A deviation between two models is dimensionless, and where the models agree it is their
    // round-off (loaded.change_deviation: 6.9e-11 in release, 0 in the -O1 sanitizer build):
    // such a number is held to 1e-9 absolutely. A check whose tolerance is finer (1e-12 in some
    // cases) is still held by its `passed`, which is compared exactly.
    const bool deviation = path.find("deviation") != std::string::npos;
    const double tol =
        std::max(1e-12 * std::max({std::abs(x), std::abs(y), scale}), deviation ? 1e-9 : 0.0);
    if (!(std::abs(x - y) <= tol)) fail("recorded " + a.dump() + ", now " + b.dump());
    return;
  }
  if (a.type() != b.type()) return fail("recorded " + a.dump() + ", now " + b.dump());
  if (a.is_object()) {
    for (auto it = a.begin(); it != a.end(); ++it)
      if (!b.contains(it.key()))
        fail("key '" + it.key() + "' recorded, now missing");
      else
        expect_same(*it, b.at(it.key()), path + "." + it.key(), 0, reported);
    for (auto it = b.begin(); it != b.end(); ++it)
      if (!a.contains(it.key())) fail("key '" + it.key() + "' is new");
  } else if (a.is_array()) {
    if (a.size() != b.size())
      return fail("recorded " + std::to_string(a.size()) + " elements, now " +
                  std::to_string(b.size()));
    const double s = std::max(array_scale(a), array_scale(b));
    for (std::size_t i = 0; i < a.size(); ++i)
      expect_same(a[i], b[i], path + "[" + std::to_string(i) + "]", s, reported);
  } else if (a != b) {
    fail("recorded " + a.dump() + ", now " + b.dump());
  }
}

// Compares `now` with the recorded file (or records it, with STIFFX_RECORD_OUTPUTS set).
void check_recorded(const json& now, const fs::path& recorded, const std::string& name,
                    int indent) {
  if (std::getenv("STIFFX_RECORD_OUTPUTS") != nullptr) {
    std::ofstream(recorded) << now.dump(indent) << "\n";
    ADD_FAILURE() << "recorded " << recorded << ": commit it with the reason of the change";
    return;
  }
  ASSERT_TRUE(fs::exists(recorded)) << recorded << " missing: run with STIFFX_RECORD_OUTPUTS=1";
  int reported = 0;
  expect_same(json::parse(stiffx::test::read_file(recorded)), now, name, 0, &reported);
}

// The six cases of cases/, by file stem.
std::vector<fs::path> case_files() {
  std::vector<fs::path> out;
  for (const auto& entry : fs::directory_iterator(kSource / "cases"))
    if (entry.path().extension() == ".yaml") out.push_back(entry.path());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

TEST(RecordedOutputs, EveryCaseWritesTheRecordedResultsJsonToRoundOff) {
  const auto files = case_files();
  EXPECT_EQ(files.size(), 6u);
  for (const fs::path& f : files) {
    const std::string name = f.stem().string();
    check_recorded(run_json(f.string()), kSource / "tests/data/recorded" / (name + ".results.json"),
                   name, 1);
  }
}

TEST(RecordedOutputs, EverySweepOfEveryCaseWritesTheRecordedSweepJsonToRoundOff) {
  int n = 0;
  for (const fs::path& f : case_files()) {
    const std::string name = f.stem().string();
    const json now = sweeps_json(f.string());
    if (now.empty()) continue;  // a case without sweeps
    n += static_cast<int>(now.size());
    // One line: 2.1 MB for the 8 sweeps.
    check_recorded(now, kSource / "tests/data/recorded" / (name + ".sweeps.json"), name, -1);
  }
  EXPECT_EQ(n, 8);  // the sweeps the cases declare
}
