#include "crossval/output/json_values.hpp"

#include <cmath>

namespace stiffx::crossval {

nlohmann::json number_json(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

nlohmann::json vector_json(const Vec6& v) {
  nlohmann::json a = nlohmann::json::array();
  for (int i = 0; i < 6; ++i) a.push_back(number_json(v[i]));
  return a;
}

nlohmann::json matrix_json(const Mat6& M) {
  nlohmann::json a = nlohmann::json::array();
  for (int i = 0; i < 6; ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (int j = 0; j < 6; ++j) row.push_back(number_json(M(i, j)));
    a.push_back(row);
  }
  return a;
}

}  // namespace stiffx::crossval
