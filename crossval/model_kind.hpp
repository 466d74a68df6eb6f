#pragma once
/// \file
/// The models stiffx builds (or, for a printed matrix, takes) for one case (docs/architecture.md,
/// "Data flow"). A type, not a string: every table, loop and check names its model by this enum.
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
  /// The stiffness matrix the paper prints (`paper_matrix`), taken as given: no stiffx
  /// mechanics, so its deflections show what the printed matrix says under the case's load.
  paper_matrix,
  /// The solid model by static condensation (crossval/condensed_builder.hpp): each meshed link
  /// condensed once onto its joint nodes (a 12×12 superelement), assembled per pose with the
  /// connectors and the rigid platform. Equals `solid` to round-off for fixed-length links; a
  /// link whose length changes with the pose is length-adjusted (docs/architecture.md,
  /// "Superelements"). Off unless asked for (`--models …,solid_condensed`).
  solid_condensed,
};

/// Every model kind, in report order.
inline constexpr std::array<ModelKind, 6> kModelKinds = {
    ModelKind::analytic,     ModelKind::beam,         ModelKind::solid,
    ModelKind::paper_method, ModelKind::paper_matrix, ModelKind::solid_condensed};

/// Number of model kinds (the size of arrays indexed by model).
inline constexpr std::size_t kModelKindCount = kModelKinds.size();

/// "analytic", "beam", "solid", "paper_method", "paper_matrix" or "solid_condensed".
const char* to_string(ModelKind m);

/// The kind named `s`, or nothing for an unknown name.
std::optional<ModelKind> parse_model_kind(const std::string& s);

/// Writes the kind's name.
inline std::ostream& operator<<(std::ostream& os, ModelKind m) {
  return os << to_string(m);
}

/// Index of a kind in kModelKinds (0 … kModelKindCount − 1), for arrays indexed by model.
constexpr std::size_t index_of(ModelKind m) {
  return static_cast<std::size_t>(m);
}

}  // namespace stiffx::crossval
