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

#include "crossval/case.hpp"
#include "crossval/output/results_json.hpp"
#include "crossval/run.hpp"
#include "tests/crossval/test_files.hpp"

using namespace stiffx;
using namespace stiffx::crossval;
using json = nlohmann::json;
namespace fs = std::filesystem;

namespace {

const fs::path kSource = STIFFX_SOURCE_DIR;

// The run recorded: no solid model (its mesh is gmsh's and its cost the main job's), no modes.
json run_json(const std::string& case_file) {
  RunOptions o;
  o.models = {true, true, false, true, true, false};
  o.modes = 0;
  o.coupling_attribution = false;
  std::string text = results_json(run_case(load_case(case_file), o)).dump(1);
  // The checkout's path is the machine's, not the result's.
  const std::string src = kSource.string();
  for (auto at = text.find(src); at != std::string::npos; at = text.find(src, at))
    text.replace(at, src.size(), "<source>");
  return json::parse(text);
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
    const double tol = 1e-12 * std::max({std::abs(x), std::abs(y), scale});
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

}  // namespace

TEST(RecordedOutputs, EveryCaseWritesTheRecordedResultsJsonToRoundOff) {
  const bool record = std::getenv("STIFFX_RECORD_OUTPUTS") != nullptr;
  int n = 0;
  for (const auto& entry : fs::directory_iterator(kSource / "cases")) {
    if (entry.path().extension() != ".yaml") continue;
    const std::string name = entry.path().stem().string();
    const fs::path recorded = kSource / "tests/data/recorded" / (name + ".results.json");
    const json now = run_json(entry.path().string());
    ++n;
    if (record) {
      std::ofstream(recorded) << now.dump(1) << "\n";
      ADD_FAILURE() << "recorded " << recorded << ": commit it with the reason of the change";
      continue;
    }
    ASSERT_TRUE(fs::exists(recorded)) << recorded << " missing: run with STIFFX_RECORD_OUTPUTS=1";
    int reported = 0;
    expect_same(json::parse(stiffx::test::read_file(recorded)), now, name, 0, &reported);
  }
  EXPECT_EQ(n, 6);  // the six cases of cases/
}
