#pragma once
/// \file
/// The one JSON encoding of numbers, 6-vectors and 6×6 matrices that every JSON file stiffx
/// writes uses (results.json, sweep.json; docs/outputs.md): a matrix is an array of 6 rows of 6
/// numbers (M[i][j] is row i, column j, so `numpy.array(j["K"])` is the matrix), and a number that
/// is not finite is `null`.
#include <nlohmann/json.hpp>

#include "core/types.hpp"

namespace stiffx::crossval {

/// A number, or null when it is NaN or ±inf.
nlohmann::json number_json(double v);

/// A 6-vector as an array of 6 numbers (null where not finite).
nlohmann::json vector_json(const Vec6& v);

/// A 6×6 matrix as an array of 6 rows of 6 numbers (null where not finite).
nlohmann::json matrix_json(const Mat6& M);

}  // namespace stiffx::crossval
