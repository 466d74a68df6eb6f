#pragma once
/// \file
/// Every output of one case run, written into `<out>/<case name>/` through an OutputDir (whole
/// or not at all): results.json, report.md, report.html, the VTK files of each pose and the
/// CalculiX deck of the first pose's solid model (docs/outputs.md).
#include <string>

#include "crossval/results.hpp"

namespace stiffx::crossval {

/// Writes every output of `run` into `<out_dir>/<case name>/`.
/// \return the final case directory. \throws Error when a file cannot be written (the previous
/// directory is then left as it was).
std::string write_case_outputs(const CaseRun& run, const std::string& out_dir);

}  // namespace stiffx::crossval
