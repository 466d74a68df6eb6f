#include "crossval/mesh_level.hpp"

#include <algorithm>

namespace stiffx::crossval {

const char* to_string(MeshLevel l) {
  switch (l) {
    case MeshLevel::quick:
      return "quick";
    case MeshLevel::standard:
      return "default";
    case MeshLevel::fine:
      return "fine";
  }
  return "?";
}

std::optional<MeshLevel> parse_mesh_level(const std::string& s) {
  for (MeshLevel l : {MeshLevel::quick, MeshLevel::standard, MeshLevel::fine})
    if (s == to_string(l)) return l;
  return std::nullopt;
}

int beam_elements_per_segment(const MeshSpec& m, MeshLevel level) {
  switch (level) {
    case MeshLevel::quick:
      return std::max(2, m.beam_elements_per_segment / 2);
    case MeshLevel::fine:
      return 2 * m.beam_elements_per_segment;
    case MeshLevel::standard:
      break;
  }
  return m.beam_elements_per_segment;
}

double solid_size_factor(const MeshSpec& m, MeshLevel level) {
  const auto it = m.solid_size.find(level);
  if (it != m.solid_size.end()) return it->second;
  switch (level) {
    case MeshLevel::quick:
      return 0.5;
    case MeshLevel::fine:
      return 0.2;
    case MeshLevel::standard:
      break;
  }
  return 0.3;
}

}  // namespace stiffx::crossval
