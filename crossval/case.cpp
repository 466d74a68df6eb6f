// The case loader: the root block of the case file, the whole-case consistency checks and
// load_case. Each block has its parser and its key declaration in crossval/schema/
// (docs/architecture.md, "crossval layers").
#include "crossval/case.hpp"

#include <yaml-cpp/yaml.h>

#include "core/errors.hpp"
#include "crossval/case_input.hpp"
#include "crossval/schema/blocks.hpp"
#include "crossval/schema/limits.hpp"

namespace stiffx::crossval {

namespace schema {

const BlockDecl& case_block() {
  static const BlockDecl b{
      "(top level)",
      "The case file: one mechanism, its poses, and what to check.",
      {{"name", ValueType::name, Need::required, "", "letters, digits, _ -",
        "names the output folder out/<name>/"},
       {"title", ValueType::string, Need::optional, "", "", "shown in the report"},
       {"description", ValueType::string, Need::optional, "", "",
        "what, how, expected result (shown in the report)"},
       {"citation", ValueType::string, Need::optional, "", "", "the paper"},
       {"notes", ValueType::list, Need::optional, "", "at most " + std::to_string(kMaxNotes),
        "every interpretation of a garbled or missing value"},
       {"units", ValueType::map, Need::required, "", "", "block units"},
       {"materials", ValueType::map, Need::required, "",
        "at most " + std::to_string(kMaxNamedItems), "name -> block materials.<name>"},
       {"sections", ValueType::map, Need::required, "", "at most " + std::to_string(kMaxNamedItems),
        "name -> block sections.<name>"},
       {"base", ValueType::map, Need::required, "", "", "block base"},
       {"platform", ValueType::map, Need::required, "", "", "block platform"},
       {"limbs", ValueType::list, Need::required, "", "1 to " + std::to_string(kMaxLimbs),
        "block limbs[]"},
       {"poses", ValueType::list, Need::required, "", "1 to " + std::to_string(kMaxPoses),
        "block poses[]; every pose is evaluated, the first in full"},
       {"loads", ValueType::map, Need::optional, "", "", "block loads"},
       {"loaded", ValueType::map, Need::optional, "", "",
        "block loaded; the tangent stiffness and buckling under a preload"},
       {"mesh", ValueType::map, Need::optional, "", "", "block mesh"},
       {"analytic", ValueType::map, Need::optional, "", "", "block analytic"},
       {"paper", ValueType::list, Need::optional, "", "at most " + std::to_string(kMaxPaperValues),
        "block paper[]"},
       {"checks", ValueType::list, Need::optional, "", "at most " + std::to_string(kMaxChecks),
        "block checks[]"},
       {"compare", ValueType::list, Need::optional, "",
        "at most " + std::to_string(kMaxComparisons), "block compare[]"},
       {"variants", ValueType::list, Need::optional, "", "at most " + std::to_string(kMaxVariants),
        "block variants[]"},
       {"paper_matrix", ValueType::map, Need::optional, "", "", "block paper_matrix"},
       {"modal", ValueType::map, Need::optional, "", "", "block modal"},
       {"sweep", ValueType::list, Need::optional, "", "at most " + std::to_string(kMaxSweeps),
        "block sweep[]; run by stiffx sweep"},
       {"hydraulic", ValueType::map, Need::optional, "", "", "block hydraulic"}}};
  return b;
}

namespace {

// References between blocks, unique names and the hydraulic block's users.
void cross_check_limbs(const Case& c, const Field& root) {
  for (std::size_t i = 0; i < c.limbs.size(); ++i) {
    const auto& l = c.limbs[i];
    const Field lf = root["limbs"].at(i);
    if (!c.base_points.count(l.base_point))
      lf["base"].fail("no base point named '" + l.base_point + "'");
    if (!c.platform_points.count(l.platform_point))
      lf["platform"].fail("no platform point named '" + l.platform_point + "'");
    for (std::size_t s = 0; s < l.segments.size(); ++s) {
      const Field sf = lf["segments"].at(s);
      if (!c.sections.count(l.segments[s].section))
        sf["section"].fail("no section named '" + l.segments[s].section + "'");
      if (!c.materials.count(l.segments[s].material))
        sf["material"].fail("no material named '" + l.segments[s].material + "'");
    }
    for (std::size_t j = 0; j < i; ++j)
      if (c.limbs[j].name == l.name) lf["name"].fail("duplicate limb name '" + l.name + "'");
    for (std::size_t j = 0; j < l.joints.size(); ++j)
      if (l.joints[j].hydraulic && !c.hydraulic.given)
        lf["joints"].at(j)["actuator_stiffness"].fail(
            "a hydraulic actuator needs the case's hydraulic: block (Table A1's cylinder)");
  }
}

void cross_check_poses(const Case& c, const Field& root) {
  for (std::size_t p = 0; p < c.poses.size(); ++p) {
    for (std::size_t q = 0; q < p; ++q)
      if (c.poses[q].name == c.poses[p].name)
        root["poses"].at(p).fail("duplicate pose name '" + c.poses[p].name +
                                 "' (poses name their report sections and output files)");
    for (const auto& [k, v] : c.poses[p].leg_lengths) {
      bool found = false;
      for (const auto& l : c.limbs) found = found || l.name == k;
      if (!found) root["poses"].at(p)["leg_lengths"].fail("no limb named '" + k + "'");
    }
  }
}

// The blocks whose entries are lists, each bounded (limits.hpp).
void parse_lists(const Field& root, const Units& u, Case& c) {
  const Field limbs = root["limbs"];
  for (std::size_t i = 0; i < limbs.size(kMaxLimbs, "limbs"); ++i)
    c.limbs.push_back(parse_limb(limbs.at(i), u));
  if (c.limbs.empty()) limbs.fail("a case needs at least one limb");
  const Field poses = root["poses"];
  for (std::size_t i = 0; i < poses.size(kMaxPoses, "poses"); ++i) {
    c.poses.push_back(parse_pose(poses.at(i), u));
    if (c.poses.back().name.empty()) c.poses.back().name = "pose" + std::to_string(i + 1);
  }
  if (c.poses.empty()) poses.fail("a case needs at least one pose");
}

// The blocks after the mechanism and the poses, which name them.
void parse_studies(const Field& root, const Units& u, Case& c) {
  if (root.has("loads")) c.load = parse_loads(root["loads"], u);
  if (root.has("loaded")) c.loaded = parse_loaded(root["loaded"], u);
  if (root.has("modal")) c.modal = parse_modal(root["modal"], u, c);
  if (root.has("mesh")) c.mesh = parse_mesh(root["mesh"]);
  if (root.has("analytic")) c.analytic = parse_analytic(root["analytic"]);
  if (root.has("paper")) {
    const Field p = root["paper"];
    for (std::size_t i = 0; i < p.size(kMaxPaperValues, "paper values"); ++i)
      c.paper.push_back(parse_paper_value(p.at(i)));
  }
  if (root.has("paper_matrix")) c.paper_matrix = parse_paper_matrix(root["paper_matrix"], c);
  if (root.has("checks")) {
    const Field ch = root["checks"];
    for (std::size_t i = 0; i < ch.size(kMaxChecks, "checks"); ++i)
      c.checks.push_back(parse_check(ch.at(i), c));
  }
  if (root.has("compare")) {
    const Field cmp = root["compare"];
    for (std::size_t i = 0; i < cmp.size(kMaxComparisons, "comparisons"); ++i)
      c.comparisons.push_back(parse_comparison(cmp.at(i), c.file));
  }
  if (root.has("hydraulic")) c.hydraulic = parse_hydraulic(root["hydraulic"], u);
}

}  // namespace

Case parse_case(const YAML::Node& doc, const std::string& file) {
  Case c;
  c.file = file;
  const Field root(doc, "", &c.file);
  // An empty or comments-only file has no node and so no line: it is placed at line 1.
  if (!doc.IsMap() && root.line() == 0)
    throw InputError("a case file is a YAML mapping; this one is empty or holds only comments",
                     file, 1, "");
  if (!doc.IsMap()) root.fail("a case file is a YAML mapping");
  root.keys(case_block());
  c.name = file_name(root["name"], "the output folder");
  if (root.has("title")) c.title = root["title"].str();
  if (root.has("description")) c.description = root["description"].str();
  if (root.has("citation")) c.citation = root["citation"].str();
  if (root.has("notes")) {
    const Field n = root["notes"];
    for (std::size_t i = 0; i < n.size(kMaxNotes, "notes"); ++i) c.notes.push_back(n.at(i).str());
  }
  const Units u = parse_units(root["units"]);
  const Field mats = root["materials"];
  for (const auto& k : mats.map_keys()) c.materials[k] = parse_material(mats[k], k, u);
  const Field secs = root["sections"];
  for (const auto& k : secs.map_keys()) c.sections[k] = parse_section(secs[k], k, u);
  parse_base(root["base"], u, c);
  parse_platform(root["platform"], u, c);
  parse_lists(root, u, c);
  parse_studies(root, u, c);
  cross_check_limbs(c, root);
  cross_check_poses(c, root);
  for (auto& l : c.limbs)
    for (auto& seg : l.segments)
      seg.kappa = shear_factor(c.sections.at(seg.section), c.materials.at(seg.material).nu);
  if (!c.platform_spider_section.empty())
    c.platform_spider_kappa = shear_factor(c.sections.at(c.platform_spider_section),
                                           c.materials.at(c.platform_spider_material).nu);
  return c;
}

namespace {

// The case with its variants and sweeps, each re-parsing the document.
Case load_checked_case(const YAML::Node& doc, const std::string& file) {
  Case c = parse_case(doc, file);
  const Field root(doc, "", &c.file);
  if (root.has("variants")) {
    const Field vs = root["variants"];
    for (std::size_t i = 0; i < vs.size(kMaxVariants, "variants"); ++i) {
      c.variants.push_back(parse_variant(vs.at(i), doc, file, c.name));
      for (std::size_t k = 0; k + 1 < c.variants.size(); ++k)
        if (c.variants[k].name == c.variants.back().name)
          vs.at(i)["name"].fail("duplicate variant name '" + c.variants.back().name + "'");
    }
  }
  if (root.has("sweep")) {
    const Field sw = root["sweep"];
    const Units u = parse_units(root["units"]);
    if (sw.size() > kMaxSweeps)
      sw.fail("expected at most " + std::to_string(kMaxSweeps) + " sweeps, found " +
              std::to_string(sw.size()));
    for (std::size_t i = 0; i < sw.size(); ++i) add_sweep(sw.at(i), doc, file, u, c);
  }
  return c;
}

// yaml-cpp's exceptions as the input's fault, with their place (`where`: the file or the
// "--define k" tag).
InputError yaml_error(const std::string& what, const YAML::Exception& e, const std::string& where) {
  return InputError(what + e.msg + (what.back() == '(' ? ")" : ""), where,
                    e.mark.line >= 0 ? e.mark.line + 1 : 0, "");
}

}  // namespace

}  // namespace schema

Case load_case_from_string(const std::string& yaml_text, const std::string& file) {
  YAML::Node doc;
  try {
    doc = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw schema::yaml_error("YAML syntax error: ", e, file);
  }
  check_yaml_tree(doc, file);
  try {
    return schema::load_checked_case(doc, file);
  } catch (const YAML::Exception& e) {
    // A conversion the schema did not foresee: still the input's fault, with its place.
    throw schema::yaml_error(
        "expected a value of the schema's type, found one yaml-cpp cannot convert (", e, file);
  }
}

Case load_case(const std::string& path) {
  return load_case_from_string(read_case_text(path), path);
}

Case load_case(const std::string& path, const std::vector<std::string>& defined_sweeps) {
  const std::string text = read_case_text(path);
  Case c = load_case_from_string(text, path);
  if (defined_sweeps.empty()) return c;
  const YAML::Node doc = YAML::Load(text);  // parsed without error just above
  const schema::Units u = schema::parse_units(schema::Field(doc, "", &c.file)["units"]);
  for (std::size_t k = 0; k < defined_sweeps.size(); ++k) {
    const std::string where = "--define " + std::to_string(k + 1);
    YAML::Node node;
    try {
      node = YAML::Load(defined_sweeps[k]);
    } catch (const YAML::Exception& e) {
      throw schema::yaml_error("YAML syntax error: ", e, where);
    }
    check_yaml_tree(node, where);
    if (!node.IsMap())
      throw InputError(
          "expected one sweep entry as a YAML mapping, e.g. \"{name: d, design: "
          "{sections: [rod], field: d, range: [20, 40, 5]}}\"",
          where, 0, "");
    try {
      schema::add_sweep(schema::Field(node, "", &where), doc, path, u, c);
    } catch (const YAML::Exception& e) {
      throw schema::yaml_error(
          "expected a value of the schema's type, found one yaml-cpp cannot convert (", e, where);
    }
    c.defined_sweeps.push_back(defined_sweeps[k]);
  }
  return c;
}

namespace {

// `token` in `m` followed by " (<where>)" at every occurrence not already placed.
void place_token(std::string& m, const std::string& token, const SourceRef& src) {
  if (src.line <= 0) return;
  const std::string where = " (" + src.file + ":" + std::to_string(src.line) + ")";
  for (std::size_t at = m.find(token); at != std::string::npos; at = m.find(token, at)) {
    at += token.size();
    if (m.compare(at, 2, " (") == 0) continue;
    m.insert(at, where);
    at += where.size();
  }
}

}  // namespace

std::string with_places(const Case& c, const std::string& message) {
  std::string m = message;
  for (const LimbSpec& l : c.limbs) {
    place_token(m, "limb '" + l.name + "'", l.src);
    for (const JointSpec& j : l.joints) place_token(m, "'" + j.name + "'", j.src);
  }
  return m;
}

std::string to_string(JointType t) {
  switch (t) {
    case JointType::fixed:
      return "fixed";
    case JointType::revolute:
      return "R";
    case JointType::prismatic:
      return "P";
    case JointType::universal:
      return "U";
    case JointType::spherical:
      return "S";
    case JointType::cylindrical:
      return "C";
    case JointType::planar:
      return "planar";
    case JointType::general:
      return "general";
  }
  return "?";
}

std::string to_string(SweepSpec::Kind k) {
  switch (k) {
    case SweepSpec::Kind::grid:
      return "grid";
    case SweepSpec::Kind::trajectory:
      return "trajectory";
    case SweepSpec::Kind::design:
      return "design";
  }
  return "?";
}

std::string to_string(SweepCheckSpec::Kind k) {
  switch (k) {
    case SweepCheckSpec::Kind::symmetric:
      return "symmetric";
    case SweepCheckSpec::Kind::extreme_at:
      return "extreme_at";
    case SweepCheckSpec::Kind::monotonic:
      return "monotonic";
    case SweepCheckSpec::Kind::max_deviation:
      return "max_deviation";
    case SweepCheckSpec::Kind::equal_quantities:
      return "equal_quantities";
    case SweepCheckSpec::Kind::less_than:
      return "less_than";
    case SweepCheckSpec::Kind::less_than_other:
      return "less_than_other";
    case SweepCheckSpec::Kind::rvr:
      return "rvr";
    case SweepCheckSpec::Kind::turning_point:
      return "turning_point";
  }
  return "?";
}

}  // namespace stiffx::crossval
