#pragma once
/// \file
/// Mesh levels (quick, default, fine) and the policy that turns a level into a discretisation of
/// each FE model. The policy stands here once; the builders take its numbers.
#include <map>
#include <optional>
#include <string>

namespace stiffx::crossval {

/// A named mesh refinement level of a run.
enum class MeshLevel {
  quick,     ///< CI gate: half the beam elements, solid h = 0.5 d
  standard,  ///< "default" in case files and on the command line
  fine,      ///< twice the beam elements, solid h = 0.2 d
};

/// "quick", "default" or "fine".
const char* to_string(MeshLevel l);

/// The level named `s` ("quick", "default", "fine"), or nothing.
std::optional<MeshLevel> parse_mesh_level(const std::string& s);

/// FE mesh settings of a case (`mesh:` block).
struct MeshSpec {
  int beam_elements_per_segment = 8;  ///< Timoshenko elements per link segment at "default"
  /// Solid mesh size h / d per level where the case overrides the built-in factor.
  std::map<MeshLevel, double> solid_size;
};

/// Timoshenko elements per link segment at `level`: the case's count at default, half of it (at
/// least 2) at quick, twice at fine.
int beam_elements_per_segment(const MeshSpec& m, MeshLevel level);

/// Solid target element size relative to the section's outer diameter (rectangle: smaller
/// side) at `level` [-]: the case's mesh.solid_size when given, else 0.5 / 0.3 / 0.2.
double solid_size_factor(const MeshSpec& m, MeshLevel level);

}  // namespace stiffx::crossval
