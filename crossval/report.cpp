#include "crossval/report.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "analytic/indices.hpp"
#include "analytic/screw.hpp"
#include "core/errors.hpp"
#include "crossval/eigenscrew_view.hpp"
#include "crossval/solid_export.hpp"
#include "crossval/vtk_output.hpp"

namespace stiffx::crossval {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const char* kDof[6] = {"x", "y", "z", "θx", "θy", "θz"};
const char* kModels[3] = {"analytic", "beam", "solid"};

json mat_json(const Mat6& M) {
  json a = json::array();
  for (int i = 0; i < 6; ++i) {
    json r = json::array();
    for (int j = 0; j < 6; ++j) r.push_back(M(i, j));
    a.push_back(r);
  }
  return a;
}

std::string esc(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '<')
      o += "&lt;";
    else if (c == '>')
      o += "&gt;";
    else if (c == '&')
      o += "&amp;";
    else if (c == '"')
      o += "&quot;";
    else
      o += c;
  }
  return o;
}

std::string pct(double dev) {
  if (!std::isfinite(dev)) return "—";
  std::ostringstream os;
  os << std::fixed << std::setprecision(2) << 100 * dev << "%";
  return os.str();
}

/// A fraction as a percentage with 3 significant digits (for small GCIs).
std::string sig_pct(double v) {
  if (!std::isfinite(v)) return "—";
  std::ostringstream os;
  os << std::setprecision(3) << 100 * v << "%";
  return os.str();
}

std::string signed_pct(double v, double ref) {
  if (!std::isfinite(v) || !std::isfinite(ref) || std::abs(ref) < 1e-300) return "—";
  std::ostringstream os;
  os << std::showpos << std::fixed << std::setprecision(2) << 100 * (v - ref) / std::abs(ref)
     << "%";
  return os.str();
}

/// A table as plain strings, rendered to Markdown or HTML.
struct Table {
  std::vector<std::string> head;
  std::vector<std::vector<std::string>> rows;
  std::string md() const {
    std::ostringstream os;
    os << "|";
    for (const auto& h : head) os << ' ' << h << " |";
    os << "\n|";
    for (std::size_t i = 0; i < head.size(); ++i) os << (i == 0 ? "---|" : "---:|");
    os << "\n";
    for (const auto& r : rows) {
      os << "|";
      for (const auto& c : r) os << ' ' << c << " |";
      os << "\n";
    }
    return os.str();
  }
  std::string html() const {
    std::ostringstream os;
    os << "<table><thead><tr>";
    for (const auto& h : head) os << "<th>" << esc(h) << "</th>";
    os << "</tr></thead><tbody>\n";
    for (const auto& r : rows) {
      os << "<tr>";
      for (std::size_t i = 0; i < r.size(); ++i) {
        const bool fail = r[i] == "FAIL";
        os << (i == 0 ? "<th>" : (fail ? "<td class=\"fail\">" : "<td>")) << esc(r[i])
           << (i == 0 ? "</th>" : "</td>");
      }
      os << "</tr>\n";
    }
    os << "</tbody></table>\n";
    return os.str();
  }
};

Table matrix_table(const Mat6& M) {
  Table t;
  t.head = {""};
  for (auto d : kDof) t.head.push_back(d);
  for (int i = 0; i < 6; ++i) {
    std::vector<std::string> r{kDof[i]};
    for (int j = 0; j < 6; ++j) r.push_back(fmt(M(i, j)));
    t.rows.push_back(r);
  }
  return t;
}

/// Entry-wise deviation of M from Ref, relative to the entry. An off-diagonal entry below 1e-4
/// of the natural scale √(Ref_ii Ref_jj) in both matrices (|Ref_ij| ≤ that scale for an SPD
/// matrix) is a coupling that vanishes up to mesh asymmetry or round-off: shown as "~0", with
/// the larger of the two relative to that scale in parentheses when above 1e-9.
Table deviation_table(const Mat6& M, const Mat6& Ref) {
  Table t;
  t.head = {""};
  for (auto d : kDof) t.head.push_back(d);
  for (int i = 0; i < 6; ++i) {
    std::vector<std::string> r{kDof[i]};
    for (int j = 0; j < 6; ++j) {
      const double scale = std::sqrt(std::abs(Ref(i, i) * Ref(j, j)));
      const double a = std::abs(M(i, j)) / scale, b = std::abs(Ref(i, j)) / scale;
      if (i != j && a < 1e-4 && b < 1e-4)
        r.push_back(std::max(a, b) < 1e-9 ? "~0" : "~0 (" + fmt(std::max(a, b), 2) + ")");
      else
        r.push_back(signed_pct(M(i, j), Ref(i, j)));
    }
    t.rows.push_back(r);
  }
  return t;
}

const char* kDeviationNote =
    " (~0: an off-diagonal coupling below 1e-4 of √(X_ii X_jj) in both matrices, with the larger "
    "of the two relative to that scale in parentheses)";

std::string unit_of_dof(int i) {
  return i < 3 ? "N/m" : "N·m/rad";
}

/// The paper-style table. With `as_inv_c`, only the paper's K[i,i] rows, evaluated by stiffx as
/// 1/C[i,i] (what a single-load FE test measures) instead of K_ii.
Table paper_table(const CaseRun& run, bool as_inv_c = false) {
  const Case& c = *run.c;
  Table t;
  t.head = {"quantity",
            "stiffx name",
            "unit",
            "paper analytic",
            "paper FEA",
            "stiffx analytic",
            "Δ vs paper analytic",
            "stiffx beam",
            "Δ vs paper FEA",
            "stiffx solid",
            "Δ vs paper FEA",
            "Δ vs paper analytic",
            "solid Δ vs beam",
            "source"};
  for (const auto& pv : c.paper) {
    Quantity q = parse_quantity(pv.quantity);
    std::string name = pv.quantity;
    if (as_inv_c) {
      if (q.kind != Quantity::Kind::K || q.i != q.j) continue;
      q.kind = Quantity::Kind::inv_C;
      name = "1/C[" + std::to_string(q.i + 1) + "," + std::to_string(q.i + 1) + "]";
    }
    auto val = [&](const char* m) {
      const auto& mr = run.models.at(m);
      return mr.available ? evaluate(q, mr, run.load) : NAN;
    };
    const double a = val("analytic"), b = val("beam"), s = val("solid");
    const double pa = pv.analytic ? *pv.analytic : NAN, pf = pv.fea ? *pv.fea : NAN;
    t.rows.push_back({pv.name, name, unit_of(q), fmt(pa), fmt(pf), fmt(a), signed_pct(a, pa),
                      fmt(b), signed_pct(b, pf), fmt(s), signed_pct(s, pf), signed_pct(s, pa),
                      signed_pct(s, b), pv.where + (pv.note.empty() ? "" : " — " + pv.note)});
  }
  return t;
}

bool has_paper_diagonal(const CaseRun& run) {
  for (const auto& pv : run.c->paper) {
    const Quantity q = parse_quantity(pv.quantity);
    if (q.kind == Quantity::Kind::K && q.i == q.j && pv.fea) return true;
  }
  return false;
}

/// Deflection C·w of every available model under the case load (base frame, about the reference
/// point; m and rad).
Table deflection_table(const CaseRun& run) {
  Table t;
  t.head = {"model",     "dx (m)",    "dy (m)",    "dz (m)",
            "dθx (rad)", "dθy (rad)", "dθz (rad)", "|dt| (m)"};
  for (auto m : kModels) {
    const auto& mr = run.models.at(m);
    if (!mr.available) continue;
    const Twist d = mr.C * run.load;
    std::vector<std::string> r{m};
    for (int i = 0; i < 6; ++i) r.push_back(fmt(d[i]));
    r.push_back(fmt(d.head<3>().norm()));
    t.rows.push_back(r);
  }
  return t;
}

Table kii_table(const CaseRun& run) {
  Table t;
  t.head = {"dof", "unit"};
  for (auto m : kModels)
    if (run.models.at(m).available) {
      t.head.push_back(std::string(m) + " K_ii");
      t.head.push_back(std::string(m) + " 1/C_ii");
      t.head.push_back("K_ii/(1/C_ii)");
    }
  for (int i = 0; i < 6; ++i) {
    std::vector<std::string> r{kDof[i], unit_of_dof(i)};
    for (auto m : kModels) {
      const auto& mr = run.models.at(m);
      if (!mr.available) continue;
      r.push_back(fmt(mr.K(i, i)));
      r.push_back(fmt(1 / mr.C(i, i)));
      r.push_back(fmt(mr.K(i, i) * mr.C(i, i), 3));
    }
    t.rows.push_back(r);
  }
  return t;
}

Table eigen_table(const CaseRun& run) {
  Table t;
  t.head = {"index"};
  for (auto m : kModels)
    if (run.models.at(m).available) t.head.push_back(m);
  std::vector<std::vector<std::string>> cols;
  const char* names[] = {"λ_t1 (N/m)",          "λ_t2 (N/m)",      "λ_t3 (N/m)",
                         "λ_r1 (N·m/rad)",      "λ_r2 (N·m/rad)",  "λ_r3 (N·m/rad)",
                         "KSI (translational)", "KSI (rotational)"};
  for (int k = 0; k < 8; ++k) {
    std::vector<std::string> r{names[k]};
    for (auto m : kModels) {
      const auto& mr = run.models.at(m);
      if (!mr.available) continue;
      const Vec3 et = analytic::translational_block_eigenvalues(mr.K);
      const Vec3 er = analytic::rotational_block_eigenvalues(mr.K);
      double v = 0;
      if (k < 3)
        v = et[k];
      else if (k < 6)
        v = er[k - 3];
      else if (k == 6)
        v = std::sqrt(et.minCoeff() / et.maxCoeff());
      else
        v = std::sqrt(er.minCoeff() / er.maxCoeff());
      r.push_back(fmt(v));
    }
    t.rows.push_back(r);
  }
  return t;
}

Table eigenscrew_table(const CaseRun& run, const std::string& model) {
  Table t;
  t.head = {"#", "eigenstiffness λ (N)", "pitch h (m/rad)", "axis n", "point ρ (m)"};
  const auto& mr = run.models.at(model);
  const auto es = eigenscrews(mr.K, run.placement.reference_point);
  for (std::size_t i = 0; i < es.size(); ++i) {
    std::ostringstream n, p;
    n << "[" << fmt(es[i].direction[0], 3) << ", " << fmt(es[i].direction[1], 3) << ", "
      << fmt(es[i].direction[2], 3) << "]";
    p << "[" << fmt(es[i].point[0], 3) << ", " << fmt(es[i].point[1], 3) << ", "
      << fmt(es[i].point[2], 3) << "]";
    t.rows.push_back(
        {std::to_string(i + 1), fmt(es[i].eigenvalue), fmt(es[i].pitch), n.str(), p.str()});
  }
  return t;
}

Table attribution_table(const CaseRun& run) {
  Table t;
  t.head = {"source switched off",
            "in the analytic model",
            "FE model",
            "dof",
            "K_ii (all on)",
            "K_ii (source off)",
            "effect of the source",
            "analytic K_ii",
            "share of the FE−analytic gap"};
  if (!run.models.at("analytic").available) return t;
  const Mat6& Ka = run.models.at("analytic").K;
  const bool analytic_shear =
      run.c->analytic.params.count("shear") && run.c->analytic.params.at("shear") != 0;
  for (const auto& row : run.attribution) {
    if (!row.applicable) {
      t.rows.push_back({row.source, "—", row.model, "—", "—", "—", "—", "—", "n/a: " + row.note});
      continue;
    }
    // A source both models carry cannot explain their gap; only its effect is shown. The
    // analytic model has neither link-end couplings nor a flexible platform.
    const bool in_analytic = row.source == "link shear"         ? analytic_shear
                             : row.source == "joint compliance" ? true
                                                                : false;
    const Mat6& Kon = row.K_on;
    for (int i = 0; i < 6; ++i) {
      const double gap = Kon(i, i) - Ka(i, i);
      const double expl = Kon(i, i) - row.K(i, i);
      std::string share = "— (modelled by both)";
      if (!in_analytic) {
        share = "gap < 1e-9 relative";
        if (std::abs(gap) > 1e-9 * std::abs(Ka(i, i))) share = pct(expl / gap);
      }
      t.rows.push_back({row.source, in_analytic ? "yes" : "no",
                        row.model == "solid" || row.source == "platform flexibility"
                            ? row.model + ": " + row.note
                            : row.model,
                        kDof[i], fmt(Kon(i, i)), fmt(row.K(i, i)),
                        signed_pct(Kon(i, i), row.K(i, i)), fmt(Ka(i, i)), share});
    }
  }
  return t;
}

/// Solid mesh convergence: one row per level with K_ii, then the Richardson / GCI estimate.
Table convergence_table(const CaseRun& run) {
  Table t;
  t.head = {"level", "h / d", "tet10", "full dofs", "h_eff (m)", "seconds"};
  for (int i = 0; i < 6; ++i) t.head.push_back(std::string("K_ii ") + kDof[i]);
  for (std::size_t k = 0; k < run.convergence.size(); ++k) {
    const auto& l = run.convergence[k];
    std::vector<std::string> r{
        std::to_string(k + 1),    fmt(l.size_factor, 3), std::to_string(l.n_elements),
        std::to_string(l.n_dofs), fmt(l.h_eff, 3),       fmt(l.seconds, 3)};
    for (int i = 0; i < 6; ++i) r.push_back(fmt(l.K_ii[i], 6));
    t.rows.push_back(r);
  }
  return t;
}

Table gci_table(const CaseRun& run) {
  Table t;
  t.head = {"dof",
            "unit",
            "K_ii finest",
            "r21",
            "r32",
            "observed p",
            "K_ii Richardson",
            "finest vs Richardson",
            "p in GCI",
            "GCI_fine (Fs = 1.25)",
            "note"};
  for (std::size_t i = 0; i < run.convergence_K_ii.size() && i < 6; ++i) {
    const auto& e = run.convergence_K_ii[i];
    const double f1 = run.convergence.back().K_ii[static_cast<int>(i)];
    const bool ok = e.order > 0 && std::isfinite(e.extrapolated);
    t.rows.push_back({kDof[i], unit_of_dof(static_cast<int>(i)), fmt(f1, 6), fmt(e.r21, 3),
                      fmt(e.r32, 3), ok ? fmt(e.order, 3) : "—", ok ? fmt(e.extrapolated, 6) : "—",
                      ok ? sig_pct((f1 - e.extrapolated) / std::abs(e.extrapolated)) : "—",
                      ok ? fmt(e.p_gci, 3) : "—", ok ? sig_pct(e.gci_fine) : "—", e.note});
  }
  return t;
}

Table checks_table(const CaseRun& run) {
  Table t;
  t.head = {"check",     "model",     "quantity", "value", "reference",
            "deviation", "tolerance", "result",   "why"};
  for (const auto& r : run.checks) {
    const auto& s = *r.spec;
    const std::string ref = !s.ref_model.empty()   ? s.ref_model + " model"
                            : !s.ref_paper.empty() ? "paper " + s.ref_paper
                                                   : "value";
    if (!r.evaluated) {
      t.rows.push_back(
          {s.name, s.model, s.quantity, "—", ref, "—", pct(s.tolerance), "FAIL", r.message});
      continue;
    }
    t.rows.push_back({s.name, s.model, s.quantity, fmt(r.value), ref + " = " + fmt(r.reference),
                      pct(r.deviation), pct(s.tolerance), r.passed ? "pass" : "FAIL", s.why});
  }
  return t;
}

Table models_table(const CaseRun& run) {
  Table t;
  t.head = {"model", "status", "full dofs", "seconds", "mesh / discretisation", "notes"};
  for (auto m : kModels) {
    const auto& mr = run.models.at(m);
    std::string notes;
    for (const auto& n : mr.notes) notes += (notes.empty() ? "" : "; ") + n;
    t.rows.push_back({m, mr.available ? "ok" : mr.status,
                      mr.available && mr.n_dofs ? std::to_string(mr.n_dofs) : "—",
                      mr.available ? fmt(mr.seconds, 3) : "—", mr.mesh, notes});
  }
  return t;
}

std::string pose_text(const CaseRun& run) {
  const Vec6& q = run.placement.coordinates;
  std::ostringstream os;
  os << "pose '" << run.placement.pose_name << "': x = " << fmt(q[0]) << " m, y = " << fmt(q[1])
     << " m, z = " << fmt(q[2]) << " m, α = " << fmt(q[3]) << " rad, β = " << fmt(q[4])
     << " rad, γ = " << fmt(q[5]) << " rad (R = Rz(γ)Ry(β)Rx(α)); reference point "
     << "[" << fmt(run.placement.reference_point[0]) << ", "
     << fmt(run.placement.reference_point[1]) << ", " << fmt(run.placement.reference_point[2])
     << "] m in the base frame.";
  return os.str();
}

std::string limbs_text(const CaseRun& run) {
  std::ostringstream os;
  for (std::size_t i = 0; i < run.placement.limbs.size(); ++i) {
    const auto& l = run.placement.limbs[i];
    std::string chain;
    for (const auto& j : l.spec->joints) chain += to_string(j.type) + (j.actuated ? "*" : "");
    os << "- " << l.spec->name << " (" << chain << "): leg length " << fmt(l.length) << " m";
    if (run.analytic)
      os << ", transmits " << run.analytic->n_wrenches[i] << " wrenches ("
         << run.analytic->n_constraints[i] << " constraint)";
    os << "\n";
  }
  return os.str();
}

std::string deflection_text(const CaseRun& run) {
  if (run.load.isZero()) return "";
  std::ostringstream os;
  os << "Applied wrench about the reference point (incl. platform gravity) [N, N·m]: [";
  for (int i = 0; i < 6; ++i) os << (i ? ", " : "") << fmt(run.load[i]);
  os << "]\n\n";
  const Table t = deflection_table(run);
  return os.str() + t.md();
}

std::string attribution_intro() {
  return "One compliance source is switched off at a time in an FE model: link shear and joint "
         "compliance in the beam model; the joint-face couplings in the solid model, re-solved "
         "with distributing (RBE3) instead of rigid (RBE2) end faces on the same mesh (so 'off' "
         "means RBE3 and a negative effect means RBE2 stiffens). Effect = K_ii,all / K_ii,off − "
         "1. For a source the analytic model lacks, its share of the gap is (K_ii,all − "
         "K_ii,off) / (K_ii,FE − K_ii,analytic) of that FE model. Platform flexibility: all "
         "three models keep the case's rigid platform; when the case gives "
         "platform.flexibility, the beam model is re-solved with a beam-spider platform, and "
         "that row's 'all on' is the spider model and 'off' the rigid one (what the rigid "
         "assumption costs); without it the row says 'not modelled'.";
}

std::string convergence_intro(const CaseRun& run) {
  return "Study: " + run.convergence_note +
         ". h_eff = (V/N)^(1/3) over the tet10 elements (Celik et al. 2008); the observed order p, "
         "the Richardson-extrapolated K_ii and the fine-grid GCI (Roache, Fs = 1.25) use the "
         "three finest levels, with the iteration of Celik et al. for non-constant ratios r = "
         "h_coarse/h_fine. The GCI uses min(p, 4), 4 being the formal order of a tet10 "
         "stiffness (twice the displacement order, energy convergence): an observed p above it "
         "means the coarsest level is not yet asymptotic, and the formal order is the "
         "conservative choice (Roache). 'oscillatory' marks a sign change between the two "
         "differences, where the GCI is not reliable. The target sizes have a constant ratio, "
         "but the element counts do not scale with its cube where a coarse target exceeds what "
         "the section needs (gmsh keeps a minimum number of elements across a rod), so the "
         "effective ratios r21, r32 differ from it.";
}

std::string convergence_text(const CaseRun& run) {
  if (!run.models.at("solid").available) return run.models.at("solid").status + ".\n\n";
  if (run.convergence.empty()) return "No study: " + run.convergence_note + ".\n\n";
  return convergence_intro(run) + "\n\n" + convergence_table(run).md() + "\n" +
         gci_table(run).md() + "\n";
}

}  // namespace

std::string fmt(double v, int digits) {
  if (!std::isfinite(v)) return "—";
  std::ostringstream os;
  os << std::setprecision(digits) << v;
  return os.str();
}

json results_json(const CaseRun& run) {
  const Case& c = *run.c;
  json j;
  j["case"] = c.name;
  j["title"] = c.title;
  j["file"] = c.file;
  j["units"] = "SI: K blocks N/m, N/rad, N*m/rad; C = K^-1; order [x y z thx thy thz]";
  j["frame"] = "base";
  j["pose"] = {
      {"name", run.placement.pose_name},
      {"coordinates",
       {run.placement.coordinates[0], run.placement.coordinates[1], run.placement.coordinates[2],
        run.placement.coordinates[3], run.placement.coordinates[4], run.placement.coordinates[5]}},
      {"coordinate_names", {"x", "y", "z", "alpha", "beta", "gamma"}},
      {"closure_residual", run.placement.closure_residual}};
  j["reference_point"] = {run.placement.reference_point[0], run.placement.reference_point[1],
                          run.placement.reference_point[2]};
  j["load"] = std::vector<double>(run.load.data(), run.load.data() + 6);
  json models = json::object();
  for (auto m : kModels) {
    const auto& mr = run.models.at(m);
    json jm;
    jm["available"] = mr.available;
    jm["status"] = mr.status;
    if (mr.available) {
      jm["K"] = mat_json(mr.K);
      jm["C"] = mat_json(mr.C);
      jm["seconds"] = mr.seconds;
      jm["mesh"] = mr.mesh;
      jm["notes"] = mr.notes;
      if (std::string(m) != "analytic") jm["n_dofs"] = mr.n_dofs;
      Vec6 kii = mr.K.diagonal(), ic;
      for (int i = 0; i < 6; ++i) ic[i] = 1 / mr.C(i, i);
      jm["K_ii"] = std::vector<double>(kii.data(), kii.data() + 6);
      jm["inv_C_ii"] = std::vector<double>(ic.data(), ic.data() + 6);
      if (!run.load.isZero()) {
        const Twist d = mr.C * run.load;
        jm["deflection"] = std::vector<double>(d.data(), d.data() + 6);
      }
    }
    models[m] = jm;
  }
  j["models"] = models;
  json checks = json::array();
  for (const auto& r : run.checks) {
    json jc;
    jc["name"] = r.spec->name;
    jc["model"] = r.spec->model;
    jc["quantity"] = r.spec->quantity;
    jc["tolerance"] = r.spec->tolerance;
    jc["why"] = r.spec->why;
    jc["evaluated"] = r.evaluated;
    jc["passed"] = r.passed;
    if (r.evaluated) {
      jc["value"] = r.value;
      jc["reference"] = r.reference;
      jc["deviation"] = r.deviation;
    } else {
      jc["value"] = nullptr;
      jc["message"] = r.message;
    }
    checks.push_back(jc);
  }
  j["checks"] = checks;
  json paper = json::array();
  for (const auto& pv : c.paper) {
    json p{{"name", pv.name}, {"quantity", pv.quantity}, {"where", pv.where}};
    if (pv.analytic) p["analytic"] = *pv.analytic;
    if (pv.fea) p["fea"] = *pv.fea;
    paper.push_back(p);
  }
  j["paper"] = paper;
  json attr = json::array();
  for (const auto& a : run.attribution) {
    json ja{
        {"source", a.source}, {"applicable", a.applicable}, {"note", a.note}, {"model", a.model}};
    if (a.applicable) {
      ja["K"] = mat_json(a.K);
      ja["K_all_on"] = mat_json(a.K_on);
    }
    attr.push_back(ja);
  }
  j["attribution"] = attr;
  json conv;
  conv["note"] = run.convergence_note;
  json levels = json::array();
  for (const auto& l : run.convergence)
    levels.push_back({{"size_factor", l.size_factor},
                      {"n_elements", l.n_elements},
                      {"n_dofs", l.n_dofs},
                      {"h_eff", l.h_eff},
                      {"seconds", l.seconds},
                      {"K_ii", std::vector<double>(l.K_ii.data(), l.K_ii.data() + 6)},
                      {"inv_C_ii", std::vector<double>(l.inv_C_ii.data(), l.inv_C_ii.data() + 6)}});
  conv["levels"] = levels;
  json est = json::array();
  for (const auto& e : run.convergence_K_ii)
    est.push_back({{"r21", e.r21},
                   {"r32", e.r32},
                   {"observed_order", e.order},
                   {"richardson", e.extrapolated},
                   {"gci_fine", e.gci_fine},
                   {"order_in_gci", e.p_gci},
                   {"reliable", e.valid},
                   {"note", e.note}});
  conv["K_ii"] = est;
  j["solid_convergence"] = conv;
  j["seconds"] = run.seconds;
  return j;
}

std::string report_markdown(const CaseRun& run) {
  const Case& c = *run.c;
  std::ostringstream os;
  os << "# " << (c.title.empty() ? c.name : c.title) << "\n\n";
  if (!c.citation.empty()) os << "Source: " << c.citation << "\n\n";
  if (!c.description.empty()) os << c.description << "\n";
  os << "Units: SI. K maps a small platform twist (v; ω) [m, rad] at the reference point to the "
        "wrench (f; m) [N, N·m] that holds it; base frame; order [x y z θx θy θz]. "
        "C = K⁻¹.\n\n";
  os << pose_text(run) << "\n\n" << limbs_text(run) << "\n";
  os << "## Models\n\n" << models_table(run).md() << "\n";
  if (!c.paper.empty()) {
    os << "## Paper-style table\n\nDeviations: stiffx analytic against the paper's analytic "
          "column; stiffx FE models against the paper's FEA column.\n\n"
       << paper_table(run).md() << "\n";
    if (has_paper_diagonal(run))
      os << "The paper's K_ii rows again, with stiffx evaluating 1/C_ii (the stiffness a "
            "single-load FE test measures, other dofs free) instead of K_ii:\n\n"
         << paper_table(run, true).md() << "\n";
  }
  os << "## K_ii against 1/C_ii\n\nK_ii is the paper convention (diagonal of K); 1/C_ii is what "
        "a single-load FE test measures (the other dofs free). They differ where translations "
        "and rotations couple.\n\n"
     << kii_table(run).md() << "\n";
  const std::string defl = deflection_text(run);
  if (!defl.empty()) os << "## Deflection under the case load\n\n" << defl << "\n";
  for (auto m : kModels) {
    const auto& mr = run.models.at(m);
    if (!mr.available) continue;
    os << "## " << m << " model\n\nK (base frame, about the reference point):\n\n"
       << matrix_table(mr.K).md() << "\nC = K⁻¹:\n\n"
       << matrix_table(mr.C).md() << "\n";
    if (std::string(m) != "analytic" && run.models.at("analytic").available)
      os << "Entry-wise deviation of the " << m << " K from the analytic K" << kDeviationNote
         << ":\n\n"
         << deviation_table(mr.K, run.models.at("analytic").K).md() << "\n"
         << "Entry-wise deviation of the " << m << " C from the analytic C:\n\n"
         << deviation_table(mr.C, run.models.at("analytic").C).md() << "\n";
    if (std::string(m) == "solid" && run.models.at("beam").available)
      os << "Entry-wise deviation of the solid K from the beam K:\n\n"
         << deviation_table(mr.K, run.models.at("beam").K).md() << "\n"
         << "Entry-wise deviation of the solid C from the beam C:\n\n"
         << deviation_table(mr.C, run.models.at("beam").C).md() << "\n";
  }
  os << "## Eigen-stiffnesses\n\nEigenvalues of the translational and rotational 3×3 blocks "
        "of K, and KSI = √(λmin/λmax) per block.\n\n"
     << eigen_table(run).md() << "\n";
  for (auto m : kModels)
    if (run.models.at(m).available) {
      os << "Eigenscrews of the " << m
         << " K (K t = λ Δ t, Δ = [0 I; I 0]; Zhang 2018 eqs 28–31):\n\n"
         << eigenscrew_table(run, m).md() << "\n";
      break;
    }
  os << "## Solid mesh convergence\n\n" << convergence_text(run);
  os << "## Attribution of the analytic-vs-FE gap\n\n"
     << attribution_intro() << "\n\n"
     << attribution_table(run).md() << "\n";
  os << "## Checks\n\n" << checks_table(run).md() << "\n";
  if (!c.notes.empty()) {
    os << "## Interpretations stated by the case\n\n";
    for (const auto& n : c.notes) os << "- " << n << "\n";
    os << "\n";
  }
  return os.str();
}

std::string mechanism_svg(const CaseRun& run) {
  // Two orthographic views side by side: front (x–z) and side (y–z).
  const auto& pl = run.placement;
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  auto grow = [&](const Vec3& p) {
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], p[k]);
      hi[k] = std::max(hi[k], p[k]);
    }
  };
  for (const auto& l : pl.limbs) {
    grow(l.base);
    grow(l.platform);
  }
  grow(pl.reference_point);
  const double span = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2], 1e-3});
  const double W = 320, H = 300, pad = 30, s = (W - 2 * pad) / span;
  std::ostringstream os;
  os << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << 2 * W << "\" height=\"" << H
     << "\" viewBox=\"0 0 " << 2 * W << " " << H << "\" role=\"img\" aria-label=\"mechanism\">\n";
  os << "<rect x=\"0\" y=\"0\" width=\"" << 2 * W << "\" height=\"" << H
     << "\" fill=\"#fbfbfb\" stroke=\"#ccc\"/>\n";
  const char* colors[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd",
                          "#ff7f0e", "#8c564b", "#e377c2", "#17becf"};
  for (int view = 0; view < 2; ++view) {
    const int h = view == 0 ? 0 : 1;  // horizontal axis: x or y
    const double ox = view * W;
    auto X = [&](const Vec3& p) {
      return ox + pad + (p[h] - 0.5 * (lo[h] + hi[h])) * s + 0.5 * (W - 2 * pad);
    };
    auto Y = [&](const Vec3& p) {
      return H - pad - (p[2] - lo[2]) * s * 0.9 - 0.05 * (H - 2 * pad);
    };
    os << "<text x=\"" << ox + 10 << "\" y=\"18\" font-size=\"13\" font-family=\"sans-serif\">"
       << (view == 0 ? "front view (x right, z up)" : "side view (y right, z up)") << "</text>\n";
    // Platform polygon through the platform joint points, in limb order.
    os << "<polygon fill=\"#88888833\" stroke=\"#444\" points=\"";
    for (const auto& l : pl.limbs) os << X(l.platform) << "," << Y(l.platform) << " ";
    os << "\"/>\n";
    for (std::size_t i = 0; i < pl.limbs.size(); ++i) {
      const auto& l = pl.limbs[i];
      const char* col = colors[i % 8];
      for (const auto& seg : l.segments)
        os << "<line x1=\"" << X(seg.start) << "\" y1=\"" << Y(seg.start) << "\" x2=\""
           << X(seg.end) << "\" y2=\"" << Y(seg.end) << "\" stroke=\"" << col
           << "\" stroke-width=\"" << (&seg == &l.segments.front() ? 4 : 3) << "\"/>\n";
      for (const auto& j : l.joints) {
        os << "<circle cx=\"" << X(j.point) << "\" cy=\"" << Y(j.point)
           << "\" r=\"4\" fill=\"white\" stroke=\"" << col << "\" stroke-width=\"2\"><title>"
           << esc(j.spec->name) << " (" << to_string(j.spec->type) << ")</title></circle>\n";
      }
      if (view == 0)
        os << "<text x=\"" << X(l.base) + 4 << "\" y=\"" << Y(l.base) + 14
           << "\" font-size=\"11\" font-family=\"sans-serif\" fill=\"" << col << "\">"
           << esc(l.spec->name) << "</text>\n";
    }
    os << "<circle cx=\"" << X(pl.reference_point) << "\" cy=\"" << Y(pl.reference_point)
       << "\" r=\"5\" fill=\"black\"><title>reference point</title></circle>\n";
    os << "<line x1=\"" << ox + pad << "\" y1=\"" << H - pad + 8 << "\" x2=\""
       << ox + pad + 0.2 * span * s << "\" y2=\"" << H - pad + 8
       << "\" stroke=\"black\"/><text x=\"" << ox + pad << "\" y=\"" << H - 6
       << "\" font-size=\"11\" font-family=\"sans-serif\">" << fmt(0.2 * span, 3) << " m</text>\n";
  }
  os << "</svg>\n";
  return os.str();
}

namespace {

/// Log-scale grouped bar chart of K_ii and 1/C_ii per model.
std::string kii_svg(const CaseRun& run) {
  std::vector<std::pair<std::string, Vec6>> series;
  for (auto m : kModels) {
    const auto& mr = run.models.at(m);
    if (!mr.available) continue;
    Vec6 ic;
    for (int i = 0; i < 6; ++i) ic[i] = 1 / mr.C(i, i);
    series.push_back({std::string(m) + " K_ii", mr.K.diagonal()});
    series.push_back({std::string(m) + " 1/C_ii", ic});
  }
  if (series.empty()) return "";
  double lo = 1e300, hi = -1e300;
  for (const auto& [n, v] : series)
    for (int i = 0; i < 6; ++i)
      if (v[i] > 0) {
        lo = std::min(lo, std::log10(v[i]));
        hi = std::max(hi, std::log10(v[i]));
      }
  lo = std::floor(lo);
  hi = std::ceil(hi);
  if (hi <= lo) hi = lo + 1;
  const double W = 640, H = 280, L = 60, B = 40, T = 20;
  const double gw = (W - L - 10) / 6, bw = gw * 0.8 / series.size();
  const char* colors[] = {"#1f77b4", "#aec7e8", "#d62728", "#ff9896", "#2ca02c", "#98df8a"};
  std::ostringstream os;
  os << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H + 30
     << "\" role=\"img\" aria-label=\"K_ii vs 1/C_ii\">\n";
  auto Y = [&](double lv) { return T + (H - T - B) * (1 - (lv - lo) / (hi - lo)); };
  for (double d = lo; d <= hi; d += 1) {
    os << "<line x1=\"" << L << "\" x2=\"" << W - 10 << "\" y1=\"" << Y(d) << "\" y2=\"" << Y(d)
       << "\" stroke=\"#ddd\"/><text x=\"" << L - 5 << "\" y=\"" << Y(d) + 4
       << "\" font-size=\"10\" text-anchor=\"end\" font-family=\"sans-serif\">1e" << d
       << "</text>\n";
  }
  for (int i = 0; i < 6; ++i) {
    for (std::size_t k = 0; k < series.size(); ++k) {
      const double v = series[k].second[i];
      if (!(v > 0)) continue;
      const double x = L + i * gw + 0.1 * gw + k * bw, y = Y(std::log10(v));
      os << "<rect x=\"" << x << "\" y=\"" << y << "\" width=\"" << bw * 0.9 << "\" height=\""
         << (H - B) - y << "\" fill=\"" << colors[k % 6] << "\"><title>" << series[k].first << " "
         << kDof[i] << ": " << fmt(v) << "</title></rect>\n";
    }
    os << "<text x=\"" << L + (i + 0.5) * gw << "\" y=\"" << H - B + 15
       << "\" font-size=\"12\" text-anchor=\"middle\" font-family=\"sans-serif\">" << kDof[i]
       << "</text>\n";
  }
  for (std::size_t k = 0; k < series.size(); ++k)
    os << "<rect x=\"" << L + k * 95 << "\" y=\"" << H - 12
       << "\" width=\"10\" height=\"10\" fill=\"" << colors[k % 6] << "\"/><text x=\""
       << L + k * 95 + 13 << "\" y=\"" << H - 3 << "\" font-size=\"10\" font-family=\"sans-serif\">"
       << series[k].first << "</text>\n";
  os << "<text x=\"" << L << "\" y=\"" << H + 22
     << "\" font-size=\"10\" font-family=\"sans-serif\">log scale; translations N/m, rotations "
        "N·m/rad</text>\n</svg>\n";
  return os.str();
}

/// K_ii / K_ii(finest level) against h_eff, one polyline per dof (linear axes).
std::string convergence_svg(const CaseRun& run) {
  const auto& L = run.convergence;
  if (L.size() < 2) return "";
  double hmax = 0, hmin = 1e300, lo = 1e300, hi = -1e300;
  for (const auto& l : L) {
    hmax = std::max(hmax, l.h_eff);
    hmin = std::min(hmin, l.h_eff);
    for (int i = 0; i < 6; ++i) {
      const double v = l.K_ii[i] / L.back().K_ii[i];
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  if (hi - lo < 1e-6) {
    lo -= 5e-7;
    hi += 5e-7;
  }
  const double pad_v = 0.08 * (hi - lo);
  lo -= pad_v;
  hi += pad_v;
  const double W = 640, H = 300, Lm = 80, R = 150, T = 20, B = 45;
  const double h0 = hmin - 0.1 * (hmax - hmin), h1 = hmax + 0.1 * (hmax - hmin);
  auto X = [&](double h) { return Lm + (W - Lm - R) * (h - h0) / (h1 - h0); };
  auto Y = [&](double v) { return T + (H - T - B) * (1 - (v - lo) / (hi - lo)); };
  const char* colors[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"};
  std::ostringstream os;
  os << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H
     << "\" role=\"img\" aria-label=\"solid mesh convergence\">\n";
  os << "<rect x=\"" << Lm << "\" y=\"" << T << "\" width=\"" << W - Lm - R << "\" height=\""
     << H - T - B << "\" fill=\"none\" stroke=\"#ccc\"/>\n";
  for (int k = 0; k <= 4; ++k) {
    const double v = lo + (hi - lo) * k / 4;
    os << "<line x1=\"" << Lm << "\" x2=\"" << W - R << "\" y1=\"" << Y(v) << "\" y2=\"" << Y(v)
       << "\" stroke=\"#eee\"/><text x=\"" << Lm - 4 << "\" y=\"" << Y(v) + 4
       << "\" font-size=\"10\" text-anchor=\"end\" font-family=\"sans-serif\">" << fmt(v, 6)
       << "</text>\n";
  }
  for (const auto& l : L)
    os << "<line x1=\"" << X(l.h_eff) << "\" x2=\"" << X(l.h_eff) << "\" y1=\"" << H - B
       << "\" y2=\"" << H - B + 5 << "\" stroke=\"#444\"/><text x=\"" << X(l.h_eff) << "\" y=\""
       << H - B + 16 << "\" font-size=\"10\" text-anchor=\"middle\" font-family=\"sans-serif\">"
       << fmt(l.h_eff * 1e3, 3) << "</text>\n";
  os << "<text x=\"" << (Lm + W - R) / 2 << "\" y=\"" << H - 8
     << "\" font-size=\"11\" text-anchor=\"middle\" font-family=\"sans-serif\">"
     << "effective element size h_eff = (V/N)^(1/3) [mm]</text>\n";
  os << "<text x=\"12\" y=\"" << (T + H - B) / 2 << "\" font-size=\"11\" "
     << "font-family=\"sans-serif\" transform=\"rotate(-90 12 " << (T + H - B) / 2
     << ")\" text-anchor=\"middle\">K_ii / K_ii(finest)</text>\n";
  for (int i = 0; i < 6; ++i) {
    os << "<polyline fill=\"none\" stroke=\"" << colors[i] << "\" stroke-width=\"2\" points=\"";
    for (const auto& l : L) os << X(l.h_eff) << "," << Y(l.K_ii[i] / L.back().K_ii[i]) << " ";
    os << "\"/>\n";
    for (const auto& l : L)
      os << "<circle cx=\"" << X(l.h_eff) << "\" cy=\"" << Y(l.K_ii[i] / L.back().K_ii[i])
         << "\" r=\"3\" fill=\"" << colors[i] << "\"><title>K_ii " << kDof[i] << " at h_eff "
         << fmt(l.h_eff, 3) << " m: " << fmt(l.K_ii[i], 7) << "</title></circle>\n";
    os << "<rect x=\"" << W - R + 15 << "\" y=\"" << T + 10 + 18 * i
       << "\" width=\"10\" height=\"10\" fill=\"" << colors[i] << "\"/><text x=\"" << W - R + 30
       << "\" y=\"" << T + 19 + 18 * i << "\" font-size=\"11\" font-family=\"sans-serif\">K_ii "
       << kDof[i] << "</text>\n";
  }
  os << "</svg>\n";
  return os.str();
}

}  // namespace

std::string report_html(const CaseRun& run) {
  const Case& c = *run.c;
  std::ostringstream os;
  os << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>"
     << esc(c.title.empty() ? c.name : c.title) << "</title>\n<style>\n"
     << "body{font-family:sans-serif;max-width:1200px;margin:1em auto;padding:0 1em;color:#222}\n"
     << "table{border-collapse:collapse;margin:0.5em 0 1em;font-size:13px}\n"
     << "td,th{border:1px solid #ccc;padding:2px 6px;text-align:right}\n"
     << "thead th{background:#eee;text-align:center}tbody th{text-align:left}\n"
     << "td.fail{background:#fdd;color:#900;font-weight:bold}\n"
     << "h2{border-bottom:1px solid #ddd;margin-top:1.5em}pre{white-space:pre-wrap}\n"
     << "</style></head><body>\n";
  os << "<h1>" << esc(c.title.empty() ? c.name : c.title) << "</h1>\n";
  if (!c.citation.empty()) os << "<p>Source: " << esc(c.citation) << "</p>\n";
  if (!c.description.empty()) os << "<pre>" << esc(c.description) << "</pre>\n";
  os << "<p>Units: SI. K maps a small platform twist (v; ω) [m, rad] at the reference point to "
        "the wrench (f; m) [N, N·m] that holds it; base frame; order [x y z θx θy θz]. "
        "C = K⁻¹.</p>\n<p>"
     << esc(pose_text(run)) << "</p>\n";
  os << "<h2>The mechanism at the pose</h2>\n" << mechanism_svg(run);
  os << "<pre>" << esc(limbs_text(run)) << "</pre>\n";
  os << "<h2>Models</h2>\n" << models_table(run).html();
  if (!c.paper.empty())
    os << "<h2>Paper-style table</h2>\n<p>Deviations: stiffx analytic against the paper's "
          "analytic column; stiffx FE models against the paper's FEA column.</p>\n"
       << paper_table(run).html();
  if (!c.paper.empty() && has_paper_diagonal(run))
    os << "<p>The paper's K_ii rows again, with stiffx evaluating 1/C_ii (the stiffness a "
          "single-load FE test measures, other dofs free) instead of K_ii:</p>\n"
       << paper_table(run, true).html();
  os << "<h2>K_ii against 1/C_ii</h2>\n" << kii_svg(run) << kii_table(run).html();
  if (!run.load.isZero()) {
    const Table t = deflection_table(run);
    os << "<h2>Deflection under the case load</h2>\n" << t.html();
  }
  for (auto m : kModels) {
    const auto& mr = run.models.at(m);
    if (!mr.available) continue;
    os << "<h2>" << m << " model</h2>\n<p>K (base frame, about the reference point):</p>\n"
       << matrix_table(mr.K).html() << "<p>C = K⁻¹:</p>\n"
       << matrix_table(mr.C).html();
    if (std::string(m) != "analytic" && run.models.at("analytic").available)
      os << "<p>Entry-wise deviation from the analytic K" << kDeviationNote << ":</p>\n"
         << deviation_table(mr.K, run.models.at("analytic").K).html()
         << "<p>Entry-wise deviation from the analytic C:</p>\n"
         << deviation_table(mr.C, run.models.at("analytic").C).html();
    if (std::string(m) == "solid" && run.models.at("beam").available)
      os << "<p>Entry-wise deviation of the solid K from the beam K:</p>\n"
         << deviation_table(mr.K, run.models.at("beam").K).html()
         << "<p>Entry-wise deviation of the solid C from the beam C:</p>\n"
         << deviation_table(mr.C, run.models.at("beam").C).html();
  }
  os << "<h2>Eigen-stiffnesses</h2>\n" << eigen_table(run).html();
  for (auto m : kModels)
    if (run.models.at(m).available) {
      os << "<p>Eigenscrews of the " << m << " K (K t = λ Δ t):</p>\n"
         << eigenscrew_table(run, m).html();
      break;
    }
  os << "<h2>Solid mesh convergence</h2>\n";
  if (!run.models.at("solid").available)
    os << "<p>" << esc(run.models.at("solid").status) << ".</p>\n";
  else if (run.convergence.empty())
    os << "<p>No study: " << esc(run.convergence_note) << ".</p>\n";
  else
    os << "<p>" << esc(convergence_intro(run)) << "</p>\n"
       << convergence_svg(run) << convergence_table(run).html() << gci_table(run).html();
  os << "<h2>Attribution of the analytic-vs-FE gap</h2>\n<p>" << esc(attribution_intro())
     << "</p>\n"
     << attribution_table(run).html();
  os << "<h2>Checks</h2>\n" << checks_table(run).html();
  if (!c.notes.empty()) {
    os << "<h2>Interpretations stated by the case</h2>\n<ul>\n";
    for (const auto& n : c.notes) os << "<li>" << esc(n) << "</li>\n";
    os << "</ul>\n";
  }
  os << "</body></html>\n";
  return os.str();
}

void write_file_atomic(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) throw Error("cannot write " + tmp);
    out << text;
    out.flush();
    if (!out) throw Error("write failed: " + tmp);
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp);
    throw Error("cannot rename " + tmp + " to " + path + ": " + ec.message());
  }
}

std::string write_case_outputs(const CaseRun& run, const std::string& out_dir) {
  fs::create_directories(out_dir);
  const fs::path final_dir = fs::path(out_dir) / run.c->name;
  const fs::path tmp =
      fs::path(out_dir) / ("." + run.c->name + ".tmp." + std::to_string(::getpid()));
  fs::remove_all(tmp);
  fs::create_directories(tmp);
  try {
    auto put = [&](const std::string& name, const std::string& text) {
      std::ofstream out(tmp / name, std::ios::binary);
      if (!out) throw Error("cannot write " + (tmp / name).string());
      out << text;
      if (!out) throw Error("write failed: " + (tmp / name).string());
    };
    put("results.json", results_json(run).dump(2) + "\n");
    put("report.md", report_markdown(run));
    put("report.html", report_html(run));
    write_vtk_outputs(run, tmp.string());
    if (run.solid_model)
      write_solid_ccx_deck(*run.solid_model, (tmp / "model.inp").string(),
                           "stiffx solid model of " + run.c->name + ", six unit wrenches");
  } catch (...) {
    fs::remove_all(tmp);
    throw;
  }
  // Swap the finished directory into place; the old one is removed only after that succeeded.
  const fs::path old =
      fs::path(out_dir) / ("." + run.c->name + ".old." + std::to_string(::getpid()));
  std::error_code ec;
  if (fs::exists(final_dir)) fs::rename(final_dir, old, ec);
  fs::rename(tmp, final_dir, ec);
  if (ec) throw Error("cannot move " + tmp.string() + " to " + final_dir.string());
  fs::remove_all(old);
  return final_dir.string();
}

std::string junit_xml(const std::vector<CaseOutcome>& outcomes) {
  std::ostringstream os;
  int n_tests = 0, n_fail = 0, n_err = 0;
  for (const auto& o : outcomes) {
    if (!o.run) {
      ++n_tests;
      ++n_err;
      continue;
    }
    for (const auto& r : o.run->checks) {
      ++n_tests;
      if (!r.passed) ++n_fail;
    }
  }
  os << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"stiffx check\" tests=\""
     << n_tests << "\" failures=\"" << n_fail << "\" errors=\"" << n_err << "\">\n";
  for (const auto& o : outcomes) {
    if (!o.run) {
      os << "  <testsuite name=\"" << esc(o.case_name) << "\" tests=\"1\" failures=\"0\" "
         << "errors=\"1\" time=\"" << o.seconds << "\">\n    <testcase classname=\""
         << esc(o.case_name) << "\" name=\"run\" time=\"" << o.seconds << "\">\n"
         << "      <error message=\"" << esc(o.error) << "\">" << esc(o.error)
         << "</error>\n    </testcase>\n  </testsuite>\n";
      continue;
    }
    int f = 0;
    for (const auto& r : o.run->checks) f += r.passed ? 0 : 1;
    os << "  <testsuite name=\"" << esc(o.case_name) << "\" tests=\"" << o.run->checks.size()
       << "\" failures=\"" << f << "\" errors=\"0\" time=\"" << o.seconds << "\">\n";
    for (const auto& r : o.run->checks) {
      os << "    <testcase classname=\"" << esc(o.case_name) << "\" name=\"" << esc(r.spec->name)
         << "\">\n";
      if (!r.passed) {
        std::ostringstream msg;
        if (r.evaluated)
          msg << r.spec->model << " " << r.spec->quantity << " = " << fmt(r.value, 6)
              << ", reference " << fmt(r.reference, 6) << ": deviation " << pct(r.deviation)
              << " exceeds tolerance " << pct(r.spec->tolerance) << " (" << r.spec->src.file << ":"
              << r.spec->src.line << ")";
        else
          msg << r.message;
        os << "      <failure message=\"" << esc(msg.str()) << "\">" << esc(msg.str())
           << "</failure>\n";
      }
      os << "    </testcase>\n";
    }
    os << "  </testsuite>\n";
  }
  os << "</testsuites>\n";
  return os.str();
}

}  // namespace stiffx::crossval
