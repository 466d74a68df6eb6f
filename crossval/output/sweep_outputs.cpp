#include "crossval/output/sweep_outputs.hpp"

#include "crossval/output/output_dir.hpp"
#include "crossval/output/sweep_csv.hpp"
#include "crossval/output/sweep_html.hpp"
#include "crossval/output/sweep_json.hpp"
#include "crossval/output/sweep_vts.hpp"

namespace stiffx::crossval {

std::string write_sweep_outputs(const SweepRun& r, const std::string& out_dir) {
  std::string name = r.c->name + "_sweep_" + r.spec->name;
  if (r.n_shards > 1) name += "_part" + std::to_string(r.shard) + "of" + std::to_string(r.n_shards);
  OutputDir dir(out_dir, name);
  dir.write("sweep.json", sweep_json(r));
  if (r.complete()) {
    dir.write("sweep.csv", sweep_csv(r));
    dir.write("report.html", sweep_html(r));
    dir.write("sweep.vts", sweep_vts(r));
    if (r.spec->has_profile()) dir.write("profile.csv", sweep_profile_csv(r));
  }
  return dir.commit();
}

}  // namespace stiffx::crossval
