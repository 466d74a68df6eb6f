#include "fem/io/vtk.hpp"

#include "core/errors.hpp"

namespace stiffx::fem {

void write_vtu(const std::string&, const Model&, const DofMap&, const VecX&,
               const std::vector<VtkArray>&) {
  throw Error("write_vtu: not implemented");
}
void write_pvd(const std::string&, const std::vector<PvdEntry>&) {
  throw Error("write_pvd: not implemented");
}

}  // namespace stiffx::fem
