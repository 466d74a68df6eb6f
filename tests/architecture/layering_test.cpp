// The include graph of the tree against docs/architecture.md. The two tables there, "Modules"
// and "crossval layers", are parsed (between their <!-- ... --> markers), so the document and
// the enforcement cannot drift apart: a rule changes in the document or not at all.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

const fs::path kRoot = STIFFX_SOURCE_DIR;

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> split_list(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const auto a = item.find_first_not_of(" `"), b = item.find_last_not_of(" `");
    if (a != std::string::npos) out.push_back(item.substr(a, b - a + 1));
  }
  return out;
}

/// Rows `| name | members | may include |` of the Markdown table between `<!-- begin:tag -->`
/// and `<!-- end:tag -->` in docs/architecture.md.
struct Row {
  std::string name;
  std::vector<std::string> members, allowed;
};
std::vector<Row> table(const std::string& tag) {
  const std::string doc = read(kRoot / "docs/architecture.md");
  const auto a = doc.find("<!-- begin:" + tag + " -->"), b = doc.find("<!-- end:" + tag + " -->");
  if (a == std::string::npos || b == std::string::npos) return {};
  std::stringstream ss(doc.substr(a, b - a));
  std::string line;
  std::vector<Row> rows;
  while (std::getline(ss, line)) {
    if (line.rfind("| ", 0) != 0 || line.find("---") != std::string::npos) continue;
    std::vector<std::string> cells;
    std::stringstream ls(line.substr(1));
    std::string cell;
    while (std::getline(ls, cell, '|')) cells.push_back(cell);
    if (cells.size() < 3) continue;
    const auto name = split_list(cells[0]);
    if (name.empty() || name[0] == "layer" || name[0] == "module") continue;  // header
    rows.push_back({name[0], split_list(cells[1]), split_list(cells[2])});
  }
  return rows;
}

/// Every quoted project include of a file: "module/path.hpp".
std::vector<std::string> includes(const fs::path& p) {
  static const std::regex inc(R"(^\s*#\s*include\s+"([^"]+)\")");
  std::vector<std::string> out;
  std::ifstream in(p);
  std::string line;
  while (std::getline(in, line)) {
    std::smatch m;
    if (std::regex_search(line, m, inc)) out.push_back(m[1]);
  }
  return out;
}

std::vector<fs::path> sources(const fs::path& dir) {
  std::vector<fs::path> out;
  if (!fs::is_directory(dir)) return out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const auto ext = e.path().extension();
    if (ext == ".cpp" || ext == ".hpp" || ext == ".h") out.push_back(e.path());
  }
  return out;
}

// A crossval file's layer member name: "stages/*" or "output/*" for the folders, "apps/*",
// else the stem ("case" for case.hpp and case.cpp).
std::string member_of(const fs::path& rel) {
  const std::string first = rel.begin()->string();
  if (rel.has_parent_path() && rel.parent_path() != ".") return first + "/*";
  return rel.stem().string();
}

}  // namespace

TEST(Architecture, EveryModuleIncludesOnlyTheModulesItsRowAllows) {
  const auto rows = table("modules");
  ASSERT_GE(rows.size(), 5u) << "docs/architecture.md has no parsable modules table";
  int n_checked = 0;
  for (const auto& r : rows) {
    const std::set<std::string> allowed(r.allowed.begin(), r.allowed.end());
    for (const auto& dir : r.members)
      for (const auto& f : sources(kRoot / dir))
        for (const auto& inc : includes(f)) {
          const auto slash = inc.find('/');
          if (slash == std::string::npos) continue;  // a local helper beside the file
          const std::string mod = inc.substr(0, slash);
          if (!fs::is_directory(kRoot / mod)) continue;  // not a project module
          ++n_checked;
          EXPECT_TRUE(allowed.count(mod) || allowed.count("all"))
              << fs::relative(f, kRoot).string() << " includes \"" << inc << "\", but module '"
              << r.name << "' may include only " << ::testing::PrintToString(r.allowed);
        }
  }
  EXPECT_GT(n_checked, 100);  // the scan saw the tree (it has hundreds of project includes)
}

TEST(Architecture, FemAndAnalyticNeverIncludeEachOtherTestsIncluded) {
  // Stated on its own, independent of the table: the cross-validation is worth something only
  // because the two mechanics are written apart.
  for (const auto& [dir, banned] :
       std::vector<std::pair<std::string, std::string>>{{"fem", "analytic/"},
                                                        {"tests/fem", "analytic/"},
                                                        {"analytic", "fem/"},
                                                        {"tests/analytic", "fem/"}})
    for (const auto& f : sources(kRoot / dir))
      for (const auto& inc : includes(f))
        EXPECT_NE(inc.rfind(banned, 0), 0u)
            << fs::relative(f, kRoot).string() << " includes \"" << inc << "\"";
}

TEST(Architecture, EveryCrossvalFileSitsInOneLayerAndIncludesOnlyLowerOrAllowedLayers) {
  const auto rows = table("crossval-layers");
  ASSERT_GE(rows.size(), 6u) << "docs/architecture.md has no parsable crossval layers table";
  std::map<std::string, std::string> layer_of;  // member -> layer
  std::map<std::string, std::set<std::string>> allowed;
  for (const auto& r : rows) {
    for (const auto& m : r.members) {
      EXPECT_FALSE(layer_of.count(m)) << m << " is listed in two layers";
      layer_of[m] = r.name;
    }
    allowed[r.name] = std::set<std::string>(r.allowed.begin(), r.allowed.end());
  }
  const fs::path cv = kRoot / "crossval";
  for (const auto& f : sources(cv)) {
    const fs::path rel = fs::relative(f, cv);
    const std::string me = member_of(rel);
    ASSERT_TRUE(layer_of.count(me))
        << "crossval/" << rel.string() << " (member '" << me
        << "') is in no layer of docs/architecture.md: add it to the crossval layers table";
    const std::string& my_layer = layer_of[me];
    for (const auto& inc : includes(f)) {
      if (inc.rfind("crossval/", 0) != 0) continue;
      const std::string target = member_of(fs::path(inc.substr(9)));
      ASSERT_TRUE(layer_of.count(target)) << rel.string() << " includes unknown \"" << inc << "\"";
      const std::string& t = layer_of[target];
      EXPECT_TRUE(t == my_layer || allowed[my_layer].count(t) || allowed[my_layer].count("all"))
          << "crossval/" << rel.string() << " (layer " << my_layer << ") includes \"" << inc
          << "\" (layer " << t << ")";
    }
  }
}

TEST(Architecture, CrossvalSchemaIncludesNeitherAnOrchestratorNorABuilder) {
  const std::regex bad(R"(crossval/(run|stages/|output/|apps/|\w+_builder)\b)");
  std::vector<fs::path> files = sources(kRoot / "crossval" / "schema");
  EXPECT_GE(files.size(), 10u);  // crossval/schema/ holds one file per case-file block
  for (const char* f : {"case.hpp", "case.cpp", "quantity.hpp", "quantity.cpp", "mesh_level.hpp",
                        "mesh_level.cpp", "model_kind.hpp", "model_kind.cpp"})
    files.push_back(kRoot / "crossval" / f);
  for (const auto& f : files)
    for (const auto& inc : includes(f))
      EXPECT_FALSE(std::regex_search(inc, bad))
          << fs::relative(f, kRoot).string() << " includes \"" << inc << "\"";
}

TEST(Architecture, CommentsCiteNoDocumentOutsideTheRepository) {
  // "DESIGN §n" pointed at a file that is not in this repository; comments cite
  // docs/architecture.md instead.
  const std::regex outside(R"(DESIGN(\.md)?\s*§)");
  for (const char* dir :
       {"core", "fem", "meshes", "analytic", "crossval", "python", "tests", "bench"})
    for (const auto& f : sources(kRoot / dir)) {
      if (f.filename() == "layering_test.cpp") continue;
      const std::string text = read(f);
      EXPECT_FALSE(std::regex_search(text, outside)) << fs::relative(f, kRoot).string();
    }
}
