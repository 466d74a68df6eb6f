#pragma once
/// \file
/// The finite-stiffness part of a joint connector: a 12×12 spring between its two nodes.
#include "fem/element/timoshenko_beam.hpp"
#include "fem/model.hpp"

namespace stiffx::fem {

/// 12×12 stiffness (base frame, [u θ]_a [u θ]_b) of the spring components of `c`:
/// with Δ = S (u_b − u_a), S = diag(Rᵀ, Rᵀ) (R = R_base_joint), energy ½ Δᵀ diag(k) Δ, so
/// K = [Sᵀ D S, −Sᵀ D S; −Sᵀ D S, Sᵀ D S] with D = diag(k_i for spring components, 0 otherwise).
Mat12 connector_spring_stiffness(const Connector& c);

/// True if the connector has at least one spring component.
bool has_spring(const Connector& c);

}  // namespace stiffx::fem
