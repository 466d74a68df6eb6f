#include "crossval/output/junit.hpp"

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

}  // namespace

std::string junit_xml(const std::vector<CaseOutcome>& outcomes) {
  std::ostringstream os;
  int n_tests = 0, n_fail = 0, n_err = 0;
  for (const auto& o : outcomes) {
    if (!o.run) {
      ++n_tests;
      ++n_err;
      continue;
    }
    for (const CheckResult* r : o.run->all_checks()) {
      ++n_tests;
      if (r->failed()) ++n_fail;
    }
  }
  os << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"stiffx check\" tests=\""
     << n_tests << "\" failures=\"" << n_fail << "\" errors=\"" << n_err << "\">\n";
  for (const auto& o : outcomes) {
    const std::string suite = html_escape(o.case_name);
    if (!o.run) {
      os << "  <testsuite name=\"" << suite << "\" tests=\"1\" failures=\"0\" "
         << "errors=\"1\" time=\"" << o.seconds << "\">\n    <testcase classname=\"" << suite
         << "\" name=\"run\" time=\"" << o.seconds << "\">\n"
         << "      <error message=\"" << html_escape(o.error) << "\">" << html_escape(o.error)
         << "</error>\n    </testcase>\n  </testsuite>\n";
      continue;
    }
    const auto checks = o.run->all_checks();
    int f = 0, skipped = 0;
    for (const CheckResult* r : checks) f += r->failed() ? 1 : 0, skipped += r->skipped ? 1 : 0;
    os << "  <testsuite name=\"" << suite << "\" tests=\"" << checks.size() << "\" failures=\"" << f
       << "\" errors=\"0\" skipped=\"" << skipped << "\" time=\"" << o.seconds << "\">\n";
    for (const LabelledCheck& l : o.run->labelled_checks()) {
      const CheckResult& r = *l.result;
      const std::string name = r.spec->name + l.where;
      os << "    <testcase classname=\"" << suite << "\" name=\"" << html_escape(name) << "\">\n";
      if (r.skipped) {
        os << "      <skipped message=\"" << html_escape(r.message) << "\"/>\n";
      } else if (!r.passed) {
        const std::string msg = html_escape(outcome_message(r));
        os << "      <failure message=\"" << msg << "\">" << msg << "</failure>\n";
      } else if (r.spec->expected_deviation) {
        // A known deviation that stays as measured passes, and says so.
        os << "      <system-out>" << html_escape(outcome_message(r) + ". " + r.spec->why)
           << "</system-out>\n";
      }
      os << "    </testcase>\n";
    }
    os << "  </testsuite>\n";
  }
  os << "</testsuites>\n";
  return os.str();
}

}  // namespace stiffx::crossval
