#pragma once
/// \file
/// The loader's bounds (docs/case-format.md, "Limits"), each with its reason. Every bound is far
/// outside any mechanism in this tool's scope and inside what double arithmetic survives: a value
/// beyond one is a unit mistake. The key reference (docs/case-format.md, "Key reference") prints
/// them from the block declarations, which use these constants.
#include <cstddef>

#include "core/constants.hpp"

namespace stiffx::crossval::schema {

/// Every number in a file: at most 1e30 in magnitude, so that unit factors (<= 1e9) and the
/// fourth powers of section sizes stay finite (1e30 * 1e9 = 1e39; (1e3 m)^4 = 1e12).
constexpr double kMaxMagnitude = 1e30;
/// Lengths and coordinates in SI: 1 km. The largest case spans 0.6 m.
constexpr double kMaxLength = 1e3;
/// Section sizes in SI: 1 nm .. 1 km; smaller makes A*E underflow the assembly's scale.
constexpr double kMinSectionSize = 1e-9;
/// Elastic moduli in Pa: 1 kPa (softer than any rubber) .. 1e13 Pa (ten times diamond).
constexpr double kMinModulus = 1e3, kMaxModulus = 1e13;
/// Density in kg/m^3: up to 1e6 (osmium is 2.3e4).
constexpr double kMinDensity = 1e-6, kMaxDensity = 1e6;
/// Joint springs and actuator stiffness, in N/m or N*m/rad: 1e-6 .. 1e14. A 1 m steel rod of
/// 10 mm has 1.6e7 N/m axially; a spring 1e7 times stiffer than the links adds nothing the
/// double precision of K can hold (eps 2.2e-16), and makes the FE system ill-conditioned.
constexpr double kMinSpring = 1e-6, kMaxSpring = 1e14;
/// Pose angles within +-100 rad (16 turns): beyond, a degree value read as radians.
constexpr double kMaxAngle = 100;
/// A check's tolerance on the relative deviation |v - r|/|r|: at most 1 (100 %). Above it a value
/// of the opposite sign, or zero, passes: the check no longer checks anything.
constexpr double kMaxTolerance = 1;
/// A known deviation's band: within [-10, 10] (-1000 % .. +1000 %); the largest in cases/ is
/// +118 %. A wider band, like a tolerance above 1, accepts any value.
constexpr double kMaxDeviationBand = 10;
/// Beam elements per segment: at most 1000. A Timoshenko element is exact for a prismatic member
/// under end loads (docs/architecture.md, FE modelling): the cases use 4..8; 1000 per segment
/// and the fine level's factor 2 keep a 6-limb model under 10^5 dofs.
constexpr int kMaxBeamElementsPerSegment = 1000;
/// Solid element size factor (times the link diameter): 0.01 .. 10. Below 0.01 d a link has
/// ~10^8 tet10 (the resource estimate refuses far earlier); above 10 d an element spans the
/// whole link and gmsh's size is no longer what controls the mesh.
constexpr double kMinSolidSize = 0.01, kMaxSolidSize = 10;
/// Platform and point masses: 1e-9 .. 1e6 kg (1000 t), more than any parallel manipulator carries.
constexpr double kMinMass = 1e-9, kMaxMass = 1e6;
/// Natural modes asked of one model at most (`modal.modes` and `--modes`). The cases ask 10-12:
/// modes above the first few tens are limb and mesh modes that say nothing about the platform's
/// stiffness, and each costs a Lanczos vector of every reduced dof (a 2.8e5-dof solid: 4.5 MB
/// per mode) and a time step of the mode-shape .pvd.
constexpr int kMaxModes = 100;
/// Buckling load factors asked of the beam model at most (`loaded.buckling_modes`): the design
/// question is the lowest one and the gap to the next few (a leg, its symmetric partners, the
/// platform's sway); each costs a Lanczos vector of every reduced dof, and Spectra's basis grows
/// with the count (ncv = max(2n + 1, n + 20)). 50 covers every leg of a 64-limb case at 0.8.
constexpr int kMaxBucklingModes = 50;
/// Gravity components at most 1000 m/s² (~100 g): a self-weight, not a shock load, and far above
/// any planet's surface gravity (Jupiter 24.8 m/s²); a larger value is a unit mistake (mm/s²).
constexpr double kMaxGravity = 1e3;
/// Counts: every list of a case is bounded so that a run's work is bounded by the file.
/// The largest case has 4 limbs, 3 segments and 5 joints per limb, 1 pose, 37 checks.
constexpr std::size_t kMaxLimbs = 64, kMaxSegments = 64, kMaxJoints = 64, kMaxPoses = 1000,
                      kMaxChecks = 10000, kMaxPaperValues = 10000, kMaxVariants = 100,
                      kMaxComparisons = 100, kMaxNotes = 10000, kMaxNamedItems = 1000,
                      kMaxPointMasses = 1000;
/// Names that become folder or file names: at most 100 bytes, so that the staging name
/// ".<name>.tmp.<pid>" and prefixes stay below NAME_MAX (255) on every file system.
constexpr std::size_t kMaxNameBytes = 100;
/// Points of one sweep at most: a 500 x 500 map, about 15 min of beam FE on two cores at the
/// measured ~300 poses/s per core; the points are held in memory (~0.5 kB each) before any is
/// solved. A larger map is several sweeps (or a finer one over a smaller region).
constexpr std::size_t kMaxSweepPoints = 250000;
/// Re-parsed cases of a case's sweeps at most (a design sweep re-parses the case per value, a
/// sweep with its own loads once): each is a whole Case kept in memory and costs one parse
/// (~1 ms, ~20 ms under the sanitizers); the papers' design sweeps need tens of values.
constexpr std::size_t kMaxDesignValues = 100;
/// Sweeps of one case at most, so that the points held before solving stay bounded too
/// (kMaxSweepPoints each): the papers' maps need 1-4 per case.
constexpr std::size_t kMaxSweeps = 20;
/// Checks of one sweep at most (the papers' claims about one map are a handful).
constexpr std::size_t kMaxSweepChecks = 1000;

}  // namespace stiffx::crossval::schema
