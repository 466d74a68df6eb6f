#include "crossval/output/comparison_json.hpp"

#include "core/dof_names.hpp"
#include "crossval/output/comparison_report.hpp"
#include "crossval/output/json_values.hpp"

namespace stiffx::crossval {
namespace {

const char* relation_name(ComparisonSpec::Relation r) {
  using R = ComparisonSpec::Relation;
  switch (r) {
    case R::less:
      return "less";
    case R::greater:
      return "greater";
    case R::close:
      return "close";
    case R::none:
      break;
  }
  return "none";
}

}  // namespace

nlohmann::json comparison_json(const ComparisonResult& r) {
  const ComparisonSpec& s = *r.spec;
  nlohmann::json j;
  j["format"] = kComparisonFormat;
  j["name"] = s.name;
  j["title"] = s.title;
  j["claim"] = s.claim;
  j["declared_in"] = s.src.file + ":" + std::to_string(s.src.line);
  j["close_band"] = {s.close_low, s.close_high};
  j["units"] = "deflections in m (x y z) and rad (thx thy thz), base frame; ratio = |a| / |b|";
  j["cases"] = {{{"case", r.case_a}, {"pose", r.pose_a}, {"load", vector_json(r.load_a)}},
                {{"case", r.case_b}, {"pose", r.pose_b}, {"load", vector_json(r.load_b)}}};
  nlohmann::json rows = nlohmann::json::array();
  for (const ComparisonRow& row : r.rows) {
    nlohmann::json jr{{"model", to_string(row.model)},
                      {"dof", kDofNames[row.dof]},
                      {"a", number_json(row.a)},
                      {"b", number_json(row.b)},
                      {"ratio", number_json(row.ratio)},
                      {"expect", relation_name(row.expect)},
                      {"judged", row.judged},
                      {"agrees", row.agrees},
                      {"known", row.known != nullptr},
                      {"verdict", comparison_verdict(row)}};
    if (row.known) jr["why"] = row.known->why;
    rows.push_back(jr);
  }
  j["rows"] = rows;
  const CheckTally t = comparison_tally(r);
  j["tally"] = {{"pass", t.pass}, {"known", t.known}, {"fail", t.fail}};
  j["passed"] = t.fail == 0;
  return j;
}

}  // namespace stiffx::crossval
