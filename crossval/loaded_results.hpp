#pragma once
/// \file
/// What the loaded-state stage produces (docs/architecture.md, "crossval layers": data; issue
/// #19): per model, the tangent stiffness K_t = ∂w/∂δx under the case's preload (the convention
/// of analytic/loaded_stiffness.hpp and fem/buckling.hpp: w the wrench held at the reference
/// point P, base frame, δx = (δp, δθ), R' = exp([δθ]×) R), its change K_t − K, the limb forces,
/// the lowest buckling load factors and (analytic) every leg's Euler margin.
#include <limits>
#include <string>
#include <vector>

#include "core/types.hpp"
#include "crossval/model_status.hpp"

namespace stiffx::crossval {

/// One linear buckling mode of an FE model: (K + λ K_G) φ = 0.
struct BucklingModeResult {
  double load_factor = 0;  ///< λ: the preload times λ buckles the structure [-]
  /// Beam: the limb holding the largest share of the mode's strain energy. Solid: the limb whose
  /// solid nodes carry the largest share of Σ|φ|² (fem/buckling does not split a mode's energy
  /// by solid element, so the solid path names the limb that deflects most, not a segment).
  std::string limb;
  int segment = -1;  ///< its segment (0-based, base → platform); −1: not a limb segment or solid
  /// Beam: that element's share of ½φᵀKφ; solid: that limb's share of the solid nodes' Σ|φ|² [-].
  double energy_share = 0;
};

/// One leg's Euler check (analytic::leg_buckling).
struct LegMargin {
  std::string limb;
  double axial_force = 0;    ///< tension t [N] (< 0: compression)
  double euler_load = 0;     ///< pinned-pinned P_E without shear [N]
  double critical_load = 0;  ///< with Engesser's shear correction [N]
  /// critical_load / compression; +inf for a leg in tension.
  double margin = std::numeric_limits<double>::infinity();
};

/// One model's loaded state at a pose; every 6×6 about P, base frame, SI, twist (v; ω) →
/// wrench (f; m).
struct LoadedModel {
  ModelStatus status;         ///< not applicable / failed with the reason, or ok
  std::string method;         ///< how K_t was obtained (the route, the model)
  Mat6 K = Mat6::Zero();      ///< unloaded stiffness (as the model's own static K)
  Mat6 K_t = Mat6::Zero();    ///< tangent stiffness under the preload
  Mat6 delta = Mat6::Zero();  ///< K_t − K
  /// Per limb (case order): the analytic legs' axial force t [N] (tension > 0; two-force route
  /// only, else empty); the beam model's axial force N of each limb's first element [N]
  /// (tension > 0).
  std::vector<double> limb_forces;
  std::vector<Wrench> limb_wrenches;         ///< analytic: each limb's wrench about P [N, N·m]
  std::vector<BucklingModeResult> buckling;  ///< beam: the lowest modes, ascending λ
  std::vector<LegMargin> legs;               ///< analytic: per two-force leg
};

/// The loaded state of one pose.
struct PoseLoaded {
  Wrench preload = Wrench::Zero();  ///< the `loaded.wrench` held at P [N, N·m], base frame
  bool follower = false;            ///< the preload turns with the platform
  Vec3 gravity = Vec3::Zero();      ///< beam links' self-weight [m/s²] (analytic: none)
  std::vector<std::string> limbs;   ///< limb names, case order (the limb_forces' order)
  /// solid: fem::compute_buckling on the solid model the solid stage built (status not requested
  /// when the solid model was not asked for: results.json and the report then leave it out).
  LoadedModel analytic, beam, solid;
  /// ‖ΔK_beam − ΔK_analytic‖_F / ‖ΔK_analytic‖_F, ΔK = K_t − K: how far the two models'
  /// load-induced changes differ; NaN unless both are ok.
  double change_deviation = std::numeric_limits<double>::quiet_NaN();
  /// The same for the solid model against analytic; NaN unless both are ok.
  double solid_change_deviation = std::numeric_limits<double>::quiet_NaN();
};

/// ‖A − B‖_F / ‖B‖_F (0 when both vanish, +inf when only B does): the deviation of the beam's
/// change K_t − K from the analytic one.
double relative_deviation(const Mat6& A, const Mat6& B);

/// −½[m]×, embedded in the rotation block of a 6×6: the antisymmetric part of a dead moment m's
/// tangent (loaded_stiffness.hpp, buckling.hpp).
Mat6 dead_moment_skew(const Vec3& m);

}  // namespace stiffx::crossval
