#include "crossval/output/sweep_maps.hpp"

#include <cmath>
#include <limits>

namespace stiffx::crossval {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}  // namespace

std::vector<std::pair<ModelKind, ModelKind>> deviation_pairs(const SweepRun& r) {
  std::vector<std::pair<ModelKind, ModelKind>> out;
  const auto want = [&](ModelKind m) { return r.models[index_of(m)]; };
  for (const auto& [m, ref] : {std::pair{ModelKind::beam, ModelKind::analytic},
                               std::pair{ModelKind::beam, ModelKind::paper_method},
                               std::pair{ModelKind::solid_condensed, ModelKind::solid},
                               std::pair{ModelKind::solid_condensed, ModelKind::beam}})
    if (want(m) && want(ref)) out.emplace_back(m, ref);
  return out;
}

std::size_t column_index(const std::string& name) {
  const auto& cols = sweep_columns();
  for (std::size_t i = 0; i < cols.size(); ++i)
    if (cols[i].name == name) return i;
  return cols.size();
}

std::vector<double> column_map(const SweepRun& r, ModelKind m, std::size_t col) {
  std::vector<double> v(r.spec->points.size(), kNaN);
  for (const SweepPoint& p : r.points)
    v[static_cast<std::size_t>(p.index)] = sweep_values(p, m)[col];
  return v;
}

std::vector<double> deviation_map(const std::vector<double>& a, const std::vector<double>& ref) {
  std::vector<double> d(a.size(), kNaN);
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::isfinite(a[i]) && std::isfinite(ref[i]) && ref[i] != 0)
      d[i] = (a[i] - ref[i]) / std::abs(ref[i]);
  return d;
}

std::vector<std::string> plotted_columns(const SweepRun& r) {
  std::vector<std::string> cols = {"K11", "K22", "K33", "K44", "K55", "K66", "eig_min", "eig_max"};
  bool loaded = false;
  for (const auto& p : r.points) loaded = loaded || !p.load.isZero();
  if (loaded)
    for (const char* d : {"d1", "d2", "d3", "d4", "d5", "d6"}) cols.push_back(d);
  if (r.spec->kind != SweepSpec::Kind::grid)
    for (const char* d : {"ksi", "tlsi", "tasi"}) cols.push_back(d);
  return cols;
}

}  // namespace stiffx::crossval
