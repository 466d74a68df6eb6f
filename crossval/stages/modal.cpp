#include "crossval/stages/modal.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "analytic/rigid_platform_modes.hpp"
#include "core/errors.hpp"
#include "crossval/built_models.hpp"
#include "crossval/stages/models.hpp"
#include "fem/mass_assembly.hpp"
#include "fem/modal.hpp"

namespace stiffx::crossval {
namespace {

/// The node a limb-joint point mass sits on: the outboard node (node_b, toward the platform) of
/// the joint's connector. `joints` lists the placed joint of every connector of `m`.
int joint_mass_node(const Case& c, const PointMassSpec& s, const fem::Model& m,
                    const std::vector<const PlacedJoint*>& joints) {
  STIFFX_CHECK(joints.size() == m.connectors.size(), Error,
               "internal error: " << joints.size() << " placed joints for " << m.connectors.size()
                                  << " connectors");
  const JointSpec* target = &c.limbs[s.limb].joints[s.joint_index];
  for (std::size_t i = 0; i < joints.size(); ++i)
    if (joints[i]->spec == target) return m.connectors[i].node_b;
  throw Error("internal error: point mass '" + s.name + "': the joint " + s.joint +
              " has no connector in the built model");
}

/// The platform and its point masses as fem nodal masses at the reference node; limb-joint point
/// masses at their joints' outboard nodes.
void add_point_masses(const Case& c, const Placement& pl, fem::Model& m, int ref,
                      const std::vector<const PlacedJoint*>& joints) {
  const RigidTransform& T = pl.T_base_platform;
  const Vec3 x_ref = m.nodes[ref].x;
  fem::NodalMass p;
  p.name = "platform";
  p.node = ref;
  p.m = c.modal.platform_mass;
  p.c = T.apply(c.modal.platform_com) - x_ref;
  p.J_c = T.R * c.modal.platform_inertia * T.R.transpose();
  m.add_mass(p);
  for (const PointMassSpec& s : c.modal.point_masses) {
    fem::NodalMass q;
    q.name = s.name;
    q.m = s.mass;
    if (s.on_limb()) {
      q.node = joint_mass_node(c, s, m, joints);  // at the node itself: c = 0
    } else {
      q.node = ref;
      q.c = T.apply(s.x) - x_ref;
    }
    m.add_mass(q);
  }
}

std::string fmt_mass(double kg) {
  std::ostringstream os;
  os << std::setprecision(6) << kg << " kg";
  return os.str();
}

double mac(const Vec6& a, const Vec6& b, const Mat6& W) {
  const double ab = a.dot(W * b), aa = a.dot(W * a), bb = b.dot(W * b);
  return aa > 0 && bb > 0 ? ab * ab / (aa * bb) : 0.0;
}

/// Groups `modes` (ascending) into clusters of neighbours within kClusterTolerance.
std::vector<ModeCluster> cluster_modes(std::vector<ModeResult>& modes) {
  std::vector<ModeCluster> out;
  for (std::size_t i = 0; i < modes.size(); ++i) {
    const bool joins = i > 0 && std::abs(modes[i].omega2 - modes[i - 1].omega2) <=
                                    2 * kClusterTolerance * std::abs(modes[i - 1].omega2);
    if (!joins) out.push_back({static_cast<int>(i), 0, 0, -1, 0, {}});
    ModeCluster& c = out.back();
    ++c.count;
    c.n_platform += modes[i].platform_mode ? 1 : 0;
    modes[i].cluster = static_cast<int>(out.size()) - 1;
  }
  return out;
}

/// The platform twists of a cluster's platform modes as an orthonormal basis in the W inner
/// product: Y = Lᵀ Φ (W = L Lᵀ), then the thin Q of Y's QR (6 × k, Euclidean-orthonormal).
MatX twist_basis(const std::vector<ModeResult>& modes, const ModeCluster& c, const Mat6& W) {
  const Eigen::LLT<Mat6> llt(W);
  MatX Y(6, c.n_platform);
  int k = 0;
  for (int i = c.first; i < c.first + c.count; ++i)
    if (modes[i].platform_mode) Y.col(k++) = llt.matrixU() * modes[i].platform_twist;
  const Eigen::HouseholderQR<MatX> qr(Y);
  return qr.householderQ() * MatX::Identity(6, c.n_platform);
}

/// The cosines of the principal angles between two clusters' twist subspaces, descending.
VecX principal_cosines(const MatX& Qa, const MatX& Qb) {
  return Eigen::JacobiSVD<MatX>(Qa.transpose() * Qb).singularValues();
}

/// Pairs an FE model's clusters with the analytic clusters by the subspace MAC, then each FE
/// platform mode with one analytic mode of the paired cluster (greedy on the mode MAC, distinct
/// where the cluster sizes allow). Limb modes stay unpaired.
void pair_clusters(ModelModes& fe, const ModelModes& an, const MatX& mode_mac, const Mat6& W) {
  std::vector<MatX> an_basis;
  for (const ModeCluster& b : an.clusters) an_basis.push_back(twist_basis(an.modes, b, W));
  for (ModeCluster& a : fe.clusters) {
    if (a.n_platform == 0) continue;
    const MatX Qa = twist_basis(fe.modes, a, W);
    for (std::size_t b = 0; b < an.clusters.size(); ++b) {
      const VecX cs = principal_cosines(Qa, an_basis[b]);
      const double smac = cs.size() > 0 ? cs(cs.size() - 1) * cs(cs.size() - 1) : 0.0;
      if (a.analytic_cluster < 0 || smac > a.subspace_mac) {
        a.analytic_cluster = static_cast<int>(b);
        a.subspace_mac = smac;
        a.cosines.assign(cs.data(), cs.data() + cs.size());
      }
    }
    const ModeCluster& b = an.clusters[a.analytic_cluster];
    std::vector<bool> taken(b.count, false);
    std::vector<bool> done(a.count, false);
    for (int round = 0; round < a.count; ++round) {
      int bi = -1, bj = -1;
      for (int i = 0; i < a.count; ++i)
        for (int j = 0; j < b.count; ++j) {
          const int fi = a.first + i, aj = b.first + j;
          if (done[i] || !fe.modes[fi].platform_mode) continue;
          const bool free_j = !taken[j] || std::count(taken.begin(), taken.end(), false) == 0;
          if (free_j && (bi < 0 || mode_mac(fi, aj) > mode_mac(a.first + bi, b.first + bj)))
            bi = i, bj = j;
        }
      if (bi < 0) break;
      done[bi] = taken[bj] = true;
      fe.modes[a.first + bi].analytic_pair = b.first + bj;
      fe.modes[a.first + bi].analytic_mac = a.subspace_mac;
    }
  }
}

ModelModes fe_modes(const Case& c, const Placement& pl, const fem::Model& built, int ref,
                    const std::vector<const PlacedJoint*>& joints, const Mat6& Mp, int n_modes) {
  ModelModes out;
  const double t0 = wall_seconds();
  try {
    fem::Model m = built;
    add_point_masses(c, pl, m, ref, joints);
    fem::ModalOptions o;
    o.n_modes = n_modes;
    o.mechanism.reference_node = ref;
    fem::ModalData d;
    fem::compute_modes(m, o, d);
    const Vec3 x_ref = m.nodes[ref].x;
    const MatX eff = fem::effective_modal_masses(m, d, x_ref);
    const Mat6 Mrb = fem::rigid_body_mass(m, d.dofs, d.M_full, x_ref);
    out.total_mass = Mrb(0, 0);
    const int r0 = d.dofs.first_dof[ref];
    for (int i = 0; i < n_modes; ++i) {
      ModeResult mr;
      mr.omega2 = d.omega2[i];
      mr.frequency_hz = d.frequency_hz[i];
      mr.platform_twist = d.shapes.col(i).segment<6>(r0);
      mr.effective_mass = eff.row(i).transpose();
      mr.residual = d.residual[i];
      mr.relative_residual = d.relative_residual[i];
      mr.platform_energy = mr.platform_twist.dot(Mp * mr.platform_twist);
      mr.platform_mode = mr.platform_energy >= kPlatformEnergyFloor;
      out.modes.push_back(mr);
    }
    out.sturm = {d.sturm.computed,
                 d.sturm.sigma,
                 d.sturm.negative,
                 d.sturm.found,
                 d.sturm.cut_cluster_partners,
                 d.sturm.passed(),
                 d.sturm.seconds};
    out.n_reduced_dofs = d.n_reduced_dofs;
    out.shapes = d.shapes;  // the masses add no node: the built model's dof numbering
    out.condensed = d.dense_condensation;
    out.available = true;
  } catch (const Error& e) {
    out.available = false;
    out.status = e.what();
  }
  out.seconds = wall_seconds() - t0;
  return out;
}

/// The analytic modes re-solved with the legs' Rayleigh mass, each paired with the rigid-platform
/// mode of best MAC.
RayleighEstimate rayleigh_estimate(const Case& c, const PoseRun& pose, const ModelModes& an,
                                   const Mat6& Mp) {
  RayleighEstimate out;
  try {
    out.added_mass = rayleigh_leg_mass(c, pose.placement, &out.added_mass_kg);
    const Mat6 M = Mp + out.added_mass;
    const analytic::RigidPlatformModes r =
        analytic::compute_rigid_platform_modes(pose.analytic->K, M);
    for (int j = 0; j < 6; ++j) {
      int best = 0;
      for (int i = 1; i < 6; ++i)
        if (mac(r.twists.col(i), an.modes[j].platform_twist, M) >
            mac(r.twists.col(best), an.modes[j].platform_twist, M))
          best = i;
      out.frequency_hz(j) = r.frequency_hz(best);
      out.omega2(j) = r.omega2(best);
    }
    out.available = true;
  } catch (const Error& e) {
    out.status = e.what();
  }
  return out;
}

}  // namespace

Mat6 rayleigh_leg_mass(const Case& c, const Placement& pl, double* total_kg) {
  Mat6 dM = Mat6::Zero();
  double total = 0;
  for (const PlacedLimb& L : pl.limbs) {
    // Velocity (s/L) v along the leg (s from the base joint): ½ ∫ ρA (s/L)² v² ds = ½ m_eff v².
    double m_eff = 0;
    for (const PlacedSegment& sg : L.segments) {
      const double rhoA =
          c.materials.at(sg.spec->material).density * c.sections.at(sg.spec->section).A;
      const double s1 = (sg.start - L.base).dot(L.direction);
      const double s2 = (sg.end - L.base).dot(L.direction);
      m_eff += rhoA * (s2 * s2 * s2 - s1 * s1 * s1) / (3 * L.length * L.length);
    }
    for (const PointMassSpec& s : c.modal.point_masses)
      if (s.on_limb() && &c.limbs[s.limb] == L.spec) {
        const double r = (L.joints[s.joint_index].point - L.base).dot(L.direction) / L.length;
        m_eff += s.mass * r * r;
      }
    dM += analytic::rigid_body_mass_about(m_eff, L.platform, Mat3::Zero(), pl.reference_point);
    total += m_eff;
  }
  if (total_kg != nullptr) *total_kg = total;
  return dM;
}

int modal_mode_count(const Case& c, const RunOptions& opt) {
  return opt.modes >= 0 ? opt.modes : c.modal.modes;
}

Mat6 platform_mass_matrix(const Case& c, const Placement& pl) {
  const RigidTransform& T = pl.T_base_platform;
  Mat6 M = analytic::rigid_body_mass_about(c.modal.platform_mass, T.apply(c.modal.platform_com),
                                           T.R * c.modal.platform_inertia * T.R.transpose(),
                                           pl.reference_point);
  for (const PointMassSpec& s : c.modal.point_masses)  // limb-joint masses: FE models only
    if (!s.on_limb())
      M += analytic::rigid_body_mass_about(s.mass, T.apply(s.x), Mat3::Zero(), pl.reference_point);
  return M;
}

void compute_modal(const Case& c, const RunOptions& opt, PoseRun& pose) {
  const int n = modal_mode_count(c, opt);
  if (n <= 0) return;
  STIFFX_CHECK(c.modal.platform_mass > 0, InputError,
               "case '" << c.name << "': " << n << " modes asked but the case gives no platform "
                        << "mass (a modal: block with platform: {mass, inertia}); a modal run "
                        << "without mass is refused, never given zeros");
  opt.report("modal: " + std::to_string(n) + " modes");
  auto pm = std::make_shared<PoseModal>();
  pm->n_modes = n;
  pm->platform_mass = platform_mass_matrix(c, pose.placement);
  pm->mass_source = c.modal.source;
  for (const PointMassSpec& s : c.modal.point_masses)
    if (s.on_limb()) {
      pm->limb_point_masses.push_back(s.name + " at " + s.joint + ": " + fmt_mass(s.mass));
      pm->limb_point_mass += s.mass;
    }
  const Mat6& Mp = pm->platform_mass;

  ModelModes& an = pm->model(ModelKind::analytic);
  if (pose.analytic && pose.model(ModelKind::analytic).available()) {
    try {
      const analytic::RigidPlatformModes r =
          analytic::compute_rigid_platform_modes(pose.analytic->K, Mp);
      for (int i = 0; i < 6; ++i) {
        ModeResult mr;
        mr.omega2 = r.omega2(i);
        mr.frequency_hz = r.frequency_hz(i);
        mr.platform_twist = r.twists.col(i);
        // About the reference point, the rigid platform alone: (φᵀ M_p e_j)².
        mr.effective_mass = (Mp * mr.platform_twist).cwiseAbs2();
        mr.analytic_pair = i;
        mr.analytic_mac = 1;
        an.modes.push_back(mr);
      }
      an.total_mass = Mp(0, 0);
      an.available = true;
    } catch (const Error& e) {
      an.status = e.what();
    }
  } else {
    an.status = "the analytic model is not available at this pose";
  }

  if (pose.beam_model)
    pm->model(ModelKind::beam) =
        fe_modes(c, pose.placement, pose.beam_model->model, pose.beam_model->reference_node,
                 pose.beam_model->connector_joints, Mp, n);
  else
    pm->model(ModelKind::beam).status = "the beam model was not built";
  if (pose.solid_model)
    pm->model(ModelKind::solid) =
        fe_modes(c, pose.placement, pose.solid_model->model, pose.solid_model->reference_node,
                 pose.solid_model->connector_joints, Mp, n);
  else
    pm->model(ModelKind::solid).status = "the solid model was not built";
  pm->model(ModelKind::paper_method).status = "a paper's method has no mass";
  pm->model(ModelKind::paper_matrix).status = "a printed stiffness matrix has no mass";

  if (an.available) an.clusters = cluster_modes(an.modes);
  if (an.available) pm->rayleigh = rayleigh_estimate(c, pose, an, Mp);
  // MAC pairing with the analytic modes by the platform twist, cluster by cluster.
  for (ModelKind k : {ModelKind::beam, ModelKind::solid}) {
    ModelModes& mm = pm->model(k);
    if (!mm.available) continue;
    mm.clusters = cluster_modes(mm.modes);
    if (!an.available) continue;
    MatX& M = pm->mac_with_analytic[index_of(k)];
    M.resize(static_cast<int>(mm.modes.size()), 6);
    for (std::size_t i = 0; i < mm.modes.size(); ++i)
      for (int j = 0; j < 6; ++j)
        M(i, j) = mac(mm.modes[i].platform_twist, an.modes[j].platform_twist, Mp);
    pair_clusters(mm, an, M, Mp);
  }
  pose.modal = pm;
}

}  // namespace stiffx::crossval
