#pragma once
/// \file
/// Outputs of a case run: results.json (the contract of docs/outputs.md), report.md, a
/// self-contained report.html (inline SVG, no network), .vtu/.pvd of the beam model, and the
/// JUnit XML of `stiffx check`. Every case directory is written to a temporary directory and
/// renamed into place at the end, so a failed run leaves no half-written report.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "crossval/run.hpp"

namespace stiffx::crossval {

/// The results.json document of a run: models.<name>.K/.C (6×6, SI, [x y z θx θy θz], base
/// frame, about reference_point), n_dofs, seconds, mesh; checks[] with name, value, tolerance,
/// passed.
nlohmann::json results_json(const CaseRun& run);

/// The Markdown report.
std::string report_markdown(const CaseRun& run);

/// The self-contained HTML report (inline SVG drawing of the mechanism and stiffness plots).
std::string report_html(const CaseRun& run);

/// SVG drawing of the mechanism at the pose, two orthographic projections (front x–z, side y–z).
std::string mechanism_svg(const CaseRun& run);

/// Writes every output of `run` into `<out_dir>/<case name>/` atomically (temp dir + rename).
/// \return the final case directory. \throws Error when a file cannot be written.
std::string write_case_outputs(const CaseRun& run, const std::string& out_dir);

/// One case's outcome for the JUnit file: its run or the error that stopped it.
struct CaseOutcome {
  std::string case_name;
  std::string file;
  const CaseRun* run = nullptr;  ///< null when the case failed before its checks
  std::string error;             ///< the failure message when run is null
  double seconds = 0;
};

/// JUnit XML: one testsuite per case, one testcase per check (failure when it did not pass or
/// could not be evaluated), and an error testcase for a case that could not run.
std::string junit_xml(const std::vector<CaseOutcome>& outcomes);

/// Writes `text` to `path` atomically (temp file + rename). \throws Error on failure.
void write_file_atomic(const std::string& path, const std::string& text);

/// Formats a number with `digits` significant digits ("—" for NaN).
std::string fmt(double v, int digits = 4);

}  // namespace stiffx::crossval
