#include "crossval/sweep_part.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <utility>

#include "core/errors.hpp"
#include "crossval/case_input.hpp"

namespace stiffx::crossval {

namespace {

using json = nlohmann::json;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Most points of one sweep (the schema's bound, docs/case-format.md "Limits"); a sweep.json
// claiming more is not one stiffx wrote.
constexpr long long kMaxPointsTotal = 250000;

// One sweep.json being read: its file for the messages, and the checked accessors. Every
// accessor names the dotted field it refuses.
struct Reader {
  const std::string& file;

  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw InputError(what, file, 0, field);
  }
  const json& at(const json& o, const char* key, const std::string& field) const {
    if (!o.is_object()) fail(field, "expected a JSON object, found " + std::string(o.type_name()));
    const auto it = o.find(key);
    if (it == o.end()) fail(field.empty() ? key : field + "." + key, "missing");
    return *it;
  }
  static std::string join(const std::string& field, const char* key) {
    return field.empty() ? key : field + "." + key;
  }
  std::string text(const json& o, const char* key, const std::string& field = "") const {
    const json& v = at(o, key, field);
    if (!v.is_string()) fail(join(field, key), "expected a string, found " + v.dump());
    return v.get<std::string>();
  }
  bool flag(const json& o, const char* key, const std::string& field) const {
    const json& v = at(o, key, field);
    if (!v.is_boolean()) fail(join(field, key), "expected true or false, found " + v.dump());
    return v.get<bool>();
  }
  // An integer in [lo, hi]: a JSON integer (not 1.5, not 1e3), compared before any narrowing,
  // so 2^32 + 1 is refused rather than wrapped to 1.
  long long integer(const json& o, const char* key, long long lo, long long hi,
                    const std::string& field = "") const {
    const json& v = at(o, key, field);
    const std::string f = join(field, key);
    const std::string range =
        "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], found ";
    if (!v.is_number_integer()) fail(f, range + v.dump());
    if (v.is_number_unsigned()) {
      // JSON text parses every non-negative integer as unsigned: compared signed once it fits.
      const std::uint64_t u = v.get<std::uint64_t>();
      if (u > static_cast<std::uint64_t>(std::numeric_limits<long long>::max()))
        fail(f, range + v.dump());
      const auto x = static_cast<long long>(u);
      if (x < lo || x > hi) fail(f, range + v.dump());
      return x;
    }
    const std::int64_t s = v.get<std::int64_t>();
    if (s < lo || s > hi) fail(f, range + v.dump());
    return s;
  }
  double real(const json& v, const std::string& field) const {
    if (v.is_null()) return kNaN;
    if (!v.is_number()) fail(field, "expected a number or null, found " + v.dump());
    return v.get<double>();
  }
  template <int N>
  Eigen::Matrix<double, N, 1> vec(const json& o, const char* key, const std::string& field) const {
    const json& a = at(o, key, field);
    if (!a.is_array() || a.size() != N)
      fail(join(field, key), "expected " + std::to_string(N) + " numbers");
    Eigen::Matrix<double, N, 1> v;
    for (int i = 0; i < N; ++i) v[i] = real(a[static_cast<std::size_t>(i)], join(field, key));
    return v;
  }
  // A 6×6 matrix as 6 rows of 6 numbers (crossval/output/json_values.hpp, the one encoding).
  Mat6 mat(const json& o, const char* key, const std::string& field) const {
    const json& a = at(o, key, field);
    const std::string f = join(field, key);
    if (!a.is_array() || a.size() != 6) fail(f, "expected a 6×6 matrix as 6 rows of 6 numbers");
    Mat6 M;
    for (int i = 0; i < 6; ++i) {
      const json& row = a[static_cast<std::size_t>(i)];
      const std::string fr = f + "[" + std::to_string(i) + "]";
      if (!row.is_array() || row.size() != 6) fail(fr, "expected a row of 6 numbers");
      for (int k = 0; k < 6; ++k) M(i, k) = real(row[static_cast<std::size_t>(k)], fr);
    }
    return M;
  }
};

std::vector<std::string> read_models(const Reader& rd, const json& j) {
  const json& a = rd.at(j, "models", "");
  if (!a.is_array() || a.empty()) rd.fail("models", "expected a non-empty list of model names");
  std::vector<std::string> out;
  std::array<bool, kModelKindCount> seen{};
  for (const json& m : a) {
    const auto k = m.is_string() ? parse_model_kind(m.get<std::string>()) : std::nullopt;
    if (!k) rd.fail("models", "expected a model name, found " + m.dump());
    if (seen[index_of(*k)]) rd.fail("models", "expected each model once, found " + m.dump());
    seen[index_of(*k)] = true;
  }
  for (ModelKind m : kModelKinds)
    if (seen[index_of(m)]) out.push_back(to_string(m));
  return out;
}

json parse(const std::string& text, const std::string& file) {
  try {
    return json::parse(text);
  } catch (const json::exception& e) {
    throw InputError(std::string("expected a stiffx sweep.json, found malformed JSON: ") + e.what(),
                     file, 0, "");
  }
}

SweepIdentity identity_of(const Reader& rd, const json& j) {
  SweepIdentity id;
  id.file = rd.file;
  id.format = rd.text(j, "format");
  if (id.format != kSweepFormat)
    rd.fail("format", std::string("expected ") + kSweepFormat + ", found '" + id.format +
                          "' (a part written by another stiffx version: rerun its shard)");
  id.stiffx_version = rd.text(j, "stiffx_version");
  id.stiffx_commit = rd.text(j, "stiffx_commit");
  id.case_name = rd.text(j, "case");
  id.case_file = rd.text(j, "case_file");
  id.sweep = rd.text(j, "sweep");
  if (j.contains("defined_sweeps")) {
    const json& d = j.at("defined_sweeps");
    if (!d.is_array()) rd.fail("defined_sweeps", "expected a list of strings");
    for (const json& s : d) {
      if (!s.is_string()) rd.fail("defined_sweeps", "expected a string, found " + s.dump());
      id.defined_sweeps.push_back(s.get<std::string>());
    }
  }
  id.case_digest = rd.text(j, "case_digest");
  id.sweep_digest = rd.text(j, "sweep_digest");
  id.values_checksum = rd.text(j, "values_checksum");
  id.models = read_models(rd, j);
  id.mesh_level = rd.text(j, "mesh_level");
  if (!parse_mesh_level(id.mesh_level))
    rd.fail("mesh_level", "expected quick, default or fine, found '" + id.mesh_level + "'");
  id.n_points_total = static_cast<std::size_t>(rd.integer(j, "n_points_total", 1, kMaxPointsTotal));
  id.n_shards = static_cast<int>(rd.integer(j, "n_shards", 1, std::numeric_limits<int>::max()));
  id.shard = static_cast<int>(rd.integer(j, "shard", 0, id.n_shards - 1));
  return id;
}

std::string joined(const std::vector<std::string>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + json(v[i]).dump();
  return s + "]";
}

// The checks of a part against the case as loaded now and this stiffx.
void check_against_case(const Reader& rd, const SweepIdentity& id, const Case& c,
                        const SweepSpec& s) {
  const auto expect = [&](const char* field, const std::string& found, const std::string& now,
                          const std::string& why) {
    if (found != now)
      rd.fail(field, "expected " + now + ", found " + found + ": " + why + "; rerun the shard");
  };
  const std::string stale = "this part was written by another stiffx build";
  expect("stiffx_version", id.stiffx_version, stiffx_version(), stale);
  expect("stiffx_commit", id.stiffx_commit, stiffx_commit(), stale);
  expect("case_digest", id.case_digest, case_digest(c),
         "the case " + c.file + " resolves differently now than when this part was written");
  expect("sweep_digest", id.sweep_digest, sweep_digest(s),
         "sweep '" + s.name + "' of " + c.file +
             " resolves differently now than when this part was written");
  expect("n_points_total", std::to_string(id.n_points_total), std::to_string(s.points.size()),
         "sweep '" + s.name + "' has another number of points now");
}

SweepPoint read_point(const Reader& rd, const json& jp, const SweepRun& r, const std::string& f) {
  SweepPoint p;
  p.index = static_cast<int>(
      rd.integer(jp, "index", 0, static_cast<long long>(r.spec->points.size()) - 1, f));
  if (p.index % r.n_shards != r.shard)
    rd.fail(f + ".index", "expected a point of shard " + std::to_string(r.shard) + "/" +
                              std::to_string(r.n_shards) + " (index % " +
                              std::to_string(r.n_shards) + " == " + std::to_string(r.shard) +
                              "), found point " + std::to_string(p.index));
  p.placed = rd.flag(jp, "placed", f);
  p.status = rd.text(jp, "status", f);
  if (r.spec->singularity_condition > 0) {
    p.condition = rd.real(rd.at(jp, "condition", f), f + ".condition");
    p.near_singular = rd.flag(jp, "near_singular", f);
  }
  p.coordinates = rd.vec<6>(jp, "coordinates", f);
  p.load = rd.vec<6>(jp, "load", f);
  const json& jm = rd.at(jp, "models", f);
  for (ModelKind m : kModelKinds) {
    if (!r.models[index_of(m)]) continue;
    const std::string fm = f + ".models." + to_string(m);
    const json& e = rd.at(jm, to_string(m), f + ".models");
    SweepModelValue& v = p.model(m);
    const bool available = rd.flag(e, "available", fm);
    v.status = ModelStatus::from_text(available, rd.text(e, "status", fm));
    v.K = rd.mat(e, "K", fm);
    v.C = rd.mat(e, "C", fm);
    if (!v.available()) continue;
    const InverseResidual ir = inverse_residual(v.K, v.C);
    if (!(ir.residual <= ir.bound))
      rd.fail(fm, "expected K and C inverse to round-off (scaled residual at most " +
                      std::to_string(ir.bound) + "), found residual " +
                      std::to_string(ir.residual) + ": the part was edited or damaged");
  }
  return p;
}

}  // namespace

SweepRun read_sweep_part(const std::string& text, const Case& c, const std::string& file) {
  const json j = parse(text, file);
  const Reader rd{file};
  const SweepIdentity id = identity_of(rd, j);
  SweepRun r;
  r.c = &c;
  r.source = file;
  if (id.case_name != c.name)
    rd.fail("case", "expected a sweep of case '" + c.name + "', found '" + id.case_name + "'");
  for (const auto& s : c.sweeps)
    if (s.name == id.sweep) r.spec = &s;
  if (!r.spec) rd.fail("sweep", "the case " + c.file + " has no sweep '" + id.sweep + "'");
  check_against_case(rd, id, c, *r.spec);
  r.shard = id.shard;
  r.n_shards = id.n_shards;
  r.mesh_level = *parse_mesh_level(id.mesh_level);
  r.models = {};
  for (const std::string& m : id.models) r.models[index_of(*parse_model_kind(m))] = true;
  const json& pts = rd.at(j, "points", "");
  if (!pts.is_array()) rd.fail("points", "expected a list of points");
  std::vector<bool> seen(r.spec->points.size(), false);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const std::string f = "points[" + std::to_string(i) + "]";
    SweepPoint p = read_point(rd, pts[i], r, f);
    if (seen[static_cast<std::size_t>(p.index)])
      rd.fail(f + ".index", "expected each point once, found point " + std::to_string(p.index) +
                                " again (a duplicated point)");
    seen[static_cast<std::size_t>(p.index)] = true;
    r.points.push_back(std::move(p));
  }
  std::sort(r.points.begin(), r.points.end(),
            [](const SweepPoint& a, const SweepPoint& b) { return a.index < b.index; });
  const std::string sum = values_checksum(r);
  if (sum != id.values_checksum)
    rd.fail("values_checksum", "expected " + sum + " (the checksum of the values read), found " +
                                   id.values_checksum + ": the part was edited or damaged");
  return r;
}

SweepRun join_sweep_parts(std::vector<SweepRun> parts) {
  STIFFX_CHECK(!parts.empty(), InputError, "merge: no parts");
  SweepRun r = parts.front();
  r.points.clear();
  r.checks.clear();
  r.seconds = 0;
  r.source.clear();
  const auto name = [](const SweepRun& p) { return p.source.empty() ? "a part" : p.source; };
  std::map<int, const SweepRun*> by_shard;
  std::vector<const SweepRun*> owner(r.spec->points.size(), nullptr);
  for (const SweepRun& p : parts) {
    STIFFX_CHECK(p.spec == r.spec && p.c == r.c, InputError,
                 "merge: " << name(p) << " is a part of another sweep than " << name(parts[0]));
    STIFFX_CHECK(p.n_shards == r.n_shards && p.models == r.models && p.mesh_level == r.mesh_level,
                 InputError,
                 "merge: " << name(p) << " and " << name(parts[0])
                           << " differ in n_shards, models or mesh_level");
    STIFFX_CHECK(
        p.shard >= 0 && p.shard < r.n_shards, InputError,
        "merge: " << name(p) << ": shard " << p.shard << " is not in [0, " << r.n_shards << ")");
    const auto [it, fresh] = by_shard.emplace(p.shard, &p);
    STIFFX_CHECK(fresh, InputError,
                 "merge: shard " << p.shard << "/" << r.n_shards << " given twice ("
                                 << name(*it->second) << " and " << name(p) << ")");
    r.n_threads = std::max(r.n_threads, p.n_threads);
    for (const SweepPoint& pt : p.points) {
      const auto k = static_cast<std::size_t>(pt.index);
      STIFFX_CHECK(pt.index >= 0 && k < owner.size(), InputError,
                   "merge: " << name(p) << ": point index " << pt.index << " out of range");
      STIFFX_CHECK(!owner[k], InputError,
                   "merge: point " << pt.index << " is in both " << name(*owner[k]) << " and "
                                   << name(p) << " (a duplicated point)");
      owner[k] = &p;
      r.points.push_back(pt);
    }
  }
  // The shards are distinct and in range: all are there when there are n_shards of them (the
  // first missing one is found among the first parts.size() + 1 indices; n_shards may be 2^31).
  if (by_shard.size() != static_cast<std::size_t>(r.n_shards)) {
    int i = 0;
    while (by_shard.count(i)) ++i;
    throw InputError("merge: shard " + std::to_string(i) + "/" + std::to_string(r.n_shards) +
                     " is missing");
  }
  for (std::size_t k = 0; k < owner.size(); ++k)
    STIFFX_CHECK(owner[k], InputError,
                 "merge: point " << k << " is in no part (a missing point; shard "
                                 << k % static_cast<std::size_t>(r.n_shards) << "/" << r.n_shards
                                 << ")");
  std::sort(r.points.begin(), r.points.end(),
            [](const SweepPoint& a, const SweepPoint& b) { return a.index < b.index; });
  r.shard = 0;
  r.n_shards = 1;
  return r;
}

std::string read_sweep_part_text(const std::string& path) {
  return read_input_text(path, kMaxSweepPartBytes, "sweep part");
}

SweepIdentity read_sweep_identity(const std::string& text, const std::string& file) {
  const json j = parse(text, file);
  return identity_of(Reader{file}, j);
}

void check_same_run(const SweepIdentity& a, const SweepIdentity& b) {
  const std::pair<const char*, std::pair<std::string, std::string>> fields[] = {
      {"format", {a.format, b.format}},
      {"stiffx_version", {a.stiffx_version, b.stiffx_version}},
      {"stiffx_commit", {a.stiffx_commit, b.stiffx_commit}},
      {"case", {a.case_name, b.case_name}},
      {"case_file", {a.case_file, b.case_file}},
      {"defined_sweeps", {joined(a.defined_sweeps), joined(b.defined_sweeps)}},
      {"sweep", {a.sweep, b.sweep}},
      {"case_digest", {a.case_digest, b.case_digest}},
      {"sweep_digest", {a.sweep_digest, b.sweep_digest}},
      {"models", {joined(a.models), joined(b.models)}},
      {"mesh_level", {a.mesh_level, b.mesh_level}},
      {"n_shards", {std::to_string(a.n_shards), std::to_string(b.n_shards)}},
      {"n_points_total", {std::to_string(a.n_points_total), std::to_string(b.n_points_total)}},
  };
  for (const auto& [name, v] : fields)
    if (v.first != v.second)
      throw InputError("parts " + a.file + " and " + b.file + " differ in " + name + " (" +
                           v.first + " against " + v.second + "): not parts of one sweep run",
                       b.file, 0, name);
}

InverseResidual inverse_residual(const Mat6& K, const Mat6& C) {
  InverseResidual out;
  // Bound: one of K and C is the computed inverse of the other (C = LDLᵀ solve of K for the
  // analytic models, K = LLᵀ solve of C for the FE models: stages/models.cpp,
  // fem/platform_stiffness.cpp), then symmetrized. In the Jacobi scaling Kd = D K D,
  // Cd = D⁻¹ C D⁻¹ (unit diagonal, within √n of the best diagonal scaling: van der Sluis;
  // Cholesky's rounding is invariant under it) the solve leaves a residual of at most about
  // 3n·u·κ(Kd) (Higham, Accuracy and Stability of Numerical Algorithms, 2nd ed., Thm 10.4 and
  // §14.1), and the symmetrization adds K·(C − Cᵀ)/2, whose size is at most κ(Kd) times that
  // residual: hence c·n·ε·κ², with c = 64 covering the solve (3), the product K·C and the scaling
  // (1 each) and a margin. Capped at 0.5: a K or C off by a factor (a doubled K gives residual 1)
  // is always refused, and a pair whose residual exceeds 0.5 is not inverse to one digit, so no
  // index computed from it means anything. Measured on a 5 × 5 grid of the Zhang case (analytic,
  // paper's method, beam): residual / (n·ε·κ) at most 0.11
  // (tests/crossval/stages/sweep_part_test.cpp).
  Vec6 d;
  for (int i = 0; i < 6; ++i) {
    if (!(K(i, i) > 0) || !std::isfinite(K(i, i))) {
      out.residual = out.bound = std::numeric_limits<double>::infinity();
      return out;
    }
    d[i] = 1 / std::sqrt(K(i, i));
  }
  const Mat6 Kd = d.asDiagonal() * K * d.asDiagonal();
  const Mat6 Cd = d.cwiseInverse().asDiagonal() * C * d.cwiseInverse().asDiagonal();
  const Mat6 R = Kd * Cd - Mat6::Identity();
  out.residual = R.allFinite() ? R.cwiseAbs().maxCoeff() : std::numeric_limits<double>::infinity();
  const Eigen::SelfAdjointEigenSolver<Mat6> eig(0.5 * (Kd + Kd.transpose()),
                                                Eigen::EigenvaluesOnly);
  const double lo = eig.eigenvalues().minCoeff(), hi = eig.eigenvalues().maxCoeff();
  const double kappa = lo > 0 ? hi / lo : std::numeric_limits<double>::infinity();
  out.bound = std::min(0.5, 64 * 6 * std::numeric_limits<double>::epsilon() * kappa * kappa);
  return out;
}

}  // namespace stiffx::crossval
