#include "crossval/model_kind.hpp"

namespace stiffx::crossval {

const char* to_string(ModelKind m) {
  switch (m) {
    case ModelKind::analytic:
      return "analytic";
    case ModelKind::beam:
      return "beam";
    case ModelKind::solid:
      return "solid";
    case ModelKind::paper_method:
      return "paper_method";
    case ModelKind::paper_matrix:
      return "paper_matrix";
    case ModelKind::solid_condensed:
      return "solid_condensed";
  }
  return "?";
}

std::optional<ModelKind> parse_model_kind(const std::string& s) {
  for (ModelKind m : kModelKinds)
    if (s == to_string(m)) return m;
  return std::nullopt;
}

}  // namespace stiffx::crossval
