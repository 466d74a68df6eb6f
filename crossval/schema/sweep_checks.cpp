// The checks of a sweep (docs/case-format.md, "Sweep checks"): each kind reduces the map to one
// statistic (crossval/sweep_spec.hpp), bounded here by what the statistic can mean, so that no
// tolerance or band passes every map.
#include <algorithm>
#include <cmath>
#include <set>

#include "crossval/schema/blocks.hpp"
#include "crossval/schema/limits.hpp"
#include "crossval/schema/sweep_design.hpp"

namespace stiffx::crossval::schema {

namespace {

using K = SweepCheckSpec::Kind;

// A ratio statistic (less_than, less_than_other, rvr with quantity2) claims "q below q2" at a
// tolerance of 1; at most 10 (q within a decade of q2) still claims something.
constexpr double kMaxRatioTolerance = 10;
// A known deviation of a ratio: a band no wider than a factor 10 (high <= 10 low), else it
// accepts values a decade apart; and high at most 1e6 (the bound of an RVR's paper value).
constexpr double kMaxRatioBandWidth = 10, kMaxRatioBand = 1e6;
// An RVR itself [%] (rvr without paper and quantity2): at most 1e6 % (a 10^4-fold variation),
// as a paper's RVR.
constexpr double kMaxRvr = 1e6;

// The names a sweep check may give as its quantity besides case-file quantities: the index
// columns and the profile quantities (crossval/sweep_spec.hpp), listed for the key reference.
std::string index_names() {
  std::string out;
  for (int i = 0; i < kSweepIndexCount; ++i)
    out += (i ? ", " : "") + std::string(to_string(static_cast<SweepIndex>(i)));
  return out;
}
std::string profile_names() {
  std::string out;
  for (int i = 0; i < kProfileQuantityCount; ++i)
    out += (i ? ", " : "") + std::string(to_string(static_cast<ProfileQuantity>(i)));
  return out;
}

}  // namespace

const BlockDecl& sweep_check_block() {
  static const BlockDecl b{
      "sweep[].checks[]",
      "A claim about the map, reduced to one statistic (docs/case-format.md, Sweep checks).",
      {{"name", ValueType::name, Need::required, "", "letters, digits, _ - .",
        "its name in reports and JUnit"},
       {"kind", ValueType::choice, Need::required, "",
        "symmetric, extreme_at, monotonic, max_deviation, equal_quantities, less_than, "
        "less_than_other, rvr, turning_point",
        "the statistic"},
       {"claim", ValueType::string, Need::required, "", "", "the paper's claim in words"},
       {"why", ValueType::string, Need::required, "", "a sentence",
        "the justification of the tolerance or band"},
       {"model", ValueType::choice, Need::required, "", "a model", "the model checked"},
       {"quantity", ValueType::string, Need::required, "",
        "a quantity, " + index_names() + " or " + profile_names(), "what the statistic is of"},
       {"quantity2", ValueType::string, Need::conditional, "", "as quantity",
        "equal_quantities, less_than, rvr: the other quantity"},
       {"reference", ValueType::map, Need::conditional, "", "",
        "max_deviation: the reference model (block sweep[].checks[].reference)"},
       {"axis", ValueType::string, Need::conditional, "", "an axis of the sweep",
        "symmetric, monotonic"},
       {"direction", ValueType::choice, Need::conditional, "", "increasing, decreasing",
        "monotonic"},
       {"extreme", ValueType::choice, Need::conditional, "", "max, min", "extreme_at"},
       {"at", ValueType::map, Need::conditional, "file units", "axis -> value",
        "extreme_at, turning_point: the claimed location"},
       {"tolerance", ValueType::number, Need::conditional, "-",
        ">= 0; relative statistics at most " + g(kMaxTolerance) + ", ratios " +
            g(kMaxRatioTolerance) + ", distances below the swept span",
        "the claim holds: statistic at most this"},
       {"expect_deviation", ValueType::list, Need::conditional, "-",
        "0 < low < high; relative at most " + g(kMaxDeviationBand) + ", ratios high <= " +
            g(kMaxRatioBandWidth) + " low, distances narrower than the swept span",
        "a measured contradiction: statistic inside [low, high]"},
       {"other", ValueType::map, Need::conditional, "", "",
        "less_than_other: the other case's sweep (block sweep[].checks[].other)"},
       {"paper", ValueType::number, Need::conditional, "%", "[1e-06, 1e+06] %",
        "rvr without quantity2: the paper's RVR"}}};
  return b;
}

const BlockDecl& sweep_check_reference_block() {
  static const BlockDecl b{
      "sweep[].checks[].reference",
      "The reference model of a max_deviation check.",
      {{"model", ValueType::choice, Need::required, "", "a model", "the reference model"}}};
  return b;
}

const BlockDecl& other_sweep_block() {
  static const BlockDecl b{
      "sweep[].checks[].other",
      "The sweep of another case that less_than_other compares with, point by point (the same "
      "points: checked when both are run).",
      {{"case", ValueType::string, Need::required, "", "a case file",
        "relative to this file's folder"},
       {"sweep", ValueType::string, Need::required, "", "a sweep of that case", "its name"}}};
  return b;
}

namespace {

SweepCheckSpec::Kind sweep_check_kind(const Field& f) {
  static const std::vector<std::pair<std::string, K>> kinds = {
      {"symmetric", K::symmetric},
      {"extreme_at", K::extreme_at},
      {"monotonic", K::monotonic},
      {"max_deviation", K::max_deviation},
      {"equal_quantities", K::equal_quantities},
      {"less_than", K::less_than},
      {"less_than_other", K::less_than_other},
      {"rvr", K::rvr},
      {"turning_point", K::turning_point}};
  const std::string kind = f.str();
  std::string list;
  for (const auto& [name, k] : kinds) {
    if (name == kind) return k;
    list += (list.empty() ? "" : ", ") + name;
  }
  f.fail("unknown sweep check kind '" + kind + "' (expected " + list + ")");
}

// less_than_other: the other case's file (resolved against this one's folder) and sweep.
void parse_other_sweep(const Field& o, SweepCheckSpec& k) {
  o.keys(other_sweep_block());
  k.other_file = path_beside(k.src_file, o["case"].str());
  k.other_sweep = o["sweep"].str();
}

// What a check's statistic measures, for its ceilings.
enum class Statistic { relative, ratio, rvr, distance };

Statistic statistic_of(const SweepCheckSpec& k) {
  switch (k.kind) {
    case K::less_than:
    case K::less_than_other:
      return Statistic::ratio;
    case K::rvr:
      return !k.quantity2.empty() ? Statistic::ratio
             : k.paper            ? Statistic::relative
                                  : Statistic::rvr;
    case K::extreme_at:
    case K::turning_point:
      return Statistic::distance;
    default:
      return Statistic::relative;
  }
}

// The largest distance a location statistic can take on the sweep: the diagonal of the swept
// region over the check's axes, SI (turning_point reports the span when there is no turning
// point, so a band may reach it).
double swept_span(const SweepSpec& s, std::size_t n_axes) {
  double d2 = 0;
  for (std::size_t a = 0; a < n_axes; ++a) {
    const auto [lo, hi] = std::minmax_element(s.axes[a].values.begin(), s.axes[a].values.end());
    d2 += (*hi - *lo) * (*hi - *lo);
  }
  return std::sqrt(d2);
}

// The ceiling of a tolerance, and the band's check, by what the statistic measures.
void bound_band(const Field& f, const SweepCheckSpec& k, double span) {
  const Statistic st = statistic_of(k);
  if (!k.expected_deviation) {
    const double t = k.tolerance;
    if (st == Statistic::relative && t > kMaxTolerance)
      f["tolerance"].fail("expected a tolerance of at most " + g(kMaxTolerance) +
                          " for a relative statistic (above it any map passes), found " + g(t));
    if (st == Statistic::ratio && t > kMaxRatioTolerance)
      f["tolerance"].fail("expected a tolerance of at most " + g(kMaxRatioTolerance) +
                          " for a ratio (1: q below q2), found " + g(t));
    if (st == Statistic::rvr && t > kMaxRvr)
      f["tolerance"].fail("expected an RVR tolerance of at most " + g(kMaxRvr) + " %, found " +
                          g(t));
    if (st == Statistic::distance && span > 0 && !(t < span))
      f["tolerance"].fail(
          "expected a distance below the swept span " + g(span) +
          " (in the axes' values; a tolerance that reaches it passes any location), found " + g(t));
    return;
  }
  const Field b = f["expect_deviation"];
  const double lo = k.deviation_low, hi = k.deviation_high;
  if (st == Statistic::relative && hi > kMaxDeviationBand)
    b.at(1).fail("expected a deviation of at most " + g(kMaxDeviationBand) +
                 " (1000 %: a wider band accepts any value), found " + g(hi));
  if (st == Statistic::ratio && (hi > kMaxRatioBand || hi > kMaxRatioBandWidth * lo))
    b.fail("expected a ratio band with high <= " + g(kMaxRatioBandWidth) +
           " low and high <= " + g(kMaxRatioBand) +
           " (a wider band accepts values a decade apart), found [" + g(lo) + ", " + g(hi) + "]");
  if (st == Statistic::rvr && hi > kMaxRvr)
    b.at(1).fail("expected an RVR of at most " + g(kMaxRvr) + " %, found " + g(hi));
  // A location is at most the span away; a band as wide as the span accepts any location (its
  // low end may sit just above 0). turning_point's "no turning point" statistic is the span
  // itself, so a band may bracket the span.
  if (st == Statistic::distance && span > 0 && !(hi - lo < span))
    b.fail("expected a band narrower than the swept span " + g(span) +
           " (in the axes' values: a band that wide accepts any location), found [" + g(lo) + ", " +
           g(hi) + "]");
}

// The check's statistic band: a tolerance (the claim holds) or an expected deviation.
void parse_check_band(const Field& f, SweepCheckSpec& k) {
  if (f.has("tolerance") == f.has("expect_deviation"))
    f.fail(
        "give exactly one of tolerance (the claim holds) and expect_deviation (stiffx "
        "contradicts it by a measured amount)");
  if (f.has("tolerance")) {
    k.tolerance = f["tolerance"].num();
    if (!(k.tolerance >= 0)) f["tolerance"].fail("expected a number >= 0");
  } else {
    const Field b = f["expect_deviation"];
    if (b.size() != 2) b.fail("expected [low, high], the band of the check's statistic");
    k.expected_deviation = true;
    k.deviation_low = b.at(0).num();
    k.deviation_high = b.at(1).num();
    if (!(0 < k.deviation_low && k.deviation_low < k.deviation_high))
      b.fail("expected 0 < low < high: a contradiction must fail when it vanishes");
  }
}

// A quantity of a sweep check, resolved here: an index column, a profile quantity (path_*,
// design x trajectory sweeps only) or a case-file quantity.
SweepQuantity read_quantity(const Field& q, const SweepSpec& s) {
  SweepQuantity out;
  out.name = q.str();
  out.profile = parse_profile_quantity(out.name);
  if (out.profile && !s.has_profile())
    q.fail("'" + out.name + "' is a path average per design value: it needs a design sweep " +
           "with a trajectory");
  if (!out.profile) out.index = parse_sweep_index(out.name);
  if (!out.profile && !out.index) out.q = quantity(q);
  return out;
}

// The kinds and quantities that go together: profile kinds over profile quantities.
void check_profile_use(const Field& f, const SweepCheckSpec& k) {
  const bool profile_kind = k.kind == K::rvr || k.kind == K::turning_point;
  if (profile_kind && !k.over_profile)
    f["quantity"].fail("a " + to_string(k.kind) +
                       " check needs a profile quantity (path_asi, path_csi, path_tlsi, "
                       "path_tasi, path_ksi)");
  if (k.over_profile && !profile_kind && k.kind != K::monotonic && k.kind != K::extreme_at &&
      k.kind != K::less_than_other)
    f["kind"].fail(
        "over a profile (path_*), the check kinds are monotonic, extreme_at, "
        "less_than_other, rvr and turning_point");
}

// The kind's own keys: axis, direction, extreme, location, reference, other, quantity2, paper.
void parse_kind_keys(const Field& f, const SweepSpec& s, const Units& u, std::size_t n_axes,
                     SweepCheckSpec& k) {
  auto axis_name = [&](const Field& a) {
    const std::string name = a.str();
    for (std::size_t i = 0; i < n_axes; ++i)
      if (s.axes[i].name == name) return name;
    a.fail(k.over_profile ? "a profile check runs along the design axis '" + s.axes[0].name + "'"
                          : "the sweep has no axis '" + name + "'");
  };
  if (k.kind == K::symmetric || k.kind == K::monotonic) k.axis = axis_name(f["axis"]);
  if (k.kind == K::monotonic) {
    const std::string d = f["direction"].str();
    if (d != "increasing" && d != "decreasing")
      f["direction"].fail("expected increasing or decreasing");
    k.direction = d == "increasing" ? 1 : -1;
  }
  if (k.kind == K::extreme_at) {
    const std::string e = f["extreme"].str();
    if (e != "max" && e != "min") f["extreme"].fail("expected max or min");
    k.maximum = e == "max";
  }
  if (k.kind == K::extreme_at || k.kind == K::turning_point) {
    const Field at = f["at"];
    for (std::size_t a = 0; a < n_axes; ++a) {
      const SweepAxis& ax = s.axes[a];
      if (!at.has(ax.name)) at.fail("give the claimed location on axis '" + ax.name + "'");
      k.at.push_back(at[ax.name].num() * coordinate_factor(u, ax.name));
    }
  }
  if (k.kind == K::max_deviation) {
    const Field r = f["reference"];
    r.keys(sweep_check_reference_block());
    k.ref_model = model_kind(r["model"]);
  }
  if (k.kind == K::less_than_other) parse_other_sweep(f["other"], k);
  if (k.kind == K::equal_quantities || k.kind == K::less_than ||
      (k.kind == K::rvr && f.has("quantity2"))) {
    k.quantity2 = read_quantity(f["quantity2"], s);
    if (k.quantity2.profile.has_value() != k.over_profile)
      f["quantity2"].fail(k.over_profile
                              ? "compare a profile quantity with another one (path_*)"
                              : "a path_* quantity needs a path_* quantity to compare with");
  }
  if (f.has("paper")) {
    if (k.kind != K::rvr || f.has("quantity2"))
      f["paper"].fail("paper (the paper's value [%]) belongs to an rvr check without quantity2");
    // An RVR is a percentage of a positive minimum: at most 1e6 % (a 10^4-fold variation).
    k.paper = f["paper"].in_range(1, 1e-6, kMaxRvr, "%");
  }
}

}  // namespace

SweepCheckSpec parse_sweep_check(const Field& f, const SweepSpec& s, const Units& u) {
  f.keys(sweep_check_block());
  SweepCheckSpec k;
  k.src_file = f.src().file;
  k.src_line = f.line();
  k.src_field = f.path();
  k.name = file_name(f["name"], "the check in reports and JUnit", ".");
  k.kind = sweep_check_kind(f["kind"]);
  k.claim = f["claim"].str();
  k.why = f["why"].str();
  if (k.why.size() < 8) f["why"].fail("justify the tolerance in a sentence");
  k.model = model_kind(f["model"]);
  k.quantity = read_quantity(f["quantity"], s);
  k.over_profile = k.quantity.profile.has_value();
  check_profile_use(f, k);
  // Over a profile the only axis is the design value.
  const std::size_t n_axes = k.over_profile ? 1 : s.axes.size();
  parse_kind_keys(f, s, u, n_axes, k);
  parse_check_band(f, k);
  bound_band(f, k, swept_span(s, n_axes));
  return k;
}

}  // namespace stiffx::crossval::schema
