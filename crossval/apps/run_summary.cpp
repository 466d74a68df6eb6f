#include "crossval/apps/run_summary.hpp"

#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <iostream>

#include "core/errors.hpp"
#include "crossval/apps/paper_table.hpp"
#include "crossval/output/comparison_json.hpp"
#include "crossval/output/comparison_report.hpp"
#include "crossval/output/format.hpp"
#include "crossval/output/output_dir.hpp"
#include "crossval/stages/compare_cases.hpp"

namespace stiffx::crossval {

namespace fs = std::filesystem;

namespace {

std::string canonical(const std::string& f) {
  std::error_code ec;
  const fs::path p = fs::weakly_canonical(f, ec);
  return ec ? f : p.string();
}

}  // namespace

void print_status_table(const std::vector<Outcome>& outs) {
  std::cout << std::left << std::setw(34) << "case" << std::setw(7) << "poses";
  // A column per model, at least 14 wide and one wider than its name.
  const auto width = [](ModelKind m) {
    return std::max<int>(14, static_cast<int>(std::string(to_string(m)).size()) + 1);
  };
  for (ModelKind m : kModelKinds) std::cout << std::setw(width(m)) << to_string(m);
  std::cout << std::setw(9) << "checks" << std::setw(9) << "seconds"
            << "report\n";
  for (const auto& o : outs) {
    std::cout << std::left << std::setw(34) << o.name;
    if (!o.run) {
      std::cout << "ERROR: " << o.error << "\n";
      continue;
    }
    std::cout << std::setw(7) << o.run->poses.size();
    for (ModelKind m : kModelKinds) {
      int ok = 0;
      for (const auto& p : o.run->poses) ok += p.model(m).available() ? 1 : 0;
      std::cout << std::setw(width(m))
                << (ok == 0                          ? "-"
                    : ok == int(o.run->poses.size()) ? "ok"
                                                     : "some");
    }
    // Passed of those evaluated or failed; a check skipped (its model not requested) is neither.
    int pass = 0, counted = 0;
    for (const CheckResult* r : o.run->all_checks())
      pass += r->passed ? 1 : 0, counted += r->skipped ? 0 : 1;
    std::cout << std::setw(9) << (std::to_string(pass) + "/" + std::to_string(counted))
              << std::setw(9) << fmt(o.seconds, 3)
              << (o.out_dir.empty() ? "" : o.out_dir + "/report.html") << "\n";
  }
}

void print_paper_tables(const std::vector<Outcome>& outs) {
  for (const auto& o : outs)
    if (o.run && !o.c->paper.empty()) print_paper_table(o.name, *o.c, *o.run);
}

bool write_comparisons(const std::vector<Outcome>& outs, const std::string& out_dir) {
  bool ok = true;
  for (const auto& a : outs) {
    if (!a.run) continue;
    for (const auto& spec : a.c->comparisons) {
      const Outcome* b = nullptr;
      for (const auto& o : outs)
        if (o.run && canonical(o.file) == canonical(spec.other_file)) b = &o;
      if (!b) {
        std::cerr << "note: comparison '" << spec.name << "' of " << a.name
                  << " skipped: " << spec.other_file << " was not run in this invocation\n";
        continue;
      }
      const ComparisonResult res = compare_cases(spec, *a.run, *b->run);
      const std::string text = comparison_markdown(res);
      std::cout << "\n" << text;
      // A claim that fails (a row outside its relation, or a known contradiction that vanished)
      // fails the run as a failed check does.
      if (comparison_tally(res).fail > 0) {
        std::cerr << "comparison '" << spec.name << "' of " << a.name << ": "
                  << comparison_tally(res).line() << "\n";
        ok = false;
      }
      if (out_dir.empty()) continue;
      try {
        write_file_atomic((fs::path(out_dir) / (spec.name + ".md")).string(), text);
        write_file_atomic((fs::path(out_dir) / (spec.name + ".json")).string(),
                          comparison_json(res).dump(2) + "\n");
      } catch (const stiffx::Error& e) {
        std::cerr << "error: " << e.what() << "\n";
        ok = false;
      }
    }
  }
  return ok;
}

}  // namespace stiffx::crossval
