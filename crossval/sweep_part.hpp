#pragma once
/// \file
/// A sweep read back from its sweep.json (a shard's part, or a whole sweep), and the identity
/// that a part carries so that `stiffx sweep --merge` joins only parts of one run
/// (docs/outputs.md, "Sweeps"; docs/architecture.md, "Sweeps"). Data layer: the writer
/// (output/sweep_json) writes what the functions here compute, and the reader here checks it.
///
/// A part's identity: the stiffx version and commit that wrote it, the case file and its
/// `--define` texts, a digest of the resolved case and one of the resolved sweep, the models, the
/// mesh level, the shard and shard count, the total point count, every point's index, and a
/// checksum of the values. Parts that differ in any of these are refused, naming the two parts and
/// the field; so is a part whose case or sweep no longer resolves to the digests it records.
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "crossval/case.hpp"
#include "crossval/sweep_digest.hpp"
#include "crossval/sweep_results.hpp"

namespace stiffx::crossval {

/// Name of the sweep.json format (`format`). stiffx-sweep-2 added the identity fields;
/// stiffx-sweep-3 writes K and C as 6 rows of 6 numbers, as results.json does (they were 36
/// numbers, row-major). A part of an older format is refused (rerun its shard).
inline constexpr const char* kSweepFormat = "stiffx-sweep-3";

/// Largest sweep.json read [bytes]. A point costs about 3.5 kB per model in sweep.json (K, C and
/// 31 index columns at 17 digits; measured 3,476 bytes per point of the analytic model, Zhang
/// case), so 256 MiB holds about 75,000 points of one model or 15,000 of five: an 8-shard part
/// of the largest map the schema allows (250,000 points, docs/case-format.md "Limits") with two
/// models. nlohmann::json needs about 10 bytes of memory per byte of text, so the cap also bounds
/// a merge's memory (~2.5 GB for the part being parsed); a larger map needs more shards.
constexpr std::size_t kMaxSweepPartBytes = std::size_t{256} << 20;

/// The identity fields of a sweep.json, read without the case (to group parts and compare
/// them before loading it). Every integer is checked: 0 <= shard < n_shards, n_shards >= 1,
/// n_points_total <= the schema's points per sweep, all within int (no wrap-around).
struct SweepIdentity {
  std::string file;  ///< the sweep.json read
  std::string format, stiffx_version, stiffx_commit;
  std::string case_name, case_file, sweep;
  std::vector<std::string> defined_sweeps;  ///< `--define` texts (empty: none)
  std::string case_digest, sweep_digest, values_checksum;
  std::vector<std::string> models;  ///< as written, in ModelKind order
  std::string mesh_level;
  int shard = 0, n_shards = 1;
  std::size_t n_points_total = 0;
};

/// The text of a sweep.json or part folder's sweep.json, read as case files are
/// (read_input_text: a regular file only, non-blocking open, at most kMaxSweepPartBytes).
std::string read_sweep_part_text(const std::string& path);

/// The identity of the sweep.json text `text` read from `file`.
/// \throws InputError (file, field) for a malformed file, a missing field or a bad integer.
SweepIdentity read_sweep_identity(const std::string& text, const std::string& file);

/// Refuses two parts that are not of one sweep run: the first identity field (other than shard,
/// values_checksum and file) in which `b` differs from `a`.
/// \throws InputError naming both files, the field and both values.
void check_same_run(const SweepIdentity& a, const SweepIdentity& b);

/// Reads a part (or whole sweep) of case `c` back into a SweepRun (SweepRun::source = file):
/// its identity must be this stiffx's and match `c` as loaded now (case and sweep digests, point
/// count); every point index is in range, belongs to the part's shard and appears once; every
/// available model's K and C are inverse to round-off; the values match values_checksum.
/// \throws InputError naming the file, the field and what differs.
SweepRun read_sweep_part(const std::string& text, const Case& c, const std::string& file);

/// Joins parts read by read_sweep_part (of one case and sweep, as loaded once) into the complete
/// run, points in index order, without its checks: same shard count, models and mesh level; each
/// shard once; each point of the sweep in exactly one part.
/// \throws InputError naming the parts and the shard or point.
SweepRun join_sweep_parts(std::vector<SweepRun> parts);

/// The largest scaled residual max |D (K C − I) D⁻¹|, D = diag(1/√K_ii), of one model's K and C,
/// and the round-off bound it is held to (see the definition); +inf when K has a non-positive or
/// non-finite diagonal.
struct InverseResidual {
  double residual = 0;
  double bound = 0;
};
InverseResidual inverse_residual(const Mat6& K, const Mat6& C);

}  // namespace stiffx::crossval
