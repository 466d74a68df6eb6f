#pragma once
/// \file
/// The block parsers of the case file, one file of crossval/schema/ per block
/// (docs/architecture.md, "crossval layers"): each declares its keys once (a BlockDecl) and
/// parses its block into the Case's plain data, in SI. `parse_case` (crossval/case.cpp) calls
/// them in the order the blocks depend on each other, then checks the whole case.
#include <yaml-cpp/yaml.h>

#include <string>

#include "crossval/case.hpp"
#include "crossval/schema/field.hpp"
#include "crossval/schema/keys.hpp"

namespace stiffx::crossval::schema {

/// Unit factors to SI, as chosen in the case's `units` block (units.cpp).
struct Units {
  double length = 1;                                  ///< m per file unit
  double force = 1;                                   ///< N per file unit
  double angle = 1;                                   ///< rad per file unit
  double modulus = 1;                                 ///< Pa per file unit
  double mass = 1;                                    ///< kg per file unit
  std::string length_name = "m", angle_name = "rad";  ///< as written, for axis labels
};

// The root of the case file (crossval/case.cpp).
const BlockDecl& case_block();
/// The whole case from its YAML document, without variants and sweeps (they re-parse the
/// document through this).
Case parse_case(const YAML::Node& doc, const std::string& file);

// units.cpp
const BlockDecl& units_block();
Units parse_units(const Field& f);

// materials.cpp: materials and sections
const BlockDecl& material_block();
const BlockDecl& circle_section_block();
const BlockDecl& tube_section_block();
const BlockDecl& rectangle_section_block();
const BlockDecl& general_section_block();
MaterialSpec parse_material(const Field& f, const std::string& name, const Units& u);
SectionSpec parse_section(const Field& f, const std::string& name, const Units& u);

// mechanism.cpp: base, platform, limbs, segments, joints
const BlockDecl& base_block();
const BlockDecl& platform_block();
const BlockDecl& flexibility_block();
const BlockDecl& limb_block();
const BlockDecl& rail_block();
const BlockDecl& segment_block();
const BlockDecl& joint_block();
const BlockDecl& springs_block();
void parse_base(const Field& f, const Units& u, Case& c);
/// Needs the sections and materials parsed (the spider's section and material).
void parse_platform(const Field& f, const Units& u, Case& c);
LimbSpec parse_limb(const Field& f, const Units& u);
/// The joint of `root`'s limbs named `joint` ("<limb>.<name or type>"), or an undefined node;
/// refused at `where` when two joints carry that name.
YAML::Node find_joint(const YAML::Node& root, const std::string& joint, const Field& where);

// poses.cpp
const BlockDecl& pose_block();
const BlockDecl& coordinates_block();
PoseSpec parse_pose(const Field& f, const Units& u);
/// The index in c.poses of the pose named at `f`, refused when there is none.
int pose_named(const Field& f, const Case& c);
/// Index of a pose coordinate (x y z alpha beta gamma), -1 for any other name.
int coordinate_index(const std::string& k);
/// The six pose coordinates as optional keys of a block, each with the pose bounds; `what`
/// starts their docs ("the", "the held").
std::vector<KeyDecl> coordinate_keys(const std::string& what);
/// A pose coordinate `value` (SI) inside the pose bounds (lengths within kMaxLength, angles
/// within kMaxAngle), refused at `f` otherwise.
double bounded_coordinate(const Field& f, const std::string& k, double value);

// loads.cpp
const BlockDecl& loads_block();
LoadSpec parse_loads(const Field& f, const Units& u);

// loaded.cpp
const BlockDecl& loaded_block();
LoadedSpec parse_loaded(const Field& f, const Units& u);

// modal.cpp
const BlockDecl& modal_block();
const BlockDecl& modal_platform_block();
const BlockDecl& point_mass_block();
/// Needs the limbs and the platform points parsed (point masses name them).
ModalSpec parse_modal(const Field& f, const Units& u, const Case& c);

// hydraulic.cpp
const BlockDecl& hydraulic_block();
const BlockDecl& mid_stroke_pose_block();
HydraulicSpec parse_hydraulic(const Field& f, const Units& u);

// options.cpp: the mesh and analytic blocks
const BlockDecl& mesh_block();
const BlockDecl& solid_size_block();
const BlockDecl& analytic_block();
const BlockDecl& analytic_params_block();
MeshSpec parse_mesh(const Field& f);
AnalyticSpec parse_analytic(const Field& f);

// paper.cpp: published values and the printed matrix
const BlockDecl& paper_value_block();
const BlockDecl& paper_matrix_block();
PaperValue parse_paper_value(const Field& f);
/// Needs the poses parsed (the matrix's pose).
PaperMatrixSpec parse_paper_matrix(const Field& f, const Case& c);

// checks.cpp
const BlockDecl& check_block();
const BlockDecl& check_reference_block();
ModelKind model_kind(const Field& f);
Quantity quantity(const Field& f);
/// Needs the poses and paper values parsed (a check names them).
CheckSpec parse_check(const Field& f, const Case& c);

// compare.cpp
const BlockDecl& comparison_block();
const BlockDecl& comparison_expect_block();
const BlockDecl& comparison_known_block();
ComparisonSpec parse_comparison(const Field& f, const std::string& case_file);

// variants.cpp
const BlockDecl& variant_block();
/// A copy of the document with only its first pose, without the blocks in `drop`.
YAML::Node first_pose_copy(const YAML::Node& doc, std::initializer_list<const char*> drop);
VariantSpec parse_variant(const Field& f, const YAML::Node& doc, const std::string& file,
                          const std::string& base_name);

// sweeps.cpp and sweep_design.cpp
const BlockDecl& sweep_block();
const BlockDecl& grid_block();
const BlockDecl& trajectory_points_block();
const BlockDecl& trajectory_parametric_block();
const BlockDecl& trajectory_term_block();
const BlockDecl& design_block();
/// Parses sweep entry `e` into c.sweeps, with the bounds over all of the case's sweeps so far.
void add_sweep(const Field& e, const YAML::Node& doc, const std::string& file, const Units& u,
               Case& c);

// sweep_checks.cpp
const BlockDecl& sweep_check_block();
const BlockDecl& sweep_check_reference_block();
const BlockDecl& other_sweep_block();
SweepCheckSpec parse_sweep_check(const Field& f, const SweepSpec& s, const Units& u);

}  // namespace stiffx::crossval::schema
