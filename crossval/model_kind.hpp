#pragma once
/// \file
/// The three models stiffx builds from one case (docs/architecture.md, "Data flow"). A type, not
/// a string: every table, loop and check names its model by this enum.
#include <array>
#include <optional>
#include <ostream>
#include <string>

namespace stiffx::crossval {

/// Which platform-stiffness model.
enum class ModelKind {
  analytic,  ///< screw-theory limb wrench systems, K = Jᵀ k J (analytic/)
  beam,      ///< Timoshenko beams + joint connectors (fem/)
  solid,     ///< gmsh tet10 links + couplings + connectors (fem/, meshes/)
  /// The paper's own hand-derived model as stiffx implements it (analytic/, e.g. Zhang 2018
  /// eqs 18–25), where the case names one (`analytic.paper_method`).
  paper_method,
};

/// Every model kind, in report order.
inline constexpr std::array<ModelKind, 4> kModelKinds = {ModelKind::analytic, ModelKind::beam,
                                                         ModelKind::solid, ModelKind::paper_method};

/// "analytic", "beam", "solid" or "paper_method".
const char* to_string(ModelKind m);

/// The kind named `s`, or nothing for an unknown name.
std::optional<ModelKind> parse_model_kind(const std::string& s);

/// Writes the kind's name.
inline std::ostream& operator<<(std::ostream& os, ModelKind m) {
  return os << to_string(m);
}

/// Index of a kind in kModelKinds (0, 1, 2), for arrays indexed by model.
constexpr std::size_t index_of(ModelKind m) {
  return static_cast<std::size_t>(m);
}

}  // namespace stiffx::crossval
