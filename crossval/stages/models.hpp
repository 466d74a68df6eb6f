#pragma once
/// \file
/// Stages "build" and "solve" of a case run, one per model (docs/architecture.md, "Data flow").
/// Each builds its model from the placed mechanism through its adapter (analytic_builder,
/// beam_builder, solid_builder), solves it and fills the pose's ModelResult.
#include "crossval/results.hpp"

namespace stiffx::fem {
struct PlatformStiffnessData;
}

namespace stiffx::crossval {

class SuperElementCache;

/// The analytic screw-theory model at the pose: fills pose.model(analytic) and pose.analytic.
/// \throws SingularStiffness for a mechanism, InputError / SolverError from the limb systems.
void compute_analytic_model(const Case& c, const RunOptions& opt, PoseRun& pose);

/// The beam FE model at the pose: fills pose.model(beam), pose.beam_model and pose.beam.
/// \throws SingularStiffness naming the joints for a mechanism.
void compute_beam_model(const Case& c, const RunOptions& opt, PoseRun& pose);

/// As above with a caller-owned solver workspace, kept from pose to pose (a sweep): CHOLMOD's
/// symbolic analysis is reused while the sparsity pattern is unchanged, and only the numeric
/// factorization is redone (docs/architecture.md, "Factor once, solve many"). The results are
/// those of a fresh workspace (tests/crossval/sweep_test.cpp). `twist_path` false skips the
/// unit-twist self-check (a second factorization; K comes from the unit-wrench path either way,
/// so K and C are unchanged); the other self-checks still apply.
void compute_beam_model(const Case& c, const RunOptions& opt, PoseRun& pose,
                        fem::PlatformStiffnessData& workspace, bool twist_path = true);

/// A workspace for the overload above in a sweep of small models: its factorizations leave
/// OpenBLAS on one thread instead of switching it twice per pose
/// (fem::CholmodSolver::Options::leave_blas_single_threaded); fem::restore_blas_threads() after.
fem::PlatformStiffnessData sweep_workspace();

/// The solid FE model at the pose: fills pose.model(solid), pose.solid_model and pose.solid.
/// A failure to mesh or solve (stiffx::Error) leaves the model unavailable with the reason in
/// its status; the run goes on.
void compute_solid_model(const Case& c, const RunOptions& opt, PoseRun& pose);

/// The condensed solid model at the pose (crossval/condensed_builder.hpp), with a cache of its
/// own and every segment condensed at its own length (length_step 0: at a single pose there is
/// nothing to share, so the model is exact and equals the solid model to round-off): fills
/// pose.model(solid_condensed). A failure to mesh or solve (stiffx::Error) leaves the model
/// unavailable with the reason in its status; the run goes on.
void compute_solid_condensed_model(const Case& c, const RunOptions& opt, PoseRun& pose);

/// As above with a caller-owned cache of condensed segments (shared by the poses and threads of
/// a sweep: each segment is meshed and condensed once) and solver workspace (one per thread),
/// variable-length segments on the reference-length grid of `length_step` (CondensedOptions;
/// 0: exact). `twist_path` as compute_beam_model.
void compute_solid_condensed_model(const Case& c, const RunOptions& opt, PoseRun& pose,
                                   SuperElementCache& cache, fem::PlatformStiffnessData& workspace,
                                   bool twist_path = true, double length_step = 1.0);

/// The paper's own method at the pose, where the case names one: fills
/// pose.model(paper_method); otherwise leaves it unavailable ("the case names no paper method").
void compute_paper_method_model(const Case& c, const RunOptions& opt, PoseRun& pose);

/// The paper's printed stiffness matrix at the pose it is printed for (Case::paper_matrix):
/// fills pose.model(paper_matrix) with it and its inverse, and pose.paper_matrix with its
/// spectrum and print-rounding band; otherwise leaves the model unavailable with the reason.
/// \throws SolverError for a singular printed matrix.
void compute_paper_matrix_model(const Case& c, const RunOptions& opt, PoseRun& pose);

/// Applies the bounds of SelfChecks to m.self_checks; a model that fails one becomes
/// unavailable with the reason in its status (its K and C stay for the report).
void apply_self_checks(ModelResult& m);

/// Symmetric inverse of an SPD 6×6 by LDLᵀ.
Mat6 inverse_spd(const Mat6& K);

/// Wall-clock seconds since an arbitrary epoch (steady clock).
double wall_seconds();

}  // namespace stiffx::crossval
