// The modal analysis of the cases: exactness of the beam FE modes against the 6×6 rigid-platform
// eigenproblem when the legs are massless, the stage's outputs, and mass-free runs refused.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "analytic/rigid_platform_modes.hpp"
#include "core/errors.hpp"
#include "crossval/analytic_builder.hpp"
#include "crossval/beam_builder.hpp"
#include "crossval/case.hpp"
#include "crossval/output/case_outputs.hpp"
#include "crossval/output/results_json.hpp"
#include "crossval/pose.hpp"
#include "crossval/run.hpp"
#include "crossval/stages/modal.hpp"
#include "fem/modal.hpp"

/// A deviation as text for RecordProperty (std::to_string prints 6 fixed decimals).
static std::string sci(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3e", v);
  return b;
}

using namespace stiffx;
using namespace stiffx::crossval;

namespace {
const std::string kCases = std::string(STIFFX_SOURCE_DIR) + "/cases/";

std::vector<std::string> case_files() {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(kCases))
    if (e.path().extension() == ".yaml") out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}
}  // namespace

TEST(Modal, MasslessLegBeamFrequenciesEqualRigidPlatformOnBeamStiffnessForEveryCase) {
  // With density-0 legs only the platform carries mass, so the FE eigenproblem condenses exactly
  // onto the platform's six dofs: K_c = the beam model's own 6×6 platform stiffness (the same
  // condensation statics computes), and the frequencies must equal eig(K_beam, M_platform).
  // (The analytic model equals this K only with shear on and ideal joints — Zhang's case, pinned
  // to 1e-9 in models_test; the other cases differ by modelling, so the exact reference is the
  // beam model's own K.) 1e-8: both sides are backward-stable factorizations of one matrix;
  // cond(K) ~ 1e4–1e8 in these cases leaves ≥ 1e-8 of the 1e-16 round-off.
  for (const std::string& file : case_files()) {
    SCOPED_TRACE(file);
    Case c = load_case(file);
    for (auto& [name, m] : c.materials) m.density = 0;
    const Placement pl = solve_pose(c, c.poses[0]);
    BeamModel bm = build_beam_model(c, pl);
    fem::PlatformStiffnessData sd;
    const Mat6 K = solve_beam(bm, sd).K;
    const Vec3 x_ref = bm.model.nodes[bm.reference_node].x;
    fem::NodalMass p;
    p.name = "platform";
    p.node = bm.reference_node;
    p.m = 50;
    p.c = Vec3(0.01, 0.02, 0.03);
    p.J_c = Vec3(1.0, 1.2, 2.0).asDiagonal();
    bm.model.add_mass(p);
    const Mat6 Mp = analytic::rigid_body_mass_about(p.m, x_ref + p.c, p.J_c, x_ref);
    const analytic::RigidPlatformModes ref = analytic::compute_rigid_platform_modes(K, Mp);
    fem::ModalOptions o;
    o.n_modes = 6;
    o.mechanism.reference_node = bm.reference_node;
    fem::ModalData d;
    fem::compute_modes(bm.model, o, d);
    double dev = 0;
    for (int i = 0; i < 6; ++i)
      dev = std::max(dev, std::abs(d.omega2[i] - ref.omega2(i)) / ref.omega2(i));
    RecordProperty(std::filesystem::path(file).stem().string(), sci(dev));
    EXPECT_LT(dev, 1e-8);
  }
}

TEST(Modal, ZhangHomeStageGivesPlatformModesPairedWithTheAnalyticOnes) {
  const Case c = load_case(kCases + "zhang2018_2rpu2spr_home.yaml");
  RunOptions opt;
  opt.models = {true, true, false, false};
  opt.attribution = false;
  const CaseRun run = run_case(c, opt);
  ASSERT_TRUE(run.first().modal);
  const PoseModal& pm = *run.first().modal;
  const ModelModes& an = pm.model(ModelKind::analytic);
  const ModelModes& be = pm.model(ModelKind::beam);
  ASSERT_TRUE(an.available) << an.status;
  ASSERT_TRUE(be.available) << be.status;
  ASSERT_EQ(be.modes.size(), 10u);
  // Total mass: platform + four steel rods of the case (ρ A Σ l), exact in the FE mass.
  EXPECT_GT(be.total_mass, c.modal.platform_mass);
  for (const ModeResult& m : be.modes) EXPECT_LT(m.residual, 1e-10);
  // The first mode is a platform mode and pairs with the first analytic mode (MAC > 0.9).
  EXPECT_TRUE(be.modes[0].platform_mode);
  EXPECT_EQ(be.modes[0].analytic_pair, 0);
  EXPECT_GT(be.modes[0].analytic_mac, 0.9);
  const nlohmann::json j = results_json(run);
  EXPECT_EQ(j["models"]["beam"]["modes"].size(), 10u);
  EXPECT_TRUE(j["models"]["beam"]["modes"][0].contains("effective_mass"));
}

TEST(Modal, ModesAskedOfACaseWithoutPlatformMassAreRefused) {
  Case c = load_case(kCases + "zhang2018_2rpu2spr_home.yaml");
  c.modal = ModalSpec{};  // no mass given
  RunOptions opt;
  opt.models = {true, true, false, false};
  opt.attribution = false;
  opt.modes = 4;
  EXPECT_THROW(run_case(c, opt), InputError);
}

TEST(Modal, CaseLoaderRefusesModesWithoutPlatformMass) {
  const std::string yaml = R"(
name: t
units: {length: m, force: N, angle: rad, modulus: Pa}
materials: {steel: {E: 2e11, nu: 0.3}}
sections: {rod: {shape: circle, d: 0.02}}
base: {points: {B: [0, 0, 0]}}
platform: {points: {A: [0, 0, 1]}}
limbs:
  - {name: l, base: B, platform: A, segments: [{section: rod, material: steel, length: rest}],
     joints: [{type: fixed, at: base}]}
poses: [{name: home, z: 1}]
modal: {modes: 3}
)";
  EXPECT_THROW(load_case_from_string(yaml, "t.yaml"), InputError);
}

TEST(Modal, CaseOutputsHoldTheModalReportSectionAndAModeShapePvdTimedByModeNumber) {
  const Case c = load_case(kCases + "stewart_6sps.yaml");
  RunOptions opt;
  opt.models = {true, true, false, false};
  opt.attribution = false;
  const CaseRun run = run_case(c, opt);
  const std::string out = ::testing::TempDir() + "stiffx_modal_outputs";
  std::filesystem::remove_all(out);
  const std::string dir = write_case_outputs(run, out);
  std::ifstream pvd(dir + "/modes_beam.pvd");
  ASSERT_TRUE(pvd.good());
  std::stringstream ss;
  ss << pvd.rdbuf();
  const std::string text = ss.str();
  // One DataSet per mode, its timestep the mode number 1, 2, … (degenerate modes share a
  // frequency; tests/crossval/output/paraview_outputs_test.cpp checks the names and FieldData).
  const std::regex ds("timestep=\"([^\"]+)\"[^>]*file=\"(modes_beam_[0-9]+\\.vtu)\"");
  const auto& modes = run.first().modal->model(ModelKind::beam).modes;
  std::size_t i = 0;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), ds); it != std::sregex_iterator();
       ++it, ++i) {
    ASSERT_LT(i, modes.size());
    EXPECT_EQ(std::stod((*it)[1]), static_cast<double>(i + 1));
    EXPECT_TRUE(std::filesystem::exists(dir + "/" + std::string((*it)[2])));
  }
  EXPECT_EQ(i, modes.size());
  std::ifstream md(dir + "/report.md");
  std::stringstream ms;
  ms << md.rdbuf();
  EXPECT_NE(ms.str().find("## Natural modes"), std::string::npos);
  EXPECT_NE(ms.str().find("MAC: beam mode"), std::string::npos);
  // The gates and the Rayleigh column are in the report's modal tables.
  const std::string report = ms.str();
  EXPECT_NE(report.find("+ Rayleigh leg mass [Hz]"), std::string::npos);
  EXPECT_NE(report.find("beam vs Rayleigh"), std::string::npos);
  EXPECT_NE(report.find("rel. residual"), std::string::npos);
  EXPECT_NE(report.find("12 negative pivots"), std::string::npos);
  EXPECT_NE(report.find("no mode missed"), std::string::npos);
  EXPECT_NE(report.find("| 1\u20132 |"), std::string::npos);  // the degenerate pair's cluster
  // Limb modes show "—" instead of a MAC, and their HTML rows are greyed.
  EXPECT_NE(report.find("| limb |"), std::string::npos);
  EXPECT_NE(report.find("| \u2014 |"), std::string::npos);
  std::ifstream html(dir + "/report.html");
  std::stringstream hs;
  hs << html.rdbuf();
  EXPECT_NE(hs.str().find("<tr class=\"muted\">"), std::string::npos);
}

namespace {
/// The Stewart case with leg1's platform-side S named `top` and the modal block's point masses
/// replaced by `masses` (YAML flow list).
Case stewart_with_point_masses(const std::string& masses) {
  std::ifstream in(kCases + "stewart_6sps.yaml");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string t = ss.str();
  const std::string leg1_top = "      - {type: S, at: platform}";
  const auto p = t.find(leg1_top);  // the first limb's (leg1's) platform joint
  EXPECT_NE(p, std::string::npos);
  t.replace(p, leg1_top.size(), "      - {type: S, name: top, at: platform}");
  const std::string src = "  source: ";
  const auto q = t.find(src, t.find("\nmodal:"));
  EXPECT_NE(q, std::string::npos);
  t.insert(q, "  point_masses: " + masses + "\n");
  return load_case_from_string(t, kCases + "stewart_6sps.yaml");
}

PoseModal stewart_beam_modes(Case c, bool massless_legs) {
  if (massless_legs)
    for (auto& [name, m] : c.materials) m.density = 0;
  RunOptions opt;
  opt.models = {true, true, false, false};
  opt.attribution = false;
  opt.modes = 6;
  return *run_case(c, opt).first().modal;
}
}  // namespace

TEST(Modal, PointMassOnThePlatformSideJointEqualsTheSameMassCarriedByThePlatform) {
  // leg1's platform-side S sits at A1 and its outboard node is tied rigidly to the platform, so
  // 7 kg on that joint is 7 kg carried by the platform at A1: with massless legs both FE models
  // are the same matrices (assembled through another node), and the platform-carried one is the
  // rigid-platform eigenproblem exactly (MasslessLegBeam… above). 1e-8: two backward-stable
  // factorizations of one eigenproblem (cond(K) ≤ 1e8 leaves ≥ 1e-8 of the 1e-16 round-off).
  const PoseModal on_joint =
      stewart_beam_modes(stewart_with_point_masses("[{name: m, joint: leg1.top, mass: 7}]"), true);
  const PoseModal on_platform =
      stewart_beam_modes(stewart_with_point_masses("[{name: m, at: A1, mass: 7}]"), true);
  const ModelModes& bj = on_joint.model(ModelKind::beam);
  const ModelModes& bp = on_platform.model(ModelKind::beam);
  const ModelModes& ap = on_platform.model(ModelKind::analytic);
  ASSERT_TRUE(bj.available) << bj.status;
  ASSERT_TRUE(bp.available) << bp.status;
  ASSERT_TRUE(ap.available) << ap.status;
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(bj.modes[i].omega2, bp.modes[i].omega2, 1e-8 * bp.modes[i].omega2) << i;
    EXPECT_NEAR(bj.modes[i].omega2, ap.modes[i].omega2, 1e-8 * ap.modes[i].omega2) << i;
  }
  // The analytic model carries platform masses only: on the joint, the 7 kg is not in it.
  EXPECT_NEAR(on_joint.platform_mass(0, 0), 44.39, 1e-12 * 44.39);
  EXPECT_NEAR(on_platform.platform_mass(0, 0), 44.39 + 7, 1e-12 * 51.39);
  ASSERT_EQ(on_joint.limb_point_masses.size(), 1u);
  EXPECT_EQ(on_joint.limb_point_masses[0], "m at leg1.top: 7 kg");
}

TEST(Modal, PointMassOnALimbJointAddsExactlyItsMassToTheFeRigidBodyMass) {
  // 5 kg at leg1's actuator (the P between cylinder and rod), steel legs: the FE model's
  // translational rigid-body mass (1ᵀ M 1 over x) grows by exactly 5 kg. 1e-12: a sum of ~1e2
  // positive terms of ~1e1 kg each, round-off ~1e-15 relative.
  const std::string p = "{type: P, at: 1, axis: leg, actuated: true, actuator_stiffness: 20000}";
  std::ifstream in(kCases + "stewart_6sps.yaml");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string t = ss.str();
  const auto at = t.find(p);
  ASSERT_NE(at, std::string::npos);
  t.replace(at, p.size(),
            "{type: P, name: actuator, at: 1, axis: leg, actuated: true, "
            "actuator_stiffness: 20000}");
  const Case base = load_case_from_string(t, kCases + "stewart_6sps.yaml");
  const std::string src = "  source: ";
  t.insert(t.find(src, t.find("\nmodal:")),
           "  point_masses: [{name: motor, joint: leg1.actuator, mass: 5}]\n");
  const Case with = load_case_from_string(t, kCases + "stewart_6sps.yaml");
  const ModelModes b0 = stewart_beam_modes(base, false).model(ModelKind::beam);
  const PoseModal pm = stewart_beam_modes(with, false);
  const ModelModes& b1 = pm.model(ModelKind::beam);
  ASSERT_TRUE(b0.available && b1.available) << b0.status << b1.status;
  EXPECT_NEAR(b1.total_mass - b0.total_mass, 5.0, 1e-12 * b1.total_mass);
  EXPECT_NEAR(pm.limb_point_mass, 5.0, 0.0);
  // A mass on the leg lowers the lowest frequency (Rayleigh: more kinetic energy, same strain).
  EXPECT_LT(b1.modes[0].frequency_hz, b0.modes[0].frequency_hz);
}

namespace {
const PoseModal& modal_of(const CaseRun& run) {
  EXPECT_TRUE(run.first().modal);
  return *run.first().modal;
}
}  // namespace

TEST(Modal,
     ZhangRayleighLegMassBringsModeOneWithinOnePercentAndCutsTheGapOfModesTwoAndThreeByTwoThirds) {
  const Case c = load_case(kCases + "zhang2018_2rpu2spr_home.yaml");
  RunOptions opt;
  opt.models = {true, true, false, false};
  opt.attribution = false;
  const CaseRun run = run_case(c, opt);
  const PoseModal& pm = modal_of(run);
  const ModelModes& an = pm.model(ModelKind::analytic);
  const ModelModes& be = pm.model(ModelKind::beam);
  ASSERT_TRUE(be.available) << be.status;
  ASSERT_TRUE(pm.rayleigh.available) << pm.rayleigh.status;
  // Four uniform steel rods, each pinned at its base joint: m_leg/3 each. The FE rigid-body mass
  // less the platform's is the legs' mass (an independent sum over the elements).
  // The platform's mass is the case's own (modal.platform_mass), not a number typed in here.
  EXPECT_NEAR(pm.rayleigh.added_mass_kg, (be.total_mass - c.modal.platform_mass) / 3,
              1e-9 * be.total_mass);
  for (int j = 0; j < 3; ++j) {
    int i = -1;
    for (std::size_t k = 0; k < be.modes.size(); ++k)
      if (be.modes[k].analytic_pair == j) i = static_cast<int>(k);
    ASSERT_GE(i, 0) << "analytic mode " << j + 1;
    const double fe = be.modes[i].frequency_hz;
    const double rigid = (an.modes[j].frequency_hz - fe) / fe;
    const double ray = (pm.rayleigh.frequency_hz(j) - fe) / fe;
    RecordProperty("rigid_vs_beam_" + std::to_string(j + 1), sci(rigid));
    RecordProperty("rayleigh_vs_beam_" + std::to_string(j + 1), sci(ray));
    // Measured: mode 1 −0.52 %, modes 2 and 3 +2.1 % and +2.5 % (rigid platform: +3.8, +6.5,
    // +9.1 %). Mode 1 meets 1 %; modes 2–3 do not: m_leg/3 is exact for the velocity field
    // (s/L) v of a leg pinned at both ends, but the R and U joints at Zhang's platform pass
    // bending moments, so platform rotations also bend the legs (a cubic shape with more kinetic
    // energy than the linear one) and the lumped estimate stays above the FE. Asserted: mode 1
    // within 1 %, modes 2–3 within 3 % and the correction removing ≥ 2/3 of the rigid gap.
    EXPECT_LT(std::abs(ray), j == 0 ? 0.01 : 0.03) << "mode " << j + 1;
    EXPECT_LT(std::abs(ray), std::abs(rigid) / 3) << "mode " << j + 1;
  }
  for (const ModeResult& m : be.modes) EXPECT_LT(m.relative_residual, 1e-6);
  EXPECT_TRUE(be.sturm.passed);
  EXPECT_EQ(be.sturm.negative, 10);
}

TEST(Modal, StewartDegeneratePairsPairAsOneClusterAtSubspaceMacOneAndSturmCountsMatch) {
  const Case c = load_case(kCases + "stewart_6sps.yaml");
  RunOptions opt;
  opt.models = {true, true, false, false};
  opt.attribution = false;
  const CaseRun run = run_case(c, opt);
  const PoseModal& pm = modal_of(run);
  const ModelModes& an = pm.model(ModelKind::analytic);
  const ModelModes& be = pm.model(ModelKind::beam);
  ASSERT_TRUE(an.available) << an.status;
  ASSERT_TRUE(be.available) << be.status;
  // The symmetric 6-SPS: analytic modes 1–2 and 5–6 are degenerate pairs (split 1.5e-7 and
  // 1.2e-8 by round-off), the beam model's modes 1–2 too; each pair is one cluster.
  ASSERT_EQ(an.clusters.size(), 4u);
  EXPECT_EQ(an.clusters[0].count, 2);
  EXPECT_EQ(an.clusters[3].count, 2);
  ASSERT_GE(be.clusters.size(), 2u);
  const ModeCluster& pair = be.clusters[0];
  EXPECT_EQ(pair.count, 2);
  EXPECT_EQ(pair.analytic_cluster, 0);
  // One subspace against the other: the pair's twists span the analytic pair's plane exactly
  // (principal cosines 1 to round-off), whatever rotation within it Lanczos returned.
  EXPECT_GT(pair.subspace_mac, 0.999);
  EXPECT_NE(be.modes[0].analytic_pair, be.modes[1].analytic_pair);  // not cross-paired
  EXPECT_EQ(be.modes[0].analytic_mac, pair.subspace_mac);
  // Limb modes (platform energy < 0.5) get no pairing and no MAC.
  for (const ModeResult& m : be.modes)
    if (!m.platform_mode) {
      EXPECT_EQ(m.analytic_pair, -1);
      EXPECT_EQ(m.analytic_mac, 0.0);
    }
  // Sturm: 12 modes asked, 12 eigenvalues below σ; relative residuals at round-off (≤ 1.5e-12).
  EXPECT_TRUE(be.sturm.passed);
  EXPECT_EQ(be.sturm.negative, 12);
  EXPECT_EQ(be.sturm.found, 12);
  for (const ModeResult& m : be.modes) EXPECT_LT(m.relative_residual, 1e-10);
  // The subspace MAC is the MAC for single modes: mode 3 against analytic mode 3.
  const MatX& mac = pm.mac_with_analytic[index_of(ModelKind::beam)];
  EXPECT_NEAR(be.clusters[1].subspace_mac, mac(2, 2), 1e-12);
  // The JSON block carries the gates.
  const nlohmann::json j = results_json(run);
  EXPECT_TRUE(j["models"]["beam"]["modal"]["sturm"]["passed"].get<bool>());
  EXPECT_EQ(j["models"]["beam"]["modal"]["clusters"][0]["count"], 2);
  EXPECT_TRUE(j["models"]["analytic"]["modal"]["rayleigh"]["available"].get<bool>());
  EXPECT_TRUE(j["models"]["beam"]["modes"][0].contains("relative_residual"));
}

TEST(Modal, RayleighLegMassOfASegmentedLegIsItsKineticEnergyShareAtTheJoint) {
  // Stewart legs: a 400 mm cylinder at the base and the rod for the rest. With the velocity
  // field (s/L) v each segment [s₁, s₂] adds ρA (s₂³ − s₁³)/(3L²); summed this is m/3 only for a
  // uniform leg. Reference: the same integral by the midpoint rule on 2000 slices per segment
  // (a second algorithm; error O(h²) ~ 1e-7 relative).
  const Case c = load_case(kCases + "stewart_6sps.yaml");
  const Placement pl = solve_pose(c, c.poses[0]);
  double total = 0;
  rayleigh_leg_mass(c, pl, &total);
  double ref = 0;
  for (const PlacedLimb& L : pl.limbs)
    for (const PlacedSegment& sg : L.segments) {
      const double rhoA =
          c.materials.at(sg.spec->material).density * c.sections.at(sg.spec->section).A;
      const double s1 = (sg.start - L.base).dot(L.direction),
                   s2 = (sg.end - L.base).dot(L.direction);
      const int n = 2000;
      for (int k = 0; k < n; ++k) {
        const double s = s1 + (k + 0.5) * (s2 - s1) / n;
        ref += rhoA * (s2 - s1) / n * (s / L.length) * (s / L.length);
      }
    }
  EXPECT_NEAR(total, ref, 1e-6 * ref);
  EXPECT_GT(total, 0.0);
}

TEST(Modal, StewartSolidDegeneratePairSplitByTheMeshIsOneClusterAtSubspaceMacOne) {
  // The solid mesh is not exactly symmetric: its first pair is split by 5.5e-6 and Lanczos
  // returns an arbitrary rotation within it, so mode-by-mode MACs are ~0.64 and cross-paired;
  // as one cluster its subspace equals the analytic pair's (subspace MAC 1.000 measured).
  const Case c = load_case(kCases + "stewart_6sps.yaml");
  RunOptions opt;
  opt.models = {true, false, true, false};
  opt.attribution = false;
  const CaseRun run = run_case(c, opt);
  const PoseModal& pm = modal_of(run);
  const ModelModes& so = pm.model(ModelKind::solid);
  ASSERT_TRUE(so.available) << so.status;
  RecordProperty("sturm_seconds", sci(so.sturm.seconds));
  RecordProperty("solid_seconds", sci(so.seconds));
  ASSERT_FALSE(so.clusters.empty());
  const ModeCluster& pair = so.clusters[0];
  EXPECT_EQ(pair.count, 2);
  EXPECT_EQ(pair.analytic_cluster, 0);
  const double split =
      (so.modes[1].frequency_hz - so.modes[0].frequency_hz) / so.modes[0].frequency_hz;
  RecordProperty("pair_split", sci(split));
  EXPECT_GT(split, 1e-7);  // a genuine split, not round-off: the clustering is what pairs it
  EXPECT_GT(pair.subspace_mac, 0.999);
  EXPECT_NE(so.modes[0].analytic_pair, so.modes[1].analytic_pair);
  // 12 modes asked, 12 eigenvalues of the 1.25e5-dof pencil below σ.
  EXPECT_TRUE(so.sturm.passed);
  EXPECT_EQ(so.sturm.negative, 12);
  // Relative residuals measured 4e-11 … 2.6e-9 (cond(K) of the solid), under the 1e-6 gate.
  for (const ModeResult& m : so.modes) EXPECT_LT(m.relative_residual, 1e-8);
  std::printf("solid: %d dofs, %.2f s (Sturm LDL %.2f s), split %.2e\n", so.n_reduced_dofs,
              so.seconds, so.sturm.seconds, split);
}

namespace {
/// Guyan's reduction of a case's beam model (with the platform mass) onto the platform's six
/// dofs: ω² of eig(K_G, M_G) over the beam FE's ω², minus 1, for the first n modes.
std::vector<double> guyan_vs_beam(const std::string& file, int n) {
  const Case c = load_case(kCases + file);
  const Placement pl = solve_pose(c, c.poses[0]);
  BeamModel bm = build_beam_model(c, pl);
  const int ref = bm.reference_node;
  fem::NodalMass p;
  p.name = "platform";
  p.node = ref;
  p.m = c.modal.platform_mass;
  p.c = pl.T_base_platform.apply(c.modal.platform_com) - bm.model.nodes[ref].x;
  p.J_c = pl.T_base_platform.R * c.modal.platform_inertia * pl.T_base_platform.R.transpose();
  bm.model.add_mass(p);
  fem::ModalOptions o;
  o.n_modes = n;
  o.mechanism.reference_node = ref;
  fem::ModalData d;
  fem::compute_modes(bm.model, o, d);
  const int r0 = d.dofs.first_dof[ref];
  MatX E = MatX::Zero(d.n_reduced_dofs, 6);
  for (int k = 0; k < 6; ++k) {
    const int q = d.reduction.reduced_of_full[r0 + k];
    EXPECT_GE(q, 0) << "the platform dof is a slave";
    if (q < 0) return {};
    E(q, k) = 1;
  }
  const MatX X = d.solver.solve(E);
  const MatX F = E.transpose() * X;
  const MatX KG = F.inverse();
  const MatX Psi = X * KG;
  const MatX MG = Psi.transpose() * (d.M_reduced * Psi);
  const Eigen::GeneralizedSelfAdjointEigenSolver<MatX> g(0.5 * (KG + KG.transpose()),
                                                         0.5 * (MG + MG.transpose()));
  std::vector<double> dev;
  for (int i = 0; i < n; ++i) dev.push_back(std::sqrt(g.eigenvalues()(i) / d.omega2[i]) - 1);
  return dev;
}
}  // namespace

TEST(Modal, ZhangGuyanReductionOnThePlatformSeparatesLegShapeFromLegDynamics) {
  // Why Zhang modes 2–3 miss 1 % with m_leg/3 (docs/known-deviations.md): Guyan's reduction onto
  // the platform's six dofs is the Rayleigh estimate with the legs' exact static shapes (their
  // bending under the moments the R and U joints pass included): K_G = (Eᵀ K⁻¹ E)⁻¹, Ψ = K⁻¹ E K_G,
  // M_G = Ψᵀ M Ψ. Where it meets the FE, the residual gap of the lumped m_leg/3 is the trial
  // field; what Guyan leaves is the legs' own dynamics.
  const std::vector<double> dev = guyan_vs_beam("zhang2018_2rpu2spr_home.yaml", 3);
  ASSERT_EQ(dev.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    RecordProperty("guyan_vs_beam_" + std::to_string(i + 1), sci(dev[i]));
    EXPECT_GE(dev[i], -1e-9);  // a Rayleigh–Ritz estimate bounds the FE eigenvalue from above
    // Measured +6.4e-5, +3.3e-4, +9.1e-4: with the legs' exact static shapes the estimate is
    // within 0.1 %, so the +2.1 / +2.5 % of m_leg/3 on modes 2–3 is its (s/L) trial field.
    EXPECT_LT(dev[i], 1e-3) << "mode " << i + 1;
  }
}

TEST(Modal, StewartGuyanReductionShowsTheLegDynamicsLeftInModeThree) {
  // Stewart mode 3 (112 Hz) sits at 0.68 of the legs' own bending modes (163–165 Hz): no static
  // leg shape, lumped or exact, captures their dynamic amplification. Guyan (exact static
  // shapes) is near the beam FE for the pair 1–2 and leaves mode 3's gap.
  const std::vector<double> dev = guyan_vs_beam("stewart_6sps.yaml", 3);
  ASSERT_EQ(dev.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    RecordProperty("guyan_vs_beam_" + std::to_string(i + 1), sci(dev[i]));
    EXPECT_GE(dev[i], -1e-9);
  }
  // Measured +0.64 % (pair) and +5.41 % (mode 3), the same as the lumped Rayleigh column
  // (+0.66 %, +5.48 %): for S–S legs the (s/L) field is the static shape, and what is left is
  // dynamics.
  EXPECT_NEAR(dev[0], 0.0064, 0.001);
  EXPECT_NEAR(dev[2], 0.054, 0.003);
}
