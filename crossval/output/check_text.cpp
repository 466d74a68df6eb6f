#include "crossval/output/check_text.hpp"

#include "crossval/output/format.hpp"

#include <algorithm>
#include <cmath>

namespace stiffx::crossval {
namespace {

// A relative deviation or tolerance: a percentage, or a plain number below 1e-4 (1e-8 would
// read "0.00%").
std::string relative(double v) {
  return std::abs(v) >= 1e-4 ? pct(v) : fmt(v, 2);
}

}  // namespace

std::string check_criterion(const CheckSpec& c) {
  if (!c.expected_deviation) return "≤ " + relative(c.tolerance);
  return "known deviation in [" + signed_pct(c.deviation_low + 1, 1) + ", " +
         signed_pct(c.deviation_high + 1, 1) + "]";
}

std::string check_deviation(const CheckResult& r) {
  if (!r.evaluated) return "—";
  return r.spec->expected_deviation ? signed_pct(r.signed_deviation + 1, 1) : relative(r.deviation);
}

std::string check_verdict(const CheckResult& r) {
  const CheckSpec& c = *r.spec;
  if (r.skipped) return "SKIP";
  if (!r.evaluated) return "FAIL";
  if (!c.expected_deviation) return r.passed ? "pass" : "FAIL";
  if (r.passed) return "known deviation (as measured)";
  const double d = r.signed_deviation, lo = c.deviation_low, hi = c.deviation_high;
  const bool band_negative = hi < 0;
  if ((band_negative && d >= 0) || (!band_negative && d <= 0))
    return std::abs(d) < 0.5 * std::min(std::abs(lo), std::abs(hi))
               ? "FAIL: the known deviation vanished"
               : "FAIL: the known deviation changed sign";
  const bool grew = band_negative ? d < lo : d > hi;
  return grew ? "FAIL: the known deviation grew" : "FAIL: the known deviation shrank";
}

void CheckTally::add(bool skipped, bool passed, bool known_deviation) {
  if (skipped)
    ++skip;
  else if (!passed)
    ++fail;
  else if (known_deviation)
    ++known;
  else
    ++pass;
}

std::string CheckTally::line() const {
  return std::to_string(pass + known + fail + skip) + " checks: " + std::to_string(pass) +
         " PASS, " + std::to_string(known) + " KNOWN, " + std::to_string(fail) + " FAIL, " +
         std::to_string(skip) + " SKIP";
}

}  // namespace stiffx::crossval
