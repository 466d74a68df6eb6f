#include "fem/mechanism.hpp"

#include "core/errors.hpp"

namespace stiffx::fem {

BodyPartition compute_bodies(const Model&) {
  throw Error("compute_bodies: not implemented");
}
MechanismReport diagnose_mechanisms(const Model&, const MechanismOptions&) {
  throw Error("diagnose_mechanisms: not implemented");
}

}  // namespace stiffx::fem
