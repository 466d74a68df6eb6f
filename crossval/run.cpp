#include "crossval/run.hpp"

#include "crossval/stages/attribution.hpp"
#include "crossval/stages/checks.hpp"
#include "crossval/stages/convergence_study.hpp"
#include "crossval/stages/loaded.hpp"
#include "crossval/stages/modal.hpp"
#include "crossval/stages/models.hpp"
#include "crossval/stages/place.hpp"

namespace stiffx::crossval {

CaseRun run_case(const Case& c, const RunOptions& opt) {
  const double t0 = wall_seconds();
  CaseRun run;
  run.c = &c;
  for (int p = 0; p < static_cast<int>(c.poses.size()); ++p) {
    PoseRun& pose = run.poses.emplace_back(place_pose(c, p, opt));
    const bool studies = p == 0;  // the expensive solid studies run at the first pose only
    if (opt.wants(ModelKind::analytic)) compute_analytic_model(c, opt, pose);
    if (opt.wants(ModelKind::paper_method)) compute_paper_method_model(c, opt, pose);
    if (opt.wants(ModelKind::paper_matrix)) compute_paper_matrix_model(c, opt, pose);
    if (opt.wants(ModelKind::beam)) {
      compute_beam_model(c, opt, pose);
      if (opt.attribution) compute_beam_attribution(c, opt, pose);
    }
    if (opt.wants(ModelKind::solid)) {
      compute_solid_model(c, opt, pose);
      if (studies && pose.solid) {
        compute_convergence_study(c, opt, pose);
        if (opt.attribution && opt.coupling_attribution) compute_coupling_attribution(c, opt, pose);
      }
    }
    if (opt.wants(ModelKind::solid_condensed)) compute_solid_condensed_model(c, opt, pose);
    if (studies) compute_modal(c, opt, pose);
    if (c.loaded.given && opt.loaded) compute_loaded_state(c, opt, pose);
    evaluate_checks(c, pose);
    if (!opt.keep_solid_model) pose.solid_model.reset();
  }
  for (const VariantSpec& v : c.variants) {
    // A variant is one more pass of the same stages over the changed case, without the studies.
    RunOptions vo = opt;
    vo.attribution = false;
    vo.coupling_attribution = false;
    vo.convergence_levels = 0;
    vo.keep_solid_model = false;
    vo.modes = 0;
    vo.loaded = false;
    // A paper's own equations are written for its mechanism: they apply to a load variant only.
    // So does a matrix it prints.
    if (v.changes_mechanism) {
      vo.models[index_of(ModelKind::paper_method)] = false;
      vo.models[index_of(ModelKind::paper_matrix)] = false;
    }
    vo.progress = [&opt, &v](const std::string& s) {
      opt.report("variant '" + v.name + "': " + s);
    };
    run.variants.push_back({&v, std::make_shared<const CaseRun>(run_case(*v.c, vo))});
  }
  run.seconds = wall_seconds() - t0;
  return run;
}

}  // namespace stiffx::crossval
