#include "crossval/schema/keys.hpp"

#include <algorithm>
#include <set>
#include <sstream>

#include "crossval/schema/blocks.hpp"

namespace stiffx::crossval::schema {

const std::vector<const BlockDecl*>& all_blocks() {
  static const std::vector<const BlockDecl*> blocks = {
      &case_block(),
      &units_block(),
      &material_block(),
      &circle_section_block(),
      &tube_section_block(),
      &rectangle_section_block(),
      &general_section_block(),
      &base_block(),
      &platform_block(),
      &flexibility_block(),
      &limb_block(),
      &rail_block(),
      &segment_block(),
      &joint_block(),
      &springs_block(),
      &pose_block(),
      &loads_block(),
      &loaded_block(),
      &mesh_block(),
      &solid_size_block(),
      &analytic_block(),
      &analytic_params_block(),
      &paper_value_block(),
      &paper_matrix_block(),
      &check_block(),
      &check_reference_block(),
      &comparison_block(),
      &comparison_expect_block(),
      &comparison_known_block(),
      &variant_block(),
      &modal_block(),
      &modal_platform_block(),
      &point_mass_block(),
      &hydraulic_block(),
      &mid_stroke_pose_block(),
      &sweep_block(),
      &grid_block(),
      &coordinates_block(),
      &trajectory_points_block(),
      &trajectory_parametric_block(),
      &trajectory_term_block(),
      &design_block(),
      &sweep_check_block(),
      &sweep_check_reference_block(),
      &other_sweep_block(),
  };
  return blocks;
}

std::string key_list(const BlockDecl& b) {
  std::string list;
  for (const KeyDecl& k : b.keys) list += (list.empty() ? "" : ", ") + k.name;
  return list;
}

namespace {

const char* type_name(ValueType t) {
  switch (t) {
    case ValueType::string:
      return "string";
    case ValueType::name:
      return "name";
    case ValueType::choice:
      return "word";
    case ValueType::number:
      return "number";
    case ValueType::integer:
      return "integer";
    case ValueType::boolean:
      return "boolean";
    case ValueType::point:
      return "[x, y, z]";
    case ValueType::vector6:
      return "6 numbers";
    case ValueType::list:
      return "list";
    case ValueType::map:
      return "mapping";
    case ValueType::reference:
      return "reference";
  }
  return "?";
}

const char* need_name(Need n) {
  switch (n) {
    case Need::required:
      return "yes";
    case Need::optional:
      return "no";
    case Need::conditional:
      return "see meaning";
  }
  return "?";
}

// A table cell: '|' would end the cell early.
std::string cell(const std::string& s) {
  std::string out;
  for (char ch : s) out += ch == '|' ? std::string("\\|") : std::string(1, ch);
  return out.empty() ? "" : out;
}

}  // namespace

std::string key_reference_markdown(const std::vector<const BlockDecl*>& blocks) {
  std::ostringstream os;
  for (const BlockDecl* b : blocks) {
    os << "#### `" << b->path << "`\n\n" << b->doc << "\n\n";
    os << "| key | type | required | unit | accepted | meaning |\n|---|---|---|---|---|---|\n";
    for (const KeyDecl& k : b->keys)
      os << "| `" << k.name << "` | " << type_name(k.type) << " | " << need_name(k.need) << " | "
         << cell(k.unit) << " | " << cell(k.bound) << " | " << cell(k.doc) << " |\n";
    os << "\n";
  }
  return os.str();
}

std::vector<std::pair<std::string, std::string>> documented_keys(const std::string& markdown) {
  std::vector<std::pair<std::string, std::string>> out;
  std::istringstream in(markdown);
  std::string line, block;
  while (std::getline(in, line)) {
    if (line.rfind("#### `", 0) == 0) {
      const auto end = line.find('`', 6);
      block = end == std::string::npos ? "" : line.substr(6, end - 6);
    } else if (line.rfind("| `", 0) == 0 && !block.empty()) {
      const auto end = line.find('`', 3);
      if (end != std::string::npos) out.emplace_back(block, line.substr(3, end - 3));
    }
  }
  return out;
}

std::vector<std::string> key_reference_differences(const std::vector<const BlockDecl*>& blocks,
                                                   const std::string& markdown) {
  std::set<std::pair<std::string, std::string>> declared, documented;
  for (const BlockDecl* b : blocks)
    for (const KeyDecl& k : b->keys) declared.emplace(b->path, k.name);
  for (const auto& p : documented_keys(markdown)) documented.insert(p);
  std::vector<std::string> out;
  for (const auto& [b, k] : declared)
    if (!documented.count({b, k}))
      out.push_back("key '" + k + "' of block '" + b + "' is declared but not documented");
  for (const auto& [b, k] : documented)
    if (!declared.count({b, k}))
      out.push_back("key '" + k + "' of block '" + b + "' is documented but not declared");
  return out;
}

std::string range_bound(double lo, double hi, const std::string& unit) {
  return "[" + g(lo) + ", " + g(hi) + "]" + (unit.empty() ? "" : " " + unit);
}

}  // namespace stiffx::crossval::schema
