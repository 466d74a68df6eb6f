#pragma once
/// \file
/// The tables and paragraphs of a case report, built once as Table / text and rendered by the
/// Markdown and HTML writers alike. Every function reads one pose of a run (SI, base frame,
/// about the reference point, dofs [x y z θx θy θz]).
#include <string>
#include <vector>

#include "crossval/output/table.hpp"
#include "crossval/results.hpp"

namespace stiffx::crossval {

/// Explains the "~0" cells of deviation_table.
extern const char* const kDeviationNote;

/// A 6×6 matrix with dof headers, 4 significant digits.
Table matrix_table(const Mat6& M);

/// Entry-wise deviation of M from Ref, relative to the entry. An off-diagonal entry below 1e-4
/// of the natural scale √(Ref_ii Ref_jj) in both matrices (|Ref_ij| ≤ that scale for an SPD
/// matrix) is a coupling that vanishes up to mesh asymmetry or round-off: shown as "~0", with
/// the larger of the two relative to that scale in parentheses when above 1e-9.
Table deviation_table(const Mat6& M, const Mat6& Ref);

/// The paper-style table: each paper value against every stiffx model. With `as_inv_c`, only the
/// paper's K[i,i] rows, evaluated by stiffx as 1/C[i,i] (what a single-load FE test measures).
Table paper_table(const Case& c, const PoseRun& pose, bool as_inv_c = false);

/// True when the case has a paper FEA value of a diagonal K entry (the 1/C_ii table applies).
bool has_paper_diagonal(const Case& c);

/// Deflection C·w of every available model under the pose's load [m, rad].
Table deflection_table(const PoseRun& pose);

/// K_ii, 1/C_ii and their ratio per dof and model.
Table kii_table(const PoseRun& pose);

/// Eigenvalues of the translational and rotational 3×3 blocks of K and KSI per model.
Table eigen_table(const PoseRun& pose);

/// The eigenscrews of one model's K (K t = λ Δ t).
Table eigenscrew_table(const PoseRun& pose, ModelKind model);

/// The attribution study: per source and dof, K_ii with the source on and off, and its share of
/// the FE−analytic gap.
Table attribution_table(const Case& c, const PoseRun& pose);

/// Solid mesh convergence: one row per level.
Table convergence_table(const PoseRun& pose);

/// Richardson extrapolation and GCI per dof.
Table gci_table(const PoseRun& pose);

/// The checks of the pose with value, reference, deviation, tolerance and justification.
Table checks_table(const PoseRun& pose);

/// Every model's status, size, time and discretisation.
Table models_table(const PoseRun& pose);

/// The run-time self-checks of every model that was built, against their bounds.
Table self_checks_table(const PoseRun& pose);

/// The what-if variants against the paper: per paper value (K_ii rows), every model of the case
/// and of each variant with its deviation from the paper's analytic and FEA values.
Table variants_table(const CaseRun& run);

/// The printed matrix's eigenvalues and leading minors (PoseRun::paper_matrix).
Table paper_matrix_spectrum_table(const PoseRun& pose);

/// The paper's deflection rows from every source at the pose: the printed matrix inverted with
/// its print-rounding band (5 %–95 %), the paper's method, the exact model, beam and solid FE.
Table paper_matrix_sources_table(const Case& c, const PoseRun& pose);

/// One sentence stating the pose coordinates and the reference point.
std::string pose_text(const PoseRun& pose);

/// One line per limb: joint chain, leg length, wrenches it transmits.
std::vector<std::string> limb_lines(const PoseRun& pose);

/// One sentence stating the applied wrench.
std::string load_text(const PoseRun& pose);

/// How the attribution study is made.
std::string attribution_intro();

/// How the convergence study is made.
std::string convergence_intro(const PoseRun& pose);

}  // namespace stiffx::crossval
