#pragma once
/// \file
/// How a check's criterion and outcome read in the reports, JUnit and on the terminal: an
/// agreement check within its tolerance, or a known deviation inside its band.
#include <string>

#include "crossval/results.hpp"

namespace stiffx::crossval {

/// "≤ 2.00%" for an agreement, "known deviation in [−43.00%, −39.00%]" for an expected deviation.
std::string check_criterion(const CheckSpec& c);

/// The check's deviation as its criterion measures it: |v − r|/|r| for an agreement, the signed
/// (v − r)/|r| for an expected deviation (as a percentage).
std::string check_deviation(const CheckResult& r);

/// "SKIP" (a model it needs was not requested), "pass", "known deviation (as measured)", "FAIL" or,
/// for an expected deviation outside its band, "FAIL: the known deviation vanished|changed
/// sign|grew|shrank".
std::string check_verdict(const CheckResult& r);

/// The one-line tally that `stiffx check` and `stiffx sweep` end with:
/// "72 checks: 39 PASS, 33 KNOWN, 0 FAIL, 0 SKIP". PASS and KNOWN (a known deviation as measured)
/// pass, FAIL fails, SKIP (a model it needs was not requested) is neither.
struct CheckTally {
  int pass = 0, known = 0, fail = 0, skip = 0;
  /// Counts one check: skipped, else passed (a known deviation when `known_deviation`) or failed.
  void add(bool skipped, bool passed, bool known_deviation);
  std::string line() const;
};

}  // namespace stiffx::crossval
