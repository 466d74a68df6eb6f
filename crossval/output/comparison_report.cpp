#include "crossval/output/comparison_report.hpp"

#include <sstream>

#include "crossval/output/format.hpp"
#include "crossval/output/table.hpp"

namespace stiffx::crossval {
namespace {

std::string relation_text(const ComparisonSpec& s, ComparisonSpec::Relation r) {
  using R = ComparisonSpec::Relation;
  switch (r) {
    case R::less:
      return "ratio < 1";
    case R::greater:
      return "ratio > 1";
    case R::close:
      return "close (ratio " + fmt(s.close_low, 3) + "–" + fmt(s.close_high, 3) + ")";
    case R::none:
      break;
  }
  return "—";
}

std::string wrench_text(const Wrench& w) {
  std::string s = "[";
  for (int i = 0; i < 6; ++i) s += (i ? ", " : "") + fmt(w[i]);
  return s + "]";
}

}  // namespace

std::string comparison_markdown(const ComparisonResult& r) {
  const ComparisonSpec& s = *r.spec;
  std::ostringstream os;
  os << "# " << s.title << "\n\n"
     << "Deflection of the reference point of " << r.case_a << " (pose '" << r.pose_a << "', load "
     << wrench_text(r.load_a) << ") and of " << r.case_b << " (pose '" << r.pose_b << "', load "
     << wrench_text(r.load_b) << ") [N, N·m], by every model both cases have; ratio = |d("
     << r.case_a << ")| / |d(" << r.case_b << ")|. Base frame; m and rad.\n\n"
     << "Claim: " << s.claim << "\n\n";
  Table t;
  t.head = {"dof", "model", r.case_a, r.case_b, "ratio", "expected", "agrees", "verdict"};
  for (const auto& row : r.rows)
    t.rows.push_back({kDofNames[row.dof], to_string(row.model), fmt(row.a), fmt(row.b),
                      fmt(row.ratio, 3), relation_text(s, row.expect),
                      row.judged ? (row.agrees ? "yes" : "NO") : "—", comparison_verdict(row)});
  os << t.md() << "\n";
  if (!s.known.empty()) {
    os << "Known contradictions (declared in the case file; KNOWN while the claim does not hold "
          "there, FAIL once it does):\n\n";
    for (const auto& k : s.known) {
      std::string models;
      for (ModelKind m : k.models)
        models += (models.empty() ? "" : ", ") + std::string(to_string(m));
      os << "- " << kDofNames[k.dof] << " (" << (models.empty() ? "every model" : models) << "; "
         << k.src.file << ":" << k.src.line << "): " << k.why << "\n";
    }
    os << "\n";
  }
  os << "Claim: " << comparison_tally(r).line() << " (rows judged against the relation declared in "
     << s.src.file << ":" << s.src.line << ").\n";
  return os.str();
}

std::string comparison_verdict(const ComparisonRow& row) {
  if (!row.judged) return "—";
  if (row.known) return row.agrees ? "FAIL: the known contradiction vanished" : "KNOWN";
  return row.agrees ? "PASS" : "FAIL";
}

CheckTally comparison_tally(const ComparisonResult& r) {
  CheckTally t;
  for (const auto& row : r.rows)
    if (row.judged) t.add(false, row.passed(), row.known != nullptr);
  return t;
}

}  // namespace stiffx::crossval
