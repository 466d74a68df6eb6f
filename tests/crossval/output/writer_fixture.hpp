#pragma once
/// \file
/// The run the writer tests write: the non-redundant Zhang 2018 2RPU-SPR with a second pose
/// (α = 20°, β = −10°) and a check at it, analytic and beam models only, so the suite stays fast.
#include <string>

#include "core/errors.hpp"
#include "crossval/case.hpp"
#include "crossval/run.hpp"
#include "tests/crossval/test_files.hpp"

namespace stiffx::test {

/// How often `what` occurs in `text`.
inline int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

/// The 2RPU-SPR case with a second pose and a check at that pose.
inline const crossval::Case& two_pose_case() {
  static const crossval::Case c = [] {
    std::string y =
        read_file(std::string(STIFFX_SOURCE_DIR) + "/cases/zhang2018_2rpu_spr_home.yaml");
    const std::string home = "  - {name: home, alpha: 0, beta: 0, z: 853}\n";
    const auto at = y.find(home);
    if (at == std::string::npos) throw Error("test fixture: home pose line not found");
    y.insert(at + home.size(), "  - {name: tilted, alpha: 20, beta: -10, z: 853}\n");
    y += "  - name: tilted_beam_K33_equals_analytic\n"
         "    model: beam\n"
         "    quantity: \"K[3,3]\"\n"
         "    reference: {model: analytic}\n"
         "    pose: tilted\n"
         "    tolerance: 1.0e-8\n"
         "    why: \"shear-free axial rows: the two models agree to solver round-off\"\n";
    return crossval::load_case_from_string(y, "two_pose.yaml");
  }();
  return c;
}

inline const crossval::CaseRun& two_pose_run() {
  static const crossval::CaseRun r = [] {
    crossval::RunOptions o;
    o.models = {true, true, false};
    return crossval::run_case(two_pose_case(), o);
  }();
  return r;
}

}  // namespace stiffx::test
