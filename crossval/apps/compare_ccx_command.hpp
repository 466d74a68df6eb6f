#pragma once
/// \file
/// `stiffx compare-ccx DIR [--run] [--tolerance T]`: compares CalculiX's answer on a deck stiffx
/// exported (DIR holds model.inp and its sidecar model.stiffx.json, from `stiffx export --format
/// inp` or a run's output folder) with stiffx's solid compliance: ccx's C is read from the
/// reference node and its rotation companion printed in model.dat (six unit-wrench steps), and
/// each entry is compared on the natural scale sqrt(C_ii C_jj) (docs/outputs.md, "compare-ccx").
#include <CLI/CLI.hpp>

#include <string>

namespace stiffx::crossval {

/// The default tolerance of compare-ccx: ccx prints 7 significant digits (rounding ≤ 5e-7 of an
/// entry) and both direct solvers are backward stable (difference ≈ cond · 1e-16); the Zhang and
/// Stewart decks agree to 2e-7 (tests/crossval/apps/compare_ccx_test.cpp).
inline constexpr double kCompareCcxTolerance = 1e-6;

/// The command line of `stiffx compare-ccx`.
struct CompareCcxCommand {
  std::string dir;
  bool run = false;
  double tolerance = kCompareCcxTolerance;
};

/// Adds the `compare-ccx` subcommand to `app`, parsing into `cmd`.
CLI::App* add_compare_ccx_subcommand(CLI::App& app, CompareCcxCommand& cmd);

/// Runs the comparison (with `run`, runs `ccx model` in DIR first) and prints the table.
/// \return 0 within the tolerance, 1 outside it or on an error (missing or malformed files,
/// ccx failing), with the reason on stderr.
int run_compare_ccx(const std::string& dir, bool run, double tolerance);

}  // namespace stiffx::crossval
