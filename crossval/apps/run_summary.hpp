#pragma once
/// \file
/// What `stiffx run`, `check` and the main job print after the cases ran: the status table (one
/// row per case: models available, checks passed of those counted, seconds, report), the paper
/// tables, and the `compare:` pages of cases that ran together.
#include <memory>
#include <string>
#include <vector>

#include "crossval/case.hpp"
#include "crossval/results.hpp"

namespace stiffx::crossval {

/// One case file's outcome in this invocation.
struct Outcome {
  std::string file;
  std::string name;
  std::unique_ptr<Case> c;
  std::unique_ptr<CaseRun> run;
  std::string error;
  std::string out_dir;
  double seconds = 0;
};

/// The status table: a row per case (an ERROR row for a case that could not run).
void print_status_table(const std::vector<Outcome>& outs);

/// The headline comparison per case: the paper table rows at the first pose.
void print_paper_tables(const std::vector<Outcome>& outs);

/// Every `compare:` block whose other case ran in this invocation: printed and written to
/// <out_dir>/<name>.md. \return false when a page could not be written.
bool write_comparisons(const std::vector<Outcome>& outs, const std::string& out_dir);

}  // namespace stiffx::crossval
