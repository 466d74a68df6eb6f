#include "fem/condensation.hpp"

#include <chrono>
#include <utility>

#include "core/errors.hpp"
#include "core/spatial.hpp"

namespace stiffx::fem {

CondensedBody condense_two_node_body(Model body, int node_a, int node_b,
                                     const CondensationOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  const int n_nodes = static_cast<int>(body.nodes.size());
  STIFFX_CHECK(node_a >= 0 && node_a < n_nodes && node_b >= 0 && node_b < n_nodes &&
                   node_a != node_b && body.nodes[node_a].n_dofs == 6 &&
                   body.nodes[node_b].n_dofs == 6,
               InputError,
               "condensation: nodes " << node_a << " and " << node_b
                                      << " must be two distinct 6-DOF nodes of the body");
  STIFFX_CHECK(body.supports.empty(), InputError,
               "condensation: the body has supports; it must be free (node a is clamped here)");
  const Vec3 r_ab = body.nodes[node_b].x - body.nodes[node_a].x;
  // Clamp a through a rigid connector to a clamped ground node: works whether a is an
  // independent node (RBE2 master) or a slave of its face (RBE3).
  const int ground = body.add_node(body.nodes[node_a].x);
  body.add_clamp("condensation.ground", ground);
  body.add_connector(Connector::fixed("condensation.clamp", ground, node_a));

  PlatformStiffnessData data;
  MatX F = MatX::Zero(0, 0);
  {
    const DofMap dofs = build_dof_map(body);
    F = MatX::Zero(dofs.n_dofs, 6);
    for (int i = 0; i < 6; ++i) F(dofs.first_dof[node_b] + i, i) = 1.0;
  }
  PlatformStiffnessOptions so = options.solve;
  so.twist_path = false;
  const MatX U = compute_static_response(body, F, so, data);
  CondensedBody out;
  out.n_full_dofs = data.n_full_dofs;
  out.n_reduced_dofs = data.n_reduced_dofs;
  out.backward_error = data.residual;
  Mat6 C = U.middleRows(data.dofs.first_dof[node_b], 6);
  const double asym = relative_asymmetry(C);
  STIFFX_CHECK(
      asym <= options.symmetry_tolerance, SolverError,
      "condensation: the end compliance is not symmetric (relative asymmetry " << asym << ")");
  C = 0.5 * (C + C.transpose()).eval();
  Eigen::LLT<Mat6> llt(C);
  STIFFX_CHECK(llt.info() == Eigen::Success, SolverError,
               "condensation: the end compliance is not positive definite");
  out.C_cantilever = C;
  out.K_cantilever = llt.solve(Mat6::Identity());
  out.K_cantilever = 0.5 * (out.K_cantilever + out.K_cantilever.transpose()).eval();
  out.K = two_node_stiffness_from_cantilever(out.K_cantilever, r_ab);
  out.rigid_body = check_rigid_body_modes(out.K, r_ab.norm(), options.zero_mode_tolerance);
  STIFFX_CHECK(out.rigid_body.n_zero_modes == 6 && out.rigid_body.smallest_nonzero > 0, SolverError,
               "condensation: the condensed stiffness has "
                   << out.rigid_body.n_zero_modes
                   << " zero modes (expected the 6 rigid-body motions), smallest eigenvalue "
                   << out.rigid_body.smallest_ratio << " of the largest");
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace stiffx::fem
