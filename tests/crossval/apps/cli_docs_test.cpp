// docs/cli.md against the command line itself: every option `stiffx <sub> --help` prints is
// documented under that subcommand, every documented option exists, and the defaults agree
// (the default `--help` shows, "(default: X)", is the text of the docs' default column).
#include <gtest/gtest.h>

#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "tests/crossval/cli_run.hpp"
#include "tests/crossval/test_files.hpp"

using stiffx::crossval::test_support::run_stiffx;
using stiffx::test::read_file;

namespace {

const std::vector<std::string> kSubcommands = {"run",   "check",       "export",
                                               "sweep", "compare-ccx", "all"};

/// option → default ("" when --help shows none), from `stiffx <sub> --help`; --help itself left
/// out.
std::map<std::string, std::string> help_options(const std::string& sub) {
  std::string out;
  EXPECT_EQ(run_stiffx(sub + " --help", std::filesystem::temp_directory_path(), &out), 0) << out;
  std::map<std::string, std::string> opts;
  const std::regex opt_line(R"(^  (?:-\w,)?(--[a-z][a-z-]*)\b)");
  const std::regex default_text(R"(\(default: ([^)]*(?:\([^)]*\))?[^)]*)\))");
  std::istringstream is(out.substr(out.find("Options:")));
  std::string line, current;
  while (std::getline(is, line)) {
    std::smatch m;
    if (std::regex_search(line, m, opt_line)) {
      current = m[1];
      if (current != "--help") opts[current] = "";
    }
    if (!current.empty() && current != "--help" && std::regex_search(line, m, default_text))
      opts[current] = m[1];
  }
  return opts;
}

/// option → the default column, from the table under "## stiffx <sub>" in docs/cli.md.
std::map<std::string, std::string> documented_options(const std::string& doc,
                                                      const std::string& sub) {
  const std::string head = "## stiffx " + sub + "\n";
  const auto at = doc.find(head);
  EXPECT_NE(at, std::string::npos) << "docs/cli.md has no section '" << head << "'";
  std::map<std::string, std::string> opts;
  if (at == std::string::npos) return opts;
  const auto end = doc.find("\n## ", at + head.size());
  std::istringstream is(doc.substr(at, end == std::string::npos ? end : end - at));
  const std::regex row(R"(^\| `(--[a-z-]+)` \|.*\| ([^|]*?) ?\|$)");
  std::string line;
  std::smatch m;
  while (std::getline(is, line))
    if (std::regex_search(line, m, row)) opts[m[1]] = m[2];
  return opts;
}

}  // namespace

TEST(CliDocs, EveryHelpOptionIsDocumentedWithItsDefaultAndNothingElseIs) {
  const std::string doc = read_file(std::string(STIFFX_SOURCE_DIR) + "/docs/cli.md");
  for (const std::string& sub : kSubcommands) {
    const auto help = help_options(sub);
    const auto docs = documented_options(doc, sub);
    EXPECT_GE(help.size(), 1u) << sub << ": --help was not parsed";
    for (const auto& [opt, def] : help) {
      const auto it = docs.find(opt);
      if (it == docs.end()) {
        ADD_FAILURE() << "stiffx " << sub << " " << opt << " is not in docs/cli.md";
        continue;
      }
      // A default --help shows must be the documented one; "the case's ..." defaults are prose.
      if (!def.empty()) {
        EXPECT_EQ(it->second, def) << "stiffx " << sub << " " << opt;
      }
    }
    for (const auto& [opt, def] : docs)
      EXPECT_TRUE(help.count(opt))
          << "docs/cli.md documents stiffx " << sub << " " << opt << ", which --help does not know";
  }
}
