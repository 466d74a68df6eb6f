#include "crossval/stages/checks.hpp"

#include <cmath>
#include <optional>

#include "core/errors.hpp"

namespace stiffx::crossval {
namespace {

double reference_of(const Case& c, const CheckSpec& ch, const PoseRun& pose) {
  if (ch.ref_model) {
    const ModelResult& rm = pose.model(*ch.ref_model);
    if (!rm.available())
      throw Error(std::string("reference model '") + to_string(*ch.ref_model) +
                  "' is not available: " + rm.status.text());
    return evaluate(ch.q, pose, *ch.ref_model);
  }
  if (ch.ref_paper_index >= 0) {
    const PaperValue& pv = c.paper.at(static_cast<std::size_t>(ch.ref_paper_index));
    return ch.ref_paper_column == PaperColumn::fea ? *pv.fea : *pv.analytic;
  }
  return *ch.ref_value;
}

// The first model the check needs (its own, its reference model) that the run did not request.
std::optional<ModelKind> unrequested_model(const CheckSpec& ch, const PoseRun& pose) {
  const auto not_requested = [&](ModelKind m) {
    return pose.model(m).status.state() == ModelStatus::State::not_requested;
  };
  if (not_requested(ch.model)) return ch.model;
  if (ch.ref_model && not_requested(*ch.ref_model)) return *ch.ref_model;
  return std::nullopt;
}

}  // namespace

bool check_passes(const CheckSpec& c, double value, double reference) {
  if (!c.expected_deviation) return relative_deviation(value, reference) <= c.tolerance;
  const double d =
      std::abs(reference) < 1e-300 ? value - reference : (value - reference) / std::abs(reference);
  return d >= c.deviation_low && d <= c.deviation_high;
}

void evaluate_checks(const Case& c, PoseRun& pose) {
  for (const auto& ch : c.checks) {
    if (ch.pose != pose.index) continue;
    CheckResult r;
    r.spec = &ch;
    if (const auto m = unrequested_model(ch, pose)) {
      r.skipped = true;
      r.message = std::string("model '") + to_string(*m) + "' not requested";
      pose.checks.push_back(r);
      continue;
    }
    try {
      const ModelResult& m = pose.model(ch.model);
      if (!m.available())
        throw Error(std::string("model '") + to_string(ch.model) +
                    "' is not available: " + m.status.text());
      r.value = evaluate(ch.q, pose, ch.model);
      r.reference = reference_of(c, ch, pose);
      r.deviation = relative_deviation(r.value, r.reference);
      r.signed_deviation = std::abs(r.reference) < 1e-300
                               ? r.value - r.reference
                               : (r.value - r.reference) / std::abs(r.reference);
      r.passed = check_passes(ch, r.value, r.reference);
      r.evaluated = true;
    } catch (const Error& e) {
      r.message = e.what();
    }
    pose.checks.push_back(r);
  }
}

}  // namespace stiffx::crossval
