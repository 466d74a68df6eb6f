#pragma once
/// \file
/// Stage "loaded" (docs/architecture.md, "Data flow"; issue #19): the tangent stiffness
/// K_t = ∂w/∂δx of the platform under the case's preload (`loaded:`), by two independent models
/// in one convention (w the wrench held at the reference point P, base frame, δx = (δp, δθ),
/// R' = exp([δθ]×) R):
///  - analytic: the screw model's limbs, the two-force closed form when every limb transmits one
///    force along its end joints (analytic::loaded_stiffness_two_force), else the serial-chain
///    route (loaded_stiffness_general); each two-force leg's pinned-pinned Euler margin
///    (analytic::leg_buckling, Engesser's shear correction);
///  - beam FE: fem::compute_buckling on the beam model the beam stage built (pose.beam_model):
///    the platform tangent and the lowest linear buckling load factors, each mode named by the
///    limb and segment holding most of its strain energy;
///  - solid FE (when the solid model was requested and built, pose.solid_model): the same
///    analysis on the tet10 model (K_σ of the solids, RBE2 arm terms of the end faces), each mode
///    named by the limb whose solid nodes deflect most (no segment: fem/buckling does not split
///    a mode's energy by solid element).
/// A model that refuses (not a two-force mechanism and no general route, a load beyond the
/// first buckling load) gets a failed status with the reason; the run goes on.
#include "crossval/results.hpp"

namespace stiffx::crossval {

/// Fills pose.loaded from c.loaded (given), pose.placement, pose.beam_model; needs the
/// analytic and beam stages run first for their unloaded K (a model not run is not requested).
void compute_loaded_state(const Case& c, const RunOptions& opt, PoseRun& pose);

/// The analytic model's loaded state at the pose, alone (the stage's first half).
LoadedModel analytic_loaded_state(const Case& c, const Placement& pl, const LoadedSpec& spec);

/// The beam model's loaded state for `bm` (the stage's second half); `preload` replaces
/// spec.wrench (a scaled preload for the linearity of the buckling factors).
LoadedModel beam_loaded_state(const Case& c, const BeamModel& bm, const LoadedSpec& spec,
                              const Wrench& preload);

/// The solid model's loaded state for `sm`, as beam_loaded_state (the stage's third part).
LoadedModel solid_loaded_state(const Case& c, const SolidModel& sm, const LoadedSpec& spec,
                               const Wrench& preload);

}  // namespace stiffx::crossval
