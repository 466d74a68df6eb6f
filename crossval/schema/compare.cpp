// The `compare` block (docs/case-format.md, "Comparisons"): a claim that this mechanism is
// stiffer or softer than another case's, direction by direction.
#include "crossval/schema/blocks.hpp"

namespace stiffx::crossval::schema {

namespace {

KeyDecl relation_key(const char* name, const char* doc) {
  return {name, ValueType::choice, Need::optional, "", "less, greater, close, none", doc};
}

}  // namespace

const BlockDecl& comparison_block() {
  static const BlockDecl b{
      "compare[]",
      "A comparison of this case's stiffness with another case's.",
      {{"name", ValueType::name, Need::required, "", "letters, digits, _ -",
        "names the output file"},
       {"title", ValueType::string, Need::optional, "", "", "default the name"},
       {"with", ValueType::string, Need::required, "", "a case file",
        "the other case, relative to this file's folder"},
       {"claim", ValueType::string, Need::required, "", "", "the paper's claim in words"},
       {"expect", ValueType::map, Need::required, "", "",
        "the relation per direction (block compare[].expect)"},
       {"close_band", ValueType::list, Need::optional, "-", "[low < 1, 1 < high <= 100]",
        "the ratio band of close"},
       {"known", ValueType::list, Need::optional, "", "at most 36",
        "known contradictions of the claim (block compare[].known[])"}}};
  return b;
}

const BlockDecl& comparison_known_block() {
  static const BlockDecl b{
      "compare[].known[]",
      "A direction in which the claim is known not to hold (KNOWN while it does not; FAIL once it "
      "does).",
      {{"dof", ValueType::choice, Need::required, "", "x, y, z, rx, ry, rz",
        "the direction; its expect must not be none"},
       {"models", ValueType::list, Need::optional, "", "model names",
        "the models it holds for (default every model)"},
       {"why", ValueType::string, Need::required, "", "",
        "the measured contradiction and its cause"}}};
  return b;
}

const BlockDecl& comparison_expect_block() {
  static const BlockDecl b{
      "compare[].expect",
      "This case's K_ii against the other's: less, greater, close (within close_band) or none.",
      {relation_key("x", "translation x"), relation_key("y", "translation y"),
       relation_key("z", "translation z"), relation_key("rx", "rotation x"),
       relation_key("ry", "rotation y"), relation_key("rz", "rotation z")}};
  return b;
}

ComparisonSpec parse_comparison(const Field& f, const std::string& case_file) {
  f.keys(comparison_block());
  ComparisonSpec c;
  c.src = f.src();
  c.name = file_name(f["name"], "the output file");
  c.title = f.has("title") ? f["title"].str() : c.name;
  c.other_file = path_beside(case_file, f["with"].str());
  c.claim = f["claim"].str();
  const Field e = f["expect"];
  e.keys(comparison_expect_block());
  for (int i = 0; i < 6; ++i) {
    const std::string& dof = comparison_expect_block().keys[static_cast<std::size_t>(i)].name;
    if (!e.has(dof)) continue;
    const std::string rel = e[dof].str();
    using R = ComparisonSpec::Relation;
    if (rel == "less")
      c.expect[i] = R::less;
    else if (rel == "greater")
      c.expect[i] = R::greater;
    else if (rel == "close")
      c.expect[i] = R::close;
    else if (rel == "none")
      c.expect[i] = R::none;
    else
      e[dof].fail("expected less, greater, close or none");
  }
  if (f.has("known")) {
    const Field list = f["known"];
    for (std::size_t k = 0; k < list.size(36, "known contradictions"); ++k) {
      const Field e = list.at(k);
      e.keys(comparison_known_block());
      ComparisonSpec::Known kn;
      kn.src = e.src();
      const std::string dof = e["dof"].str();
      kn.dof = -1;
      for (int i = 0; i < 6; ++i)
        if (comparison_expect_block().keys[static_cast<std::size_t>(i)].name == dof) kn.dof = i;
      if (kn.dof < 0) e["dof"].fail("expected x, y, z, rx, ry or rz");
      if (c.expect[static_cast<std::size_t>(kn.dof)] == ComparisonSpec::Relation::none)
        e["dof"].fail("expect." + dof + " is none: there is no claim to contradict");
      if (e.has("models")) {
        const Field ms = e["models"];
        for (std::size_t m = 0; m < ms.size(); ++m) kn.models.push_back(model_kind(ms.at(m)));
      }
      kn.why = e["why"].str();
      c.known.push_back(kn);
    }
  }
  if (f.has("close_band")) {
    const Field b = f["close_band"];
    if (b.size() != 2) b.fail("expected [low, high]");
    c.close_low = b.at(0).positive();
    c.close_high = b.at(1).in_range(1, 0, 100, "(ratio; a band beyond 100 accepts anything)");
    if (!(c.close_low < 1 && c.close_high > 1)) b.fail("expected low < 1 < high");
  }
  return c;
}

}  // namespace stiffx::crossval::schema
