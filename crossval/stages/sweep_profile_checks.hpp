#pragma once
/// \file
/// Sweep checks over a profile (docs/case-format.md, "Sweep checks"): a check whose quantity is a
/// path average per design value (path_asi, path_csi, path_tlsi, path_tasi, path_ksi) of a
/// design × trajectory sweep runs along the design axis — Gu 2020 Figs 11–13 and the RVRs of
/// its §6: monotonic, extreme_at, less_than_other (one case's profile against another case's),
/// rvr (eq 43) and turning_point.
#include <string>
#include <vector>

#include "crossval/sweep_results.hpp"

namespace stiffx::crossval {

/// True when paths a and b name the same file (compared canonical; as written when either does
/// not resolve): how a less_than_other check finds the other case's sweep.
bool same_file(const std::string& a, const std::string& b);

/// Evaluates the profile check out.spec (SweepCheckSpec::over_profile) of the complete run r
/// into out; a less_than_other check reads the other case's sweep from `others`.
void evaluate_profile_check(const SweepRun& r, SweepCheckResult& out,
                            const std::vector<const SweepRun*>& others);

}  // namespace stiffx::crossval
