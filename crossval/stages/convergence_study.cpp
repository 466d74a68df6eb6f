#include "crossval/stages/convergence_study.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "core/errors.hpp"
#include "crossval/solid_builder.hpp"
#include "crossval/stages/models.hpp"

namespace stiffx::crossval {
namespace {

// Representative element size (V / N)^(1/3) of a solid model [m], V from the corner
// tetrahedra (Celik et al. 2008, eq. 1; only ratios between levels enter the GCI).
double effective_size(const SolidModel& sm) {
  double V = 0;
  for (const auto& e : sm.model.solids) {
    const Vec3& a = sm.model.nodes[e.nodes[0]].x;
    const Vec3 b = sm.model.nodes[e.nodes[1]].x - a, c = sm.model.nodes[e.nodes[2]].x - a,
               d = sm.model.nodes[e.nodes[3]].x - a;
    V += std::abs(b.dot(c.cross(d))) / 6;
  }
  return sm.n_elements > 0 ? std::cbrt(V / sm.n_elements) : 0;
}

ConvergenceLevel level_of(const SolidModel& sm, const FeResult& r, double seconds) {
  ConvergenceLevel lv;
  lv.size_factor = sm.size_factor;
  lv.n_elements = sm.n_elements;
  lv.n_dofs = r.n_dofs;
  lv.seconds = seconds;
  lv.h_eff = effective_size(sm);
  lv.K_ii = r.K.diagonal();
  lv.K = r.K;
  for (int i = 0; i < 6; ++i) lv.inv_C_ii[i] = 1 / r.C(i, i);
  return lv;
}

}  // namespace

void compute_convergence_study(const Case& c, const RunOptions& opt, PoseRun& pose) {
  ConvergenceStudy& st = pose.convergence;
  if (opt.convergence_levels < 3) {
    st.note = "not run (convergence_levels = 0 for this command)";
    return;
  }
  STIFFX_CHECK(pose.solid_model && pose.solid, Error, "convergence study needs the solid model");
  const SolidModel& sm = *pose.solid_model;
  try {
    for (int k = opt.convergence_levels - 1; k >= 0; --k) {
      if (k == 0) {
        st.levels.push_back(level_of(sm, *pose.solid, pose.model(ModelKind::solid).seconds));
        continue;
      }
      SolidOptions sf;
      sf.level = opt.mesh_level;
      sf.size_factor = sm.size_factor * std::pow(opt.convergence_ratio, k);
      std::ostringstream stage;
      stage << "convergence: solid model at h = " << sf.size_factor << " d";
      opt.report(stage.str());
      const double t = wall_seconds();
      const SolidModel smf = build_solid_model(c, pose.placement, sf);
      fem::PlatformStiffnessData df;
      const FeResult rf = solve_solid(smf, df);
      ConvergenceLevel lv = level_of(smf, rf, wall_seconds() - t);
      lv.size_factor = sf.size_factor;
      st.levels.push_back(lv);
    }
    const std::size_t n = st.levels.size();
    const auto &l3 = st.levels[n - 3], &l2 = st.levels[n - 2], &l1 = st.levels[n - 1];
    const double h[3] = {l3.h_eff, l2.h_eff, l1.h_eff};
    for (int i = 0; i < 6; ++i) {
      const double phi[3] = {l3.K_ii[i], l2.K_ii[i], l1.K_ii[i]};
      st.K_ii.push_back(richardson_gci(h, phi));
    }
    std::ostringstream note;
    note << n << " levels, target sizes h = f · d with f = ";
    for (std::size_t k = 0; k < n; ++k)
      note << (k ? ", " : "") << std::setprecision(4) << st.levels[k].size_factor;
    note << " (ratio " << opt.convergence_ratio << "; the finest is the '"
         << to_string(opt.mesh_level) << "' level of this run)";
    st.note = note.str();
  } catch (const Error& e) {
    st.levels.clear();
    st.K_ii.clear();
    st.note = std::string("convergence study failed: ") + e.what();
  }
}

}  // namespace stiffx::crossval
