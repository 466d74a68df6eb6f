#include "crossval/apps/export_command.hpp"

#include <algorithm>
#include <filesystem>
#include <iostream>

#include "core/errors.hpp"
#include "crossval/apps/cli_checks.hpp"
#include "crossval/case.hpp"
#include "crossval/output/output_dir.hpp"
#include "crossval/run.hpp"
#include "crossval/solid_export.hpp"
#include "crossval/vtk_output.hpp"

namespace fs = std::filesystem;

namespace stiffx::crossval {
namespace {

bool has(const std::vector<std::string>& v, const std::string& x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

// Writes one format into the staging folder. \return the number of files written.
int write_format(const std::string& format, const Case& c, const PoseRun& pose,
                 const OutputDir& dir, bool result_files) {
  if (format == "vtu") return write_vtk_outputs(c, pose, dir.staging());
  if (format == "inp") {
    write_solid_ccx_export(c.name, pose, dir.staging(), result_files);
    return 2;  // model.inp and model.stiffx.json
  }
  std::vector<std::string> limbs;
  for (const auto& l : c.limbs) limbs.push_back(l.name);
  write_solid_msh(*pose.solid_model, limbs, dir.path("model.msh"));
  return 1;
}

// Carries the files of the formats not written now from the previous export folder (a stiffx
// folder: it holds the marker) into the staging one: a hard link, else a copy. \return how many.
int keep_other_formats(const fs::path& previous, const std::vector<std::string>& formats,
                       const OutputDir& dir) {
  std::error_code ec;
  if (!fs::is_directory(previous, ec)) return 0;
  int n = 0;
  for (const auto& e : fs::directory_iterator(previous)) {
    const std::string name = e.path().filename().string();
    const std::string f = export_format_of(name);
    if (f.empty() || has(formats, f) || !e.is_regular_file()) continue;
    const fs::path to = dir.path(name);
    fs::create_hard_link(e.path(), to, ec);
    if (ec) fs::copy_file(e.path(), to, fs::copy_options::overwrite_existing);
    ++n;
  }
  return n;
}

}  // namespace

std::string export_format_of(const std::string& filename) {
  if (filename == kOutputMarker) return "";
  if (filename.rfind("model.", 0) == 0 && filename != "model.msh")
    return "inp";  // model.inp, its sidecar model.stiffx.json, and what ccx writes beside them
  if (filename == "model.msh") return "msh";
  return "vtu";
}

int run_export(const std::string& file, const std::vector<std::string>& formats, MeshLevel mesh,
               const std::string& out, double max_memory_bytes, bool result_files) {
  try {
    const Case c = load_case(file);
    // Before the (solid) model is built: an output folder that cannot be written.
    if (const auto err = check_output_folders(out, {c.name + "_export"})) {
      std::cerr << "error: --out: " << *err << "\n";
      return 2;
    }
    RunOptions opt;
    opt.models = {};
    opt.models[index_of(ModelKind::solid)] = true;
    if (has(formats, "vtu")) opt.models[index_of(ModelKind::beam)] = true;
    opt.mesh_level = mesh;
    opt.attribution = false;
    opt.max_solid_memory_bytes = max_memory_bytes;
    opt.modes = 0;
    opt.progress = [&](const std::string& st) { std::cerr << c.name << ": " << st << "\n"; };
    const CaseRun r = run_case(c, opt);
    const PoseRun& pose = r.first();
    const ModelResult& solid = pose.model(ModelKind::solid);
    for (const std::string& f : formats)
      if (f != "vtu" && !solid.available())
        throw Error("--format " + f +
                    " exports the solid model, which failed: " + solid.status.text());
    OutputDir dir(out, c.name + "_export");
    std::string written;
    int n = 0;
    for (const std::string& f : kExportFormats) {
      if (!has(formats, f)) continue;
      n += write_format(f, c, pose, dir, result_files);
      written += (written.empty() ? "" : ",") + f;
    }
    const int kept = keep_other_formats(fs::path(out) / (c.name + "_export"), formats, dir);
    const std::string final_dir = dir.commit();
    std::cout << "wrote " << n << " file" << (n == 1 ? "" : "s") << " (" << written << ") to "
              << final_dir;
    if (kept > 0)
      std::cout << "; kept " << kept << " file" << (kept == 1 ? "" : "s")
                << " of the other formats from the previous export";
    std::cout << "\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace stiffx::crossval
