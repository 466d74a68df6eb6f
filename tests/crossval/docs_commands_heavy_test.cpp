// The commands the README and docs/ show are run as written (docs/architecture.md, "Tests"):
// every line of a fenced block that starts with `stiffx`, `build/release/crossval/stiffx` or
// `parallel stiffx` is run by bash, in document order, in one scratch folder per document (so a
// `--merge` sees the parts an earlier line wrote), with `stiffx` on PATH and `cases/` linked to
// the repository's. The expected exit status is 0, or N where the line's comment says "→ exit N".
// A placeholder (CASE, DIR, PARTS) in a shown command fails: a reader cannot run it as written.
// Label `heavy`: a few minutes of runs and sweeps, run in the release pass only.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

namespace fs = std::filesystem;

namespace {

const fs::path kSource = STIFFX_SOURCE_DIR;

struct Shown {
  std::string command;  ///< as shown, without its comment
  int line = 0;
  int exit_status = 0;
};

std::vector<Shown> shown_commands(const fs::path& doc) {
  std::ifstream in(doc);
  std::vector<Shown> out;
  std::string line;
  bool fenced = false;
  int n = 0;
  const std::regex runnable(R"(^(build/release/crossval/stiffx|stiffx|parallel stiffx)( |$))");
  const std::regex expected_exit(R"(→ exit ([0-9]+))");
  while (std::getline(in, line)) {
    ++n;
    if (line.rfind("```", 0) == 0) {
      fenced = !fenced;
      continue;
    }
    if (!fenced || !std::regex_search(line, runnable)) continue;
    Shown s;
    s.line = n;
    const auto hash = line.find("  #");
    s.command = line.substr(0, hash);
    while (!s.command.empty() && s.command.back() == ' ') s.command.pop_back();
    std::smatch m;
    if (hash != std::string::npos) {
      const std::string comment = line.substr(hash);
      if (std::regex_search(comment, m, expected_exit)) s.exit_status = std::stoi(m[1]);
    }
    out.push_back(s);
  }
  return out;
}

int run_in(const fs::path& dir, const std::string& command, std::string* output) {
  const fs::path log = dir / "command.log";
  const fs::path bin = fs::path(STIFFX_BIN).parent_path();
  const std::string script = "cd '" + dir.string() + "' && export PATH='" + bin.string() +
                             "':\"$PATH\" && " + command + " > '" + log.string() + "' 2>&1";
  std::ofstream(dir / "command.sh") << script << "\n";
  const int st = std::system(("bash '" + (dir / "command.sh").string() + "'").c_str());
  std::ifstream in(log);
  std::stringstream ss;
  ss << in.rdbuf();
  *output = ss.str();
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

void run_document(const std::string& name) {
  const fs::path doc = kSource / name;
  const auto commands = shown_commands(doc);
  const fs::path dir =
      fs::temp_directory_path() /
      ("stiffx_docs_" + fs::path(name).stem().string() + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "build" / "release" / "crossval");
  fs::create_directory_symlink(kSource / "cases", dir / "cases");
  fs::create_symlink(STIFFX_BIN, dir / "build" / "release" / "crossval" / "stiffx");
  const std::regex placeholder(R"(\b(CASE|DIR|PARTS?|FILE)\b)");
  for (const Shown& s : commands) {
    SCOPED_TRACE(name + ":" + std::to_string(s.line) + ": " + s.command);
    EXPECT_FALSE(std::regex_search(s.command, placeholder)) << "a placeholder in a shown command";
    std::string out;
    const int rc = run_in(dir, s.command, &out);
    EXPECT_EQ(rc, s.exit_status) << out.substr(out.size() > 3000 ? out.size() - 3000 : 0);
    std::cout << "[docs] " << name << ":" << s.line << " exit " << rc << ": " << s.command << "\n";
  }
  fs::remove_all(dir);
}

}  // namespace

TEST(DocsCommands, EveryStiffxCommandOfTheReadmeRunsAsWrittenWithItsExitStatus) {
  const auto n = shown_commands(kSource / "README.md").size();
  EXPECT_GE(n, 8u) << "the README's commands were not found";
  run_document("README.md");
}

TEST(DocsCommands, EveryStiffxCommandOfTheDocsRunsAsWrittenWithItsExitStatus) {
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(kSource / "docs"))
    if (e.path().extension() == ".md") {
      n += shown_commands(e.path()).size();
      run_document("docs/" + e.path().filename().string());
    }
  EXPECT_GE(n, 2u);
}
