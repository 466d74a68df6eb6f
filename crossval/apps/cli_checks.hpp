#pragma once
/// \file
/// The command line's checks before any computation (docs/architecture.md, "Input validation"),
/// shared by every subcommand (`run`, `check`, `export`, `sweep` and the main job), so
/// that one option is refused the same way wherever it appears: model lists, --max-memory,
/// --modes, the output directory and the output folders in it, and the cases' `compare:` blocks.
/// Each function returns the reason an input cannot be used (nullopt when it can); the caller
/// prints "error: <option>: <reason>" and exits 2.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "crossval/case.hpp"
#include "crossval/model_kind.hpp"
#include "crossval/schema/limits.hpp"

namespace stiffx::crossval {

/// The most natural modes `--modes` may ask of each FE model: the case file's bound
/// (crossval/schema/limits.hpp, with its reason).
using schema::kMaxModes;

/// "at most kMaxModes natural modes, found n (why)".
std::string modes_bound_message(int n);

/// Models a subcommand can run, by ModelKind.
using ModelSet = std::array<bool, kModelKindCount>;

/// Every model: what `stiffx run` and `check` accept.
ModelSet all_models();

/// Parses a comma-separated model list into `models`: at least one model, each once, each known
/// and in `allowed` (its name in `what` for the message, e.g. "a sweep").
std::optional<std::string> parse_model_list(const std::string& list, const ModelSet& allowed,
                                            const std::string& what, ModelSet& models);

/// The memory ceiling [bytes] of `--max-memory GB` (0: 80 % of the physical memory, the rest for
/// the OS, gmsh's own peak and the other models' data), or why `gb` is not one.
std::optional<std::string> max_memory_bytes(double gb, double& bytes);

/// The machine's physical memory [bytes] (0 when unknown).
double physical_memory_bytes();

/// Checks `dir` as an output directory (an existing writable directory, or one that can be
/// created) and removes what interrupted stiffx runs left in it (OutputDir's marked leftovers
/// only), printing a note for each. Empty `dir`: nothing to check.
std::optional<std::string> prepare_out_dir(const std::string& dir);

/// `path` as an output file (`--junit`): not a folder, in an existing writable folder.
std::optional<std::string> check_output_file(const std::string& path);

/// Each of `names` as an output folder in `dir` (output_folder_conflict), and no name twice.
std::optional<std::string> check_output_folders(const std::string& dir,
                                                const std::vector<std::string>& names);

/// A case's `compare:` blocks: the other case file exists (a regular file) and is not the case
/// itself (the comparison would be of a run with itself).
std::optional<std::string> check_comparisons(const Case& c);

/// What `stiffx run`/`check` and the main job check of their case files before any model runs:
/// the output folders (two cases of one `name:`, a file or a foreign folder in the way), the
/// `compare:` blocks. Files that do not load are reported when
/// they run.
std::optional<std::string> check_case_files(const std::vector<std::string>& files,
                                            const std::string& out_dir);

}  // namespace stiffx::crossval
