#include "crossval/output/modal_vtk.hpp"

#include <cstdio>

#include "crossval/built_models.hpp"
#include "crossval/vtk_output.hpp"
#include "fem/io/vtk.hpp"

namespace stiffx::crossval {

std::string mode_block_name(int mode_number, double frequency_hz) {
  char b[64];
  std::snprintf(b, sizeof b, "mode %d \xE2\x80\x94 %.4g Hz", mode_number, frequency_hz);
  return b;
}

int write_mode_shape_outputs(const PoseRun& pose, const std::string& dir) {
  if (!pose.modal) return 0;
  int n_files = 0;
  for (ModelKind k : {ModelKind::beam, ModelKind::solid}) {
    const ModelModes& mm = pose.modal->model(k);
    const fem::Model* model = nullptr;
    fem::VtuContent content;
    int ref = -1;
    if (k == ModelKind::beam && pose.beam_model) {
      model = &pose.beam_model->model;
      content = beam_vtu_content(pose.placement, *pose.beam_model);
      ref = pose.beam_model->reference_node;
    }
    if (k == ModelKind::solid && pose.solid_model) {
      model = &pose.solid_model->model;
      content = solid_vtu_content(pose.placement, *pose.solid_model);
      ref = pose.solid_model->reference_node;
    }
    if (!mm.available || model == nullptr || mm.shapes.cols() == 0) continue;
    const fem::DofMap dofs = fem::build_dof_map(*model);
    if (mm.shapes.rows() != dofs.n_dofs) continue;  // not the built model's numbering
    const double size = fem::model_size(*model);
    std::vector<fem::PvdEntry> entries;
    for (int i = 0; i < mm.shapes.cols(); ++i) {
      double umax = 0;
      for (std::size_t n = 0; n < model->nodes.size(); ++n)
        umax = std::max(umax, mm.shapes.col(i).segment<3>(dofs.first_dof[n]).norm());
      const double scale = umax > 0 ? 0.05 * size / umax : 1.0;
      const VecX u = mm.shapes.col(i) * scale;
      const std::string name =
          "modes_" + std::string(to_string(k)) + "_" + std::to_string(i + 1) + ".vtu";
      content.field_data = vtu_identity(pose, k);
      content.field_data.push_back({"mode", {}, {i + 1}, {}});
      content.field_data.push_back({"frequency_hz", {}, {}, {mm.modes[i].frequency_hz}});
      content.field_data.push_back({"mode_scale", {}, {}, {scale}});
      content.field_data.push_back(platform_twist_field(dofs, ref, u));
      fem::write_vtu(dir + "/" + name, *model, dofs, u, content);
      entries.push_back(
          {static_cast<double>(i + 1), 0, name, mode_block_name(i + 1, mm.modes[i].frequency_hz)});
      ++n_files;
    }
    fem::write_pvd(dir + "/modes_" + std::string(to_string(k)) + ".pvd", entries);
    ++n_files;
  }
  return n_files;
}

}  // namespace stiffx::crossval
