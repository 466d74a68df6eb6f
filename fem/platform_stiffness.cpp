#include "fem/platform_stiffness.hpp"

#include "core/errors.hpp"

namespace stiffx::fem {

void compute_platform_stiffness(const Model&, int, const PlatformStiffnessOptions&,
                                PlatformStiffnessData&) {
  throw Error("compute_platform_stiffness: not implemented");
}
MatX compute_static_response(const Model&, const MatX&, const PlatformStiffnessOptions&,
                             PlatformStiffnessData&) {
  throw Error("compute_static_response: not implemented");
}

}  // namespace stiffx::fem
