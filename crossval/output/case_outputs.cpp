#include "crossval/output/case_outputs.hpp"

#include "crossval/output/modal_vtk.hpp"
#include "crossval/output/output_dir.hpp"
#include "crossval/output/report_html.hpp"
#include "crossval/output/report_markdown.hpp"
#include "crossval/output/results_json.hpp"
#include "crossval/output/timings_json.hpp"
#include "crossval/solid_export.hpp"
#include "crossval/vtk_output.hpp"

namespace stiffx::crossval {

std::string write_case_outputs(const CaseRun& run, const std::string& out_dir) {
  const Case& c = *run.c;
  OutputDir dir(out_dir, c.name);
  dir.write("results.json", results_json(run).dump(2) + "\n");
  dir.write("timings.json", timings_json(run).dump(2) + "\n");  // apart: results.json is stable
  dir.write("report.md", report_markdown(run));
  dir.write("report.html", report_html(run));
  for (const auto& pose : run.poses) {
    // The first pose keeps the single-pose file names; further poses are prefixed by name.
    const std::string prefix = pose.index == 0 ? "" : pose.placement.pose_name + "_";
    write_vtk_outputs(c, pose, dir.staging(), prefix);
  }
  write_mode_shape_outputs(run.first(), dir.staging());
  if (run.first().solid_model && run.first().solid)
    write_solid_ccx_export(c.name, run.first(), dir.staging());
  return dir.commit();
}

}  // namespace stiffx::crossval
