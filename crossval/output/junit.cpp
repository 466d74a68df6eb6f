#include "crossval/output/junit.hpp"

#include <cstdio>
#include <sstream>

#include "crossval/output/check_text.hpp"
#include "crossval/output/format.hpp"

namespace stiffx::crossval {
namespace {

// The outcome in words: value, reference, deviation and the criterion it was held to.
std::string outcome_message(const CheckResult& r) {
  if (!r.evaluated) return r.message;
  std::ostringstream msg;
  msg << check_verdict(r) << ": " << to_string(r.spec->model) << " " << r.spec->quantity << " = "
      << fmt(r.value, 6) << ", reference " << fmt(r.reference, 6) << ", deviation "
      << check_deviation(r) << ", criterion " << check_criterion(*r.spec) << " ("
      << r.spec->src.file << ":" << r.spec->src.line << ")";
  return msg.str();
}

// A duration as the JUnit schema wants it: digits and a fraction, never an exponent.
std::string duration(double seconds) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6f", seconds > 0 ? seconds : 0.0);
  return b;
}

void property(std::ostream& os, const std::string& name, const std::string& value) {
  os << "        <property name=\"" << name << "\" value=\"" << html_escape(value) << "\"/>\n";
}

// The check's numbers as <properties> of its testcase (full precision, SI): what a CI dashboard
// needs to chart a deviation over commits without parsing the message.
void check_properties(std::ostream& os, const CheckResult& r) {
  const CheckSpec& c = *r.spec;
  os << "      <properties>\n";
  property(os, "kind", c.expected_deviation ? "expected_deviation" : "agreement");
  property(os, "model", to_string(c.model));
  property(os, "quantity", c.quantity);
  if (c.ref_model) property(os, "reference_model", to_string(*c.ref_model));
  if (!c.ref_paper.empty()) property(os, "reference_paper", c.ref_paper);
  if (r.evaluated) {
    property(os, "value", exact_text(r.value));
    property(os, "reference", exact_text(r.reference));
    property(os, "signed_deviation", exact_text(r.signed_deviation));
  }
  if (c.expected_deviation) {
    property(os, "band_low", exact_text(c.deviation_low));
    property(os, "band_high", exact_text(c.deviation_high));
  } else {
    property(os, "tolerance", exact_text(c.tolerance));
  }
  property(os, "verdict", check_verdict(r));
  os << "      </properties>\n";
}

void check_testcase(std::ostream& os, const std::string& suite, const LabelledCheck& l) {
  const CheckResult& r = *l.result;
  os << "    <testcase classname=\"" << suite << "\" name=\"" << html_escape(r.spec->name + l.where)
     << "\" time=\"" << duration(l.model_seconds) << "\" file=\"" << html_escape(r.spec->src.file)
     << "\" line=\"" << r.spec->src.line << "\">\n";
  check_properties(os, r);
  if (r.skipped) {
    os << "      <skipped type=\"model not requested\" message=\"" << html_escape(r.message)
       << "\"/>\n";
  } else if (!r.passed) {
    // "deviation": evaluated and outside its criterion; "unavailable": a model it needs failed.
    const std::string msg = html_escape(outcome_message(r));
    os << "      <failure type=\"" << (r.evaluated ? "deviation" : "unavailable") << "\" message=\""
       << msg << "\">" << msg << "</failure>\n";
  } else if (r.spec->expected_deviation) {
    // A known deviation that stays as measured passes, and says so.
    os << "      <system-out>" << html_escape(outcome_message(r) + ". " + r.spec->why)
       << "</system-out>\n";
  }
  os << "    </testcase>\n";
}

}  // namespace

std::string junit_xml(const std::vector<CaseOutcome>& outcomes) {
  std::ostringstream os;
  int n_tests = 0, n_fail = 0, n_err = 0, n_skip = 0;
  double seconds = 0;
  for (const auto& o : outcomes) {
    seconds += o.seconds;
    if (!o.run) {
      ++n_tests;
      ++n_err;
      continue;
    }
    for (const CheckResult* r : o.run->all_checks()) {
      ++n_tests;
      if (r->failed()) ++n_fail;
      if (r->skipped) ++n_skip;
    }
  }
  os << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"stiffx check\" tests=\""
     << n_tests << "\" failures=\"" << n_fail << "\" errors=\"" << n_err << "\" skipped=\""
     << n_skip << "\" time=\"" << duration(seconds) << "\">\n";
  for (const auto& o : outcomes) {
    const std::string suite = html_escape(o.case_name);
    if (!o.run) {
      os << "  <testsuite name=\"" << suite << "\" tests=\"1\" failures=\"0\" errors=\"1\" time=\""
         << duration(o.seconds) << "\" file=\"" << html_escape(o.file)
         << "\">\n    <testcase classname=\"" << suite << "\" name=\"run\" time=\""
         << duration(o.seconds) << "\">\n      <error type=\"input or run error\" message=\""
         << html_escape(o.error) << "\">" << html_escape(o.error)
         << "</error>\n    </testcase>\n  </testsuite>\n";
      continue;
    }
    const auto checks = o.run->all_checks();
    int f = 0, skipped = 0;
    for (const CheckResult* r : checks) f += r->failed() ? 1 : 0, skipped += r->skipped ? 1 : 0;
    os << "  <testsuite name=\"" << suite << "\" tests=\"" << checks.size() << "\" failures=\"" << f
       << "\" errors=\"0\" skipped=\"" << skipped << "\" time=\"" << duration(o.seconds)
       << "\" file=\"" << html_escape(o.file) << "\">\n";
    for (const LabelledCheck& l : o.run->labelled_checks()) check_testcase(os, suite, l);
    os << "  </testsuite>\n";
  }
  os << "</testsuites>\n";
  return os.str();
}

}  // namespace stiffx::crossval
