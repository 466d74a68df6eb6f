#include "crossval/output/case_report.hpp"

#include "crossval/output/format.hpp"
#include "crossval/output/loaded_report.hpp"
#include "crossval/output/modal_report.hpp"
#include "crossval/output/report_tables.hpp"
#include "crossval/output/svg_plots.hpp"

namespace stiffx::crossval {
namespace {

const char* kUnitsText =
    "Units: SI. K maps a small platform twist (v; ω) [m, rad] at the reference point to the "
    "wrench (f; m) [N, N·m] that holds it; base frame; order [x y z θx θy θz]. C = K⁻¹.";

// K and C of every available model and their entry-wise deviations from the analytic model (and
// the solid's from the beam's), at heading level `h`.
void model_matrices(Document& d, const PoseRun& pose, int h) {
  const ModelResult& an = pose.model(ModelKind::analytic);
  const ModelResult& beam = pose.model(ModelKind::beam);
  for (ModelKind m : kModelKinds) {
    const ModelResult& mr = pose.model(m);
    if (!mr.available()) continue;
    const std::string name = to_string(m);
    d.heading(h, name + " model");
    d.paragraph("K (base frame, about the reference point):");
    d.table(matrix_table(mr.K));
    d.paragraph("C = K⁻¹:");
    d.table(matrix_table(mr.C));
    // Entry-wise deviations of this model's K and C from another model's.
    auto deviations = [&](const ModelResult& ref, const std::string& ref_name, const char* note) {
      d.paragraph("Entry-wise deviation of the " + name + " K from the " + ref_name + " K" + note +
                  ":");
      d.table(deviation_table(mr.K, ref.K));
      d.paragraph("Entry-wise deviation of the " + name + " C from the " + ref_name + " C:");
      d.table(deviation_table(mr.C, ref.C));
    };
    if (m != ModelKind::analytic && an.available()) deviations(an, "analytic", kDeviationNote);
    if (m == ModelKind::solid && beam.available()) deviations(beam, "beam", "");
  }
}

void self_checks(Document& d, const PoseRun& pose) {
  d.paragraph(
      "Self-checks of each model's result (a model that fails a bound is marked unavailable): "
      "the unit-twist path (Schur complement) against K = C⁻¹ of the unit-wrench path, the "
      "asymmetry of the raw result, max |K C − I|, and the FE solve's normwise backward error.");
  d.table(self_checks_table(pose));
}

void kii_section(Document& d, const PoseRun& pose, int h) {
  d.heading(h, "K_ii against 1/C_ii");
  d.paragraph(
      "K_ii is the paper convention (diagonal of K); 1/C_ii is what a single-load FE test "
      "measures (the other dofs free). They differ where translations and rotations couple.");
  d.svg(kii_svg(pose));
  d.table(kii_table(pose));
}

void deflection_section(Document& d, const PoseRun& pose, int h) {
  if (pose.load.isZero()) return;
  d.heading(h, "Deflection under the case load");
  d.paragraph(load_text(pose));
  d.table(deflection_table(pose));
}

void eigen_section(Document& d, const PoseRun& pose, int h) {
  d.heading(h, "Eigen-stiffnesses");
  d.paragraph(
      "Eigenvalues of the translational and rotational 3×3 blocks of K, and KSI = √(λmin/λmax) "
      "per block.");
  d.table(eigen_table(pose));
  for (ModelKind m : kModelKinds)
    if (pose.model(m).available()) {
      d.paragraph(std::string("Eigenscrews of the ") + to_string(m) +
                  " K (K t = λ Δ t, Δ = [0 I; I 0]; Zhang 2018 eqs 28–31):");
      d.table(eigenscrew_table(pose, m));
      break;
    }
}

void convergence_section(Document& d, const PoseRun& pose, int h) {
  d.heading(h, "Solid mesh convergence");
  const ModelResult& solid = pose.model(ModelKind::solid);
  if (!solid.available()) {
    d.paragraph(solid.status.text() + ".");
  } else if (pose.convergence.levels.empty()) {
    d.paragraph("No study: " + pose.convergence.note + ".");
  } else {
    d.paragraph(convergence_intro(pose));
    d.svg(convergence_svg(pose.convergence));
    d.table(convergence_table(pose));
    d.table(gci_table(pose));
  }
}

void attribution_section(const Case& c, Document& d, const PoseRun& pose, int h) {
  d.heading(h, "Attribution of the analytic-vs-FE gap");
  d.paragraph(attribution_intro());
  d.table(attribution_table(c, pose));
}

// The matrix the paper prints, taken as given: is it a stiffness at all (definite), what does
// it say under the load, and how much of that survives the rounding of its print?
void paper_matrix_section(const Case& c, Document& d, const PoseRun& pose, int h,
                          const std::string& load_name) {
  if (!pose.paper_matrix.present || !c.paper_matrix) return;
  const PaperMatrixSpec& spec = *c.paper_matrix;
  const PaperMatrixAnalysis& a = pose.paper_matrix;
  d.heading(h, "The paper's printed stiffness matrix (" + spec.where + ")" + load_name);
  std::string text =
      "Model 'paper_matrix' is the matrix as printed" +
      (spec.note.empty() ? std::string() : " (" + spec.note + ")") +
      ", base frame, about the reference point; stiffx adds no mechanics to it. It is " +
      (a.positive_definite ? std::string("positive definite.")
                           : std::string("not positive definite: a stiffness matrix must be.")) +
      " Each entry was rounded to " + fmt(spec.resolution) +
      " (SI): the band draws every entry K_ij = K_ji uniformly within ±½ of that, " +
      std::to_string(a.samples) +
      " times (fixed seed), and gives the 5 % and 95 % points of each deflection; " +
      fmt(100 * a.share_indefinite, 3) + " % of the draws are not positive definite.";
  d.paragraph(text);
  d.table(paper_matrix_spectrum_table(pose));
  d.paragraph(load_text(pose));
  d.table(paper_matrix_sources_table(c, pose));
}

void checks_section(Document& d, const PoseRun& pose, int h) {
  d.heading(h, "Checks");
  if (pose.checks.empty())
    d.paragraph("No check of the case belongs to this pose.");
  else
    d.table(checks_table(pose));
}

void first_pose(const Case& c, Document& d, const PoseRun& pose) {
  d.paragraph(pose_text(pose));
  d.list(limb_lines(pose));
  d.heading(2, "The mechanism at the pose");
  d.svg(mechanism_svg(pose));
  d.heading(2, "Models");
  d.table(models_table(pose));
  self_checks(d, pose);
  if (!c.paper.empty()) {
    d.heading(2, "Paper-style table");
    d.paragraph(
        "Three questions, one table: does stiffx reproduce the paper's method (its own "
        "equations, as stiffx implements them, against the printed analytic values)? How far "
        "is the paper's method from FEA (against the paper's FEA column, and against stiffx's FE "
        "models in the K and C sections below)? How far is the paper's FEA from stiffx's FE "
        "(stiffx beam and solid against the FEA column)? 'stiffx analytic (exact)' is stiffx's "
        "own exact screw model of the same case, which equals the beam FE less shear by "
        "construction.");
    d.table(paper_table(c, pose));
    if (has_paper_diagonal(c)) {
      d.paragraph(
          "The paper's K_ii rows again, with stiffx evaluating 1/C_ii (the stiffness a "
          "single-load FE test measures, other dofs free) instead of K_ii:");
      d.table(paper_table(c, pose, true));
    }
  }
  paper_matrix_section(c, d, pose, 2, "");
  kii_section(d, pose, 2);
  deflection_section(d, pose, 2);
  model_matrices(d, pose, 2);
  eigen_section(d, pose, 2);
  modal_section(d, pose, 2);
  loaded_section(d, pose, 2);
  convergence_section(d, pose, 2);
  attribution_section(c, d, pose, 2);
  checks_section(d, pose, 2);
}

// A further pose: its own section with the per-pose parts (the paper values and the solid
// studies belong to the first pose).
void further_pose(const Case& c, Document& d, const PoseRun& pose) {
  d.heading(2, "Pose '" + pose.placement.pose_name + "'");
  d.paragraph(pose_text(pose));
  d.list(limb_lines(pose));
  d.svg(mechanism_svg(pose));
  d.heading(3, "Models");
  d.table(models_table(pose));
  self_checks(d, pose);
  kii_section(d, pose, 3);
  deflection_section(d, pose, 3);
  model_matrices(d, pose, 3);
  eigen_section(d, pose, 3);
  loaded_section(d, pose, 3);
  if (!pose.attribution.empty()) attribution_section(c, d, pose, 3);
  checks_section(d, pose, 3);
}

}  // namespace

Document case_report(const CaseRun& run) {
  const Case& c = *run.c;
  Document d;
  d.title = c.title.empty() ? c.name : c.title;
  if (!c.citation.empty()) d.paragraph("Source: " + c.citation);
  if (!c.description.empty()) d.preformatted(c.description);
  d.paragraph(kUnitsText);
  if (run.poses.size() > 1) {
    std::string names;
    for (const auto& p : run.poses) names += (names.empty() ? "" : ", ") + p.placement.pose_name;
    d.paragraph(std::to_string(run.poses.size()) + " poses: " + names +
                ". The first is reported in full; each further pose has a section of its own "
                "(the paper values and the solid mesh studies belong to the first pose).");
  }
  first_pose(c, d, run.first());
  for (std::size_t p = 1; p < run.poses.size(); ++p) further_pose(c, d, run.poses[p]);
  if (!run.variants.empty()) {
    d.heading(2, "What-if variants");
    d.paragraph(
        "Each variant is the case with a named change of its joints, sections or loads (declared "
        "in the case file), solved by the same models at the first pose. The table says which "
        "printed value a reading reproduces and by how much.");
    std::vector<std::string> items;
    for (const auto& v : run.variants) items.push_back(v.spec->name + ": " + v.spec->description);
    d.list(items);
    if (!c.paper.empty()) d.table(variants_table(run));
    for (const auto& v : run.variants) {
      d.heading(3, "Variant '" + v.spec->name + "'");
      d.table(models_table(v.run->first()));
      d.table(kii_table(v.run->first()));
      paper_matrix_section(*v.run->c, d, v.run->first(), 4, " under the variant's load");
      checks_section(d, v.run->first(), 4);
    }
  }
  if (!c.notes.empty()) {
    d.heading(2, "Interpretations stated by the case");
    d.list(c.notes);
  }
  return d;
}

}  // namespace stiffx::crossval
