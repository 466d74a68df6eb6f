#include "crossval/output/modal_vtk.hpp"

#include "crossval/built_models.hpp"
#include "fem/io/vtk.hpp"

namespace stiffx::crossval {

int write_mode_shape_outputs(const PoseRun& pose, const std::string& dir) {
  if (!pose.modal) return 0;
  int n_files = 0;
  for (ModelKind k : {ModelKind::beam, ModelKind::solid}) {
    const ModelModes& mm = pose.modal->model(k);
    const fem::Model* model = nullptr;
    if (k == ModelKind::beam && pose.beam_model) model = &pose.beam_model->model;
    if (k == ModelKind::solid && pose.solid_model) model = &pose.solid_model->model;
    if (!mm.available || model == nullptr || mm.shapes.cols() == 0) continue;
    const fem::DofMap dofs = fem::build_dof_map(*model);
    if (mm.shapes.rows() != dofs.n_dofs) continue;  // not the built model's numbering
    const double size = fem::model_size(*model);
    std::vector<fem::PvdEntry> entries;
    for (int i = 0; i < mm.shapes.cols(); ++i) {
      double umax = 0;
      for (std::size_t n = 0; n < model->nodes.size(); ++n)
        umax = std::max(umax, mm.shapes.col(i).segment<3>(dofs.first_dof[n]).norm());
      const VecX u =
          umax > 0 ? VecX(mm.shapes.col(i) * (0.05 * size / umax)) : VecX(mm.shapes.col(i));
      const std::string name =
          "modes_" + std::string(to_string(k)) + "_" + std::to_string(i + 1) + ".vtu";
      fem::write_vtu(dir + "/" + name, *model, dofs, u);
      entries.push_back({mm.modes[i].frequency_hz, 0, name});
      ++n_files;
    }
    fem::write_pvd(dir + "/modes_" + std::string(to_string(k)) + ".pvd", entries);
    ++n_files;
  }
  return n_files;
}

}  // namespace stiffx::crossval
