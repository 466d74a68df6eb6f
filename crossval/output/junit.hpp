#pragma once
/// \file
/// The JUnit XML writer of `stiffx check`: one testsuite per case, one testcase per check.
#include <string>
#include <vector>

#include "crossval/results.hpp"

namespace stiffx::crossval {

/// One case's outcome for the JUnit file: its run or the error that stopped it.
struct CaseOutcome {
  std::string case_name;
  std::string file;
  const CaseRun* run = nullptr;  ///< null when the case failed before its checks
  std::string error;             ///< the failure message when run is null
  double seconds = 0;
};

/// JUnit XML: one testsuite per case, one testcase per check of every pose (a failure when it did
/// not pass or could not be evaluated; named "<check> @ <pose>" beyond the first pose), and an
/// error testcase for a case that could not run.
std::string junit_xml(const std::vector<CaseOutcome>& outcomes);

}  // namespace stiffx::crossval
