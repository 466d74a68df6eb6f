#pragma once
/// \file
/// Stage "sweep" (docs/architecture.md, "Sweeps"): every point of a case's sweep through the
/// same stages as a single run (place_pose, compute_analytic_model, compute_paper_method_model,
/// compute_beam_model, compute_solid_model), spread over worker threads, each with its own
/// solver workspace (symbolic analysis kept across its poses). A point the mechanism cannot take,
/// or where a model is singular, is recorded with its reason and the sweep goes on.
#include <functional>

#include "crossval/results.hpp"
#include "crossval/sweep_results.hpp"
#include "fem/platform_stiffness.hpp"

namespace stiffx::crossval {

class SuperElementCache;

/// What a sweep runs.
struct SweepOptions {
  /// By ModelKind: the analytic models and the beam by default; the solid where asked (one
  /// mesh per point), and the condensed solid (superelements condensed once per sweep, cached);
  /// never the printed matrix (it holds at the pose it is printed for).
  std::array<bool, kModelKindCount> models{true, true, false, true, false, false};
  MeshLevel mesh_level = MeshLevel::standard;
  /// Worker threads (0: hardware concurrency). Results do not depend on it, bit for bit
  /// (tests/crossval/sweep_test.cpp).
  int n_threads = 0;
  int shard = 0, n_shards = 1;  ///< evaluate the points with index % n_shards == shard
  /// Keep one solver workspace per worker across poses (false: a fresh one per pose, the
  /// benchmark's reference).
  bool reuse_workspace = true;
  /// The beam model's unit-twist self-check (a second factorization per point, ~15% of a beam
  /// point). Off by default in sweeps: K and C come from the unit-wrench path either way.
  bool twist_path_check = false;
  /// The condensed segments of the solid_condensed model: a cache the caller keeps across
  /// sweeps (of one case or several: entries are keyed by everything they depend on), or null
  /// for one cache per run_sweep call (each link meshed and condensed once per sweep).
  SuperElementCache* condensed_cache = nullptr;
  /// Refuse the solid model at a point whose estimated memory (estimate_solid_resources)
  /// exceeds this many bytes, before gmsh runs, as RunOptions::max_solid_memory_bytes (0: no
  /// ceiling; `stiffx sweep --max-memory`, which also checks every point up front).
  double max_solid_memory_bytes = 0;
  /// Called after each finished point with (points done, points of this shard); from a worker
  /// thread, serialized. May be empty. The library never prints.
  std::function<void(int, int)> progress;
};

/// A worker's solver workspaces, kept from pose to pose (one per FE model topology: CHOLMOD's
/// symbolic analysis is reused while the pattern is unchanged), and the cache of condensed
/// segments the workers share. One per thread.
struct SweepWorkspaces {
  fem::PlatformStiffnessData beam, condensed;
  SuperElementCache* cache = nullptr;  ///< needed for solid_condensed only
};

/// The run options of a sweep's stages (models and mesh level from `o`; no attribution, no
/// convergence study, no kept solid model).
RunOptions sweep_run_options(const SweepOptions& o);

/// One pose through a sweep point's stages (place_pose, then each model of o.models that
/// run_sweep evaluates, with the workspaces of `ws` as o.reuse_workspace says): the point's
/// pose, load and per-model K, C and status; a pose the mechanism cannot take, or a singular
/// model, is recorded with its reason. `ro` is sweep_run_options(o). The per-pose path of
/// run_sweep and of the Python module's `Case.stiffness` (python/). No singularity condition.
SweepPoint evaluate_sweep_pose(const Case& c, const PoseSpec& pose, int index,
                               const SweepOptions& o, const RunOptions& ro, SweepWorkspaces& ws);

/// Evaluates the points of sweep `s` of case `c` (this shard's), and, when the run holds every
/// point, its checks.
SweepRun run_sweep(const Case& c, const SweepSpec& s, const SweepOptions& opt);

/// Evaluates the sweep-level checks of a complete run into r.checks. A `less_than_other` check
/// reads the other case's sweep from `others` (matched by case file and sweep name); without it
/// the check is not evaluated (and fails), with the reason.
void evaluate_sweep_checks(SweepRun& r, const std::vector<const SweepRun*>& others = {});

/// Joins parts of one sweep (read by read_sweep_part, crossval/sweep_part.hpp: same case and
/// sweep, shard count, models and mesh level; each shard once, each point in exactly one part)
/// into the complete run, points in index order, and evaluates its checks (a less_than_other
/// check reads the other sweep from `others`, as evaluate_sweep_checks).
/// \throws InputError for parts that do not fit together, naming them.
SweepRun merge_sweeps(std::vector<SweepRun> parts, const std::vector<const SweepRun*>& others = {});

}  // namespace stiffx::crossval
