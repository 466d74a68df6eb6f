#pragma once
/// \file
/// The case: one plain-data description of a parallel manipulator from which the analytic, beam FE
/// and solid FE models are all built (docs/case-format.md documents the YAML schema).
///
/// Everything here is SI (m, N, Pa, rad); the loader converts the file's `units`. Points of the
/// base are in the base frame, points of the platform in the platform frame (origin = the
/// platform reference point's frame origin, axes u v w).
#include <array>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "analytic/hydraulic.hpp"
#include "core/joint_type.hpp"
#include "core/section_shape.hpp"
#include "core/types.hpp"
#include "crossval/mesh_level.hpp"
#include "crossval/model_kind.hpp"
#include "crossval/quantity.hpp"
#include "crossval/sweep_spec.hpp"

namespace stiffx::crossval {

/// Where a value came from in the case file, for error messages.
struct SourceRef {
  std::string file;   ///< case file path
  int line = 0;       ///< 1-based line (0 if unknown)
  std::string field;  ///< dotted field path, e.g. "limbs[2].joints[0].axis"
};

/// Isotropic linear elastic material.
struct MaterialSpec {
  std::string name;
  double E = 0;        ///< Young's modulus [Pa]
  double G = 0;        ///< shear modulus [Pa]
  double nu = 0;       ///< Poisson's ratio [-]
  double density = 0;  ///< [kg/m³], 0 if not given
};

/// Cross-section of a straight link segment; shape decides which fields are used.
struct SectionSpec {
  std::string name;
  SectionShape shape = SectionShape::circle;
  double d = 0;      ///< circle diameter / tube outer diameter [m]
  double d_in = 0;   ///< tube inner diameter [m]
  double b = 0;      ///< rectangle width along the section y axis [m]
  double h = 0;      ///< rectangle height along the section z axis [m]
  double A = 0;      ///< area [m²] (all shapes after load)
  double Iy = 0;     ///< second moment about section y [m⁴]
  double Iz = 0;     ///< second moment about section z [m⁴]
  double J = 0;      ///< torsion constant [m⁴]
  double kappa = 0;  ///< shear correction factor (Timoshenko), 0 = shear-rigid (Euler–Bernoulli)
};

/// One straight piece of a link (a piston rod and its cylinder are two segments).
struct SegmentSpec {
  std::string section;   ///< key into Case::sections
  std::string material;  ///< key into Case::materials
  /// Length [m]; negative means "the rest": the leg length minus all fixed segments (exactly one
  /// segment of a variable-length limb is "rest").
  double length = -1;
  /// Timoshenko shear factor κ of this segment's section and material, resolved at load
  /// (shear_factor below) and shared by every model.
  double kappa = 0;
  SourceRef src;
};

// Joint types of the schema: core/joint_type.hpp (the case file names them fixed, R, P, U, S, C,
// planar; no `general`). The FE connector releases the listed components in the joint frame
// (z = the joint axis, x = the second axis of U/planar).

/// How the joint frame's axis is given.
enum class AxisFrame {
  body,  ///< fixed in the end body (base frame at the base end, platform frame at the platform end)
  leg,   ///< along the leg (base → platform), recomputed at each pose
};

/// One joint of a limb, listed from base to platform.
struct JointSpec {
  std::string name;  ///< unique, e.g. "chain1.S"
  JointType type = JointType::spherical;
  /// Location along the limb: 0 = at the base point, n_segments = at the platform point,
  /// k = between segment k and k+1 (a P actuator between cylinder and rod).
  int at = 0;
  AxisFrame axis_frame = AxisFrame::body;
  Vec3 axis = Vec3::UnitZ();  ///< unit primary axis (R, P, C axis; U body-side axis; planar normal)
  bool actuated =
      false;  ///< the free component of R/P (U: its body-side axis) carries the actuator
  /// U only: its link-side axis is normal (true) or parallel (false) to the R axis at the other
  /// end of the leg (Song 2020's RRPR: R2 ⊥ R3; Zhang 2018's RPU: parallel).
  bool u_link_normal = false;
  /// Actuator stiffness along the free component [N/m or N·m/rad]; <= 0 means rigid (locked).
  double actuator_stiffness = -1;
  /// `actuator_stiffness: hydraulic`: the actuator is the case's hydraulic cylinder
  /// (Case::hydraulic), its stiffness evaluated at each pose from the piston position
  /// (placement, crossval/pose.cpp); `actuator_stiffness` is then unused.
  bool hydraulic = false;
  /// Finite stiffness of otherwise rigid components in the joint frame, indexed
  /// [tx ty tz rx ry rz]; <= 0 entries mean rigid. (Guideways, compliant bearings.)
  Vec6 springs = Vec6::Constant(-1);
  SourceRef src;
};

/// A limb: a serial chain of joints along one straight leg from a base point to a platform point.
struct LimbSpec {
  std::string name;
  std::string base_point;      ///< key into Case::base_points
  std::string platform_point;  ///< key into Case::platform_points
  /// Prismatic base rail (a PRR chain): the base point slides along `rail_axis` (base frame) so
  /// that the leg keeps its fixed length; `rail_sign` picks the root (+1 / -1).
  bool has_rail = false;
  Vec3 rail_axis = Vec3::UnitX();
  double rail_sign = 1;
  std::vector<JointSpec> joints;
  std::vector<SegmentSpec> segments;
  SourceRef src;
};

/// A platform pose to evaluate: some coordinates given, the rest solved from the limb closure
/// and the actuator values.
struct PoseSpec {
  std::string name;
  /// Given coordinates among x y z [m] and alpha beta gamma [rad] (R = Rz(γ) Ry(β) Rx(α),
  /// Zhang 2018 eq 7).
  std::map<std::string, double> given;
  /// Given actuator values: leg length between base and platform point [m], keyed by limb name.
  std::map<std::string, double> leg_lengths;
  /// Initial guess for the solve (all six coordinates, SI).
  Vec6 guess = Vec6::Zero();
  SourceRef src;
};

/// A load case applied at the platform reference point.
struct LoadSpec {
  Wrench wrench = Wrench::Zero();    ///< (f; m) [N, N·m], base frame, about the reference point
  Vec3 gravity = Vec3::Zero();       ///< [m/s²], base frame
  double platform_mass = 0;          ///< [kg]
  Vec3 platform_com = Vec3::Zero();  ///< platform frame [m]
  bool given = false;
};

/// The loaded state (`loaded:` block, docs/case-format.md; issue #19): a preload held at the
/// reference point under which every pose's tangent stiffness K_t = ∂w/∂δx and the beam
/// model's linear buckling load factors are computed (crossval/stages/loaded.hpp).
struct LoadedSpec {
  /// How the preload behaves when the platform moves (analytic::LoadFollowing).
  enum class Following {
    dead,      ///< fixed in the base frame
    follower,  ///< fixed in the platform frame
  };
  bool given = false;              ///< the case has a `loaded:` block
  Wrench wrench = Wrench::Zero();  ///< (f; m) [N, N·m], base frame, about the reference point
  Following following = Following::dead;
  int buckling_modes = 3;       ///< lowest buckling load factors asked of the beam model
  Vec3 gravity = Vec3::Zero();  ///< [m/s²], base frame: the beam links' self-weight (FE only)
  SourceRef src;
};

/// A value published by the paper the case reproduces, in SI.
struct PaperValue {
  std::string name;                ///< e.g. "k_x"
  std::string quantity;            ///< stiffx quantity it corresponds to, as written ("K[1,1]")
  Quantity q;                      ///< the same, parsed at load
  std::optional<double> analytic;  ///< paper's analytic/theoretical value (SI)
  std::optional<double> fea;       ///< paper's FE value (SI)
  std::string where;               ///< table/equation cited
  std::string note;                ///< interpretation of garbled text, if any
};

/// Which column of a paper value a check refers to.
enum class PaperColumn { analytic, fea };

/// A check turned into a pass/fail by `stiffx check`. Everything is resolved at load time.
struct CheckSpec {
  std::string name;
  ModelKind model = ModelKind::beam;  ///< the model whose value is checked
  std::string quantity;               ///< as written (docs/case-format.md, "Quantities")
  Quantity q;                         ///< the same, parsed
  /// Reference: another model's same quantity, a paper value ("k_x.fea"), or a number (SI);
  /// exactly one is set.
  std::optional<ModelKind> ref_model;
  std::string ref_paper;     ///< as written, e.g. "k_x.fea" (empty when not a paper reference)
  int ref_paper_index = -1;  ///< index into Case::paper
  PaperColumn ref_paper_column = PaperColumn::analytic;
  std::optional<double> ref_value;
  double tolerance = 0;  ///< relative deviation allowed (agreement checks)
  /// A known deviation (`expect_deviation: [lo, hi]`) instead of a tolerance: the signed
  /// deviation (v − r) / |r| must stay inside [lo, hi]. Such a check passes while a measured
  /// contradiction (with a paper, say) stays as measured, and fails when it vanishes, changes
  /// sign or grows; the band must not contain 0.
  bool expected_deviation = false;
  double deviation_low = 0, deviation_high = 0;  ///< the band of an expected deviation [-]
  std::string why;  ///< justification of the tolerance or band, and the deviation's cause
  int pose = 0;     ///< index into Case::poses the check is evaluated at (`pose:` by name)
  SourceRef src;
};

/// A comparison of this case with another case run in the same invocation (`compare:` block):
/// per dof, the ratio of the deflection magnitudes |d_i(this)| / |d_i(other)| under each case's
/// own load at each case's first pose, by every model both cases have, against a stated claim.
struct ComparisonSpec {
  /// Expected relation of one dof's ratio r.
  enum class Relation {
    none,     ///< shown, not judged
    less,     ///< r < 1
    greater,  ///< r > 1
    close,    ///< close_low < r < close_high
  };
  std::string name;                  ///< names the output file <out>/<name>.md
  std::string title;                 ///< heading
  std::string other_file;            ///< the other case file, resolved against this file's folder
  std::string claim;                 ///< the claim in words (e.g. the paper's conclusion)
  std::array<Relation, 6> expect{};  ///< per dof x y z θx θy θz
  double close_low = 0.8, close_high = 1.25;  ///< band of `close` [-]
  /// A known contradiction (`known:`): in this dof, by these models (empty: every model), the
  /// measured relation is known not to be the claimed one. Such a row is KNOWN while it
  /// disagrees and FAILs when it agrees (the contradiction vanished), like an expected deviation.
  struct Known {
    int dof = 0;                    ///< 0..5 = x y z θx θy θz
    std::vector<ModelKind> models;  ///< empty: every model
    std::string why;                ///< the measured contradiction and its cause
    SourceRef src;
  };
  std::vector<Known> known;
  SourceRef src;
};

struct Case;

/// A what-if variant of a case (`variants:`): a named change of its joints, sections or loads,
/// applied by the loader to the case file's own description (never C++ written for one paper).
/// The variant is a complete case of its own (first pose only, its own checks), run beside the
/// case so the report can say which printed value a reading reproduces and by how much.
struct VariantSpec {
  std::string name;
  std::string description;        ///< the reading the variant tries
  std::shared_ptr<const Case> c;  ///< the changed case (name "<case>-<variant>")
  /// The variant changes joints or sections (not only loads): a paper's own equations, written
  /// for the paper's mechanism, do not apply to it.
  bool changes_mechanism = false;
  SourceRef src;
};

/// A paper's own hand-derived stiffness model, as analytic/ implements it.
enum class PaperMethod {
  none,
  zhang2018,  ///< Zhang & Fang 2018 eqs 18–25 (analytic/zhang2018.hpp), the 2RPU-2SPR/2RPU-SPR
  song2020,   ///< Song et al. 2020 eqs 8–21 (analytic/song2020.hpp), the 2SPS+RRPR
  gu2020,     ///< Gu et al. 2020 eqs 14–38 (analytic/gu2020.hpp), the 4-(2PRR) / 4-(2RPR)
};

/// The analytic model to compare with: the limb compliance on its wrench system, and its switches
/// (the case key `analytic.model` accepts only `generic`, kept for the case files that state it).
struct AnalyticSpec {
  std::map<std::string, double> params;
  bool shear = false;  ///< params.shear != 0: Timoshenko shear energy of the links included
  PaperMethod paper_method = PaperMethod::none;  ///< the paper's own model, reported beside it
};

/// A 6×6 stiffness matrix the paper prints (`paper_matrix`), in SI, with the resolution of its
/// print: stiffx inverts it under the case's load (model `paper_matrix`) and samples the
/// deflections over ±½ of the last printed digit of every entry (docs/case-format.md).
struct PaperMatrixSpec {
  std::string name;       ///< e.g. "eq21"
  std::string where;      ///< equation or table cited
  std::string note;       ///< interpretation (units, scale) as stated by the case author
  Mat6 K = Mat6::Zero();  ///< as printed × scale, base frame, about the reference point (SI)
  /// One unit of the last printed digit, × scale (SI): every entry was rounded to it, so the
  /// true value lies within ±½ resolution.
  double resolution = 0;
  int pose = 0;        ///< index into Case::poses the matrix is printed for
  int samples = 4000;  ///< draws of the print-rounding band
  SourceRef src;
};

/// A point mass (`modal.point_masses`): rigidly carried by the platform (`at`: a platform
/// point), or sitting on a limb joint (`joint`: an actuator, a slider, a joint housing), where it
/// moves with the joint's outboard body (the side toward the platform) at the joint's centre.
struct PointMassSpec {
  std::string name;
  std::string at;         ///< platform point name (empty for a limb-joint mass)
  Vec3 x = Vec3::Zero();  ///< the point, platform frame [m] (platform masses)
  std::string joint;      ///< the joint's full name "<limb>.<joint>" (empty for a platform mass)
  int limb = -1;          ///< index into Case::limbs (limb-joint masses)
  int joint_index = -1;   ///< index into that limb's joints
  double mass = 0;        ///< [kg]
  SourceRef src;
  bool on_limb() const { return limb >= 0; }
};

/// The modal analysis of a case (`modal:` block, docs/case-format.md): the mass the stiffness
/// models do not need. Material densities are the materials' `density`.
struct ModalSpec {
  bool given = false;  ///< the case has a `modal:` block
  int modes = 0;       ///< default number of modes (`stiffx run --modes N` overrides); 0 = none
  double platform_mass = 0;                 ///< [kg]
  Vec3 platform_com = Vec3::Zero();         ///< centre of mass, platform frame [m]
  Mat3 platform_inertia = Mat3::Zero();     ///< about the centre of mass, platform axes [kg·m²]
  std::vector<PointMassSpec> point_masses;  ///< on the platform or on limb joints
  std::string source;  ///< where the mass values come from (a paper, or a stated assumption)
  SourceRef src;
};

/// A hydraulic cylinder whose axial stiffness follows its piston position (`hydraulic:`,
/// docs/case-format.md; Gu 2020 App. A eqs A1–A2, Table A1, analytic/hydraulic.hpp): the
/// actuator of every joint with `actuator_stiffness: hydraulic`.
struct HydraulicSpec {
  bool given = false;
  /// Table A1 as written (stroke L), SI.
  analytic::HydraulicCylinderParams printed;
  /// The cylinder built for `stroke` (analytic::hydraulic_with_stroke: L = stroke, the rod
  /// lengthened by stroke − L so its overhang is kept); = printed when stroke = L.
  analytic::HydraulicCylinderParams cylinder;
  double stroke = 0;  ///< [m], the swept "range of the hydraulic cylinder" (Gu 2020 Figs 11–13)
  /// What the joint's spring is: the whole cylinder (rod, barrel and oil in series, eq A1: the
  /// legs do not model the cylinder) or the oil columns only (eq A2: barrel and rod are segments).
  enum class Spring { cylinder, oil };
  Spring spring = Spring::cylinder;
  /// Platform coordinates x y z [m] α β γ [rad] at which every piston is at mid-stroke.
  Vec6 mid_stroke_pose = Vec6::Zero();
  /// +1: the piston travels out as the joint's actuator coordinate grows (the leg length, or
  /// the slide along a rail); −1: it travels in.
  int travel_sign = 1;
  SourceRef src;
};

/// The whole case.
struct Case {
  std::string file;  ///< path it was loaded from
  std::string name;
  std::string title;
  std::string description;
  std::string citation;
  std::map<std::string, MaterialSpec> materials;
  std::map<std::string, SectionSpec> sections;
  std::map<std::string, Vec3> base_points;      ///< base frame [m]
  std::map<std::string, Vec3> platform_points;  ///< platform frame [m]
  Vec3 reference_point = Vec3::Zero();          ///< platform frame [m] (usually the origin)
  /// Optional beam-spider model of the platform's flexibility (`platform.flexibility`), used only
  /// by the attribution's "platform flexibility" row: the beam model re-solved with each platform
  /// joint point tied to the reference point by Timoshenko beams of this section and material
  /// instead of a rigid offset. Empty when not given (the row then says "not modelled").
  std::string platform_spider_section, platform_spider_material;
  double platform_spider_kappa = 0;  ///< shear factor of the spider section and material
  bool platform_rigid = true;
  std::vector<LimbSpec> limbs;
  std::vector<PoseSpec> poses;
  LoadSpec load;
  LoadedSpec loaded;  ///< the preload of the loaded state (`loaded:`), if given
  MeshSpec mesh;
  AnalyticSpec analytic;
  std::vector<PaperValue> paper;
  std::optional<PaperMatrixSpec> paper_matrix;  ///< the paper's printed K, where it prints one
  std::vector<CheckSpec> checks;
  std::vector<ComparisonSpec> comparisons;
  std::vector<VariantSpec> variants;  ///< what-if variants (each without variants of its own)
  ModalSpec modal;                    ///< mass and mode count for the modal analysis
  HydraulicSpec hydraulic;            ///< the stroke-dependent actuator (`hydraulic:`)
  std::vector<SweepSpec> sweeps;      ///< workspace, trajectory and design sweeps (`sweep:`)
  /// Sweeps declared on the command line (`stiffx sweep --define`), as given (YAML text); they
  /// follow the file's sweeps in `sweeps`, the last defined_sweeps.size() of them.
  std::vector<std::string> defined_sweeps;
  std::vector<std::string> notes;  ///< interpretations stated by the case author
};

/// Loads and validates a case file; converts to SI.
/// \throws InputError with file, line and field path for every malformed, unknown or missing key.
Case load_case(const std::string& path);

/// Loads a case file and adds sweeps declared outside it (`stiffx sweep --define`): each text is
/// one `sweep:` entry as YAML (a flow mapping on a command line), validated as in a case file, its
/// errors placed at "--define <k>" (k = 1, 2, …). Bounds and unique names hold over all sweeps.
Case load_case(const std::string& path, const std::vector<std::string>& defined_sweeps);

/// Parses a case from YAML text (`file` is used in error messages only).
Case load_case_from_string(const std::string& yaml_text, const std::string& file);

/// Shear factor κ of a section for Poisson's ratio nu (crossval/schema/materials.cpp): the
/// section's own `kappa` when given
/// (> 0), else Cowper's (1966) for its shape (core/section.hpp); 5/6 for a general section.
double shear_factor(const SectionSpec& s, double nu);

/// Name of a joint type as written in case files ("R", "P", ...).
std::string to_string(JointType t);

/// `message` with the case-file place of every limb joint it names in quotes and of every limb
/// it names as "limb '<name>'": "joints that move: 'l.S'" becomes "joints that move: 'l.S'
/// (case.yaml:13)". For the refusals of placement, the builders and the FE and analytic
/// mechanism diagnoses, which know the names but not the file.
std::string with_places(const Case& c, const std::string& message);

}  // namespace stiffx::crossval
