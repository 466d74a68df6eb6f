// stiffx_bench_beam — timings of the beam FE pipeline on a ~1e5-dof space frame.
//
// Description: builds a space-frame lattice of Timoshenko beams (nx × ny × nz nodes, 0.1 m
// spacing, beams along x, y and z), clamps its bottom layer and ties its top layer to a rigid
// platform node (RBE2). Then, in one run:
//   1. assembly of the full stiffness (triplets → CSC) and the elimination Tᵀ K T;
//   2. CHOLMOD supernodal: analyze, factorize, solve 6 unit wrenches in one call;
//   3. Eigen SimplicialLDLT on the same reduced matrix and right-hand sides;
//      the ratio of the two and the agreement of their solutions;
//   4. a pose sweep (the lattice sheared by a different angle per pose): compute_platform_stiffness
//      with one workspace (analysis reused, refactor only) against a fresh workspace per pose.
// Sample runs:  stiffx_bench_beam              (tower 6 × 6 × 470 nodes, 101 520 dofs)
//               stiffx_bench_beam --cube       (cube 26 × 26 × 25 nodes, 101 400 dofs)
//               stiffx_bench_beam NX NY NZ [--no-eigen] [--poses N]
// Expected result: a table of seconds; CHOLMOD and Eigen solutions agree to ~1e-10.
#include <Eigen/SparseCholesky>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <exception>
#include <string>

#include "core/errors.hpp"
#include "fem/assembly.hpp"
#include "fem/cholmod_solver.hpp"
#include "fem/constraints.hpp"
#include "fem/platform_stiffness.hpp"

using namespace stiffx;
using namespace stiffx::fem;
using Clock = std::chrono::steady_clock;

namespace {
double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}
/// Process CPU seconds (all threads): reported beside wall time because a shared machine can
/// starve the run; OpenBLAS worker threads that spin are counted too.
double cpu_now() {
  return static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
}

struct Lattice {
  Model model;
  int ref = -1;
};

/// Lattice sheared in x by `shear` (x += shear · z): changes every beam's orientation, not the
/// topology (a stand-in for a pose change).
Lattice make_lattice(int nx, int ny, int nz, double shear) {
  Lattice l;
  Model& m = l.model;
  const double h = 0.1;
  m.add_material(Material::from_E_nu("steel", 210e9, 0.3, 7850));
  m.add_section(Section::tube(0.02, 0.016, 0.3));
  auto id = [&](int i, int j, int k) { return (k * ny + j) * nx + i; };
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) m.add_node(Vec3(i * h + shear * k * h, j * h, k * h));
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        if (i + 1 < nx) m.add_beam(id(i, j, k), id(i + 1, j, k), 0, 0, Vec3::UnitZ());
        if (j + 1 < ny) m.add_beam(id(i, j, k), id(i, j + 1, k), 0, 0, Vec3::UnitZ());
        if (k + 1 < nz) m.add_beam(id(i, j, k), id(i, j, k + 1), 0, 0, Vec3::UnitX());
      }
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) m.add_clamp("ground", id(i, j, 0));
  l.ref = m.add_node(Vec3((nx - 1) * h / 2 + shear * (nz - 1) * h, (ny - 1) * h / 2, nz * h));
  RigidCoupling top{"platform", l.ref, {}};
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) top.nodes.push_back(id(i, j, nz - 1));
  m.add_rigid_coupling(top);
  return l;
}
}  // namespace

int main(int argc, char** argv) {
  int nx = 6, ny = 6, nz = 470, n_poses = 3;
  bool eigen = true;
  std::vector<int> dims;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--cube") {
      dims = {26, 26, 25};
    } else if (a == "--no-eigen") {
      eigen = false;
    } else if (a == "--poses" && i + 1 < argc) {
      n_poses = std::atoi(argv[++i]);
    } else {
      dims.push_back(std::atoi(a.c_str()));
    }
  }
  if (!dims.empty()) {
    if (dims.size() != 3 || dims[0] < 2 || dims[1] < 2 || dims[2] < 2) {
      std::fprintf(stderr, "usage: %s [--cube | NX NY NZ] [--no-eigen] [--poses N]\n", argv[0]);
      return 2;
    }
    nx = dims[0];
    ny = dims[1];
    nz = dims[2];
  }
  try {
    const Lattice l = make_lattice(nx, ny, nz, 0.0);
    const Model& m = l.model;
    std::printf("lattice %d x %d x %d nodes: %zu beams, %zu nodes\n", nx, ny, nz, m.beams.size(),
                m.nodes.size());

    auto t0 = Clock::now();
    const DofMap dofs = build_dof_map(m);
    const SparseMatrix K_full = assemble_stiffness(m, dofs);
    const double t_assemble = since(t0);
    t0 = Clock::now();
    const ConstraintSet set = build_model_constraints(m, dofs);
    const Reduction red = build_reduction(set);
    const SparseMatrix K = reduce_matrix(red, K_full);
    const double t_reduce = since(t0);
    MatX F_full = MatX::Zero(dofs.n_dofs, 6);
    for (int i = 0; i < 6; ++i) F_full(dofs.first_dof[l.ref] + i, i) = 1.0;
    const MatX F = red.T.transpose() * F_full;
    std::printf("dofs: %d full, %d reduced; nnz(K reduced) = %ld\n", red.n_full, red.n_reduced,
                static_cast<long>(K.nonZeros()));
    std::printf("assembly: %.3f s (%.0f beams/s)   constraints + Tᵀ K T: %.3f s\n", t_assemble,
                m.beams.size() / t_assemble, t_reduce);

    CholmodSolver chol;
    double cpu0 = cpu_now();
    t0 = Clock::now();
    chol.analyze(K);
    const double c_an = since(t0);
    t0 = Clock::now();
    chol.factorize(K);
    const double c_fa = since(t0);
    t0 = Clock::now();
    const MatX X = chol.solve(F);
    const double c_so = since(t0);
    const double c_cpu = cpu_now() - cpu0;
    const CholmodStats& st = chol.stats();
    std::printf(
        "CHOLMOD (%s, %s): analyze %.3f s, factorize %.3f s, solve(6 rhs) %.3f s, "
        "total %.3f s (CPU %.3f s); nnz(L) = %.3e, %.3e flop, %.2f GFLOP/s\n",
        st.supernodal ? "supernodal" : "simplicial", st.ordering.c_str(), c_an, c_fa, c_so,
        c_an + c_fa + c_so, c_cpu, st.nnz_L, st.flops, st.flops / c_fa * 1e-9);

    if (eigen) {
      Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower> ldlt;
      cpu0 = cpu_now();
      t0 = Clock::now();
      ldlt.analyzePattern(K);
      const double e_an = since(t0);
      t0 = Clock::now();
      ldlt.factorize(K);
      const double e_fa = since(t0);
      if (ldlt.info() != Eigen::Success) throw SolverError("Eigen SimplicialLDLT failed");
      t0 = Clock::now();
      const MatX Y = ldlt.solve(F);
      const double e_so = since(t0);
      const double e_cpu = cpu_now() - cpu0;
      const double e_total = e_an + e_fa + e_so, c_total = c_an + c_fa + c_so;
      std::printf(
          "Eigen SimplicialLDLT: analyze %.3f s, factorize %.3f s, solve(6 rhs) %.3f s, "
          "total %.3f s (CPU %.3f s)\n",
          e_an, e_fa, e_so, e_total, e_cpu);
      std::printf(
          "ratio Eigen / CHOLMOD: factorize %.1fx, analyze+factorize+solve %.1fx wall, %.1fx "
          "CPU; max |X_eigen - X_cholmod| / max |X| = %.2e\n",
          e_fa / c_fa, e_total / c_total, e_cpu / c_cpu,
          (Y - X).cwiseAbs().maxCoeff() / X.cwiseAbs().maxCoeff());
    }

    // Pose sweep through the public pipeline.
    PlatformStiffnessOptions opt;
    opt.twist_path = false;
    double reuse = 0, fresh = 0, reuse_an = 0, fresh_an = 0;
    PlatformStiffnessData keep;
    double max_dk = 0;
    for (int p = 0; p < n_poses; ++p) {
      const Lattice lp = make_lattice(nx, ny, nz, 0.05 * p);
      t0 = Clock::now();
      compute_platform_stiffness(lp.model, lp.ref, opt, keep);
      const double t_keep = since(t0);
      PlatformStiffnessData once;
      t0 = Clock::now();
      compute_platform_stiffness(lp.model, lp.ref, opt, once);
      const double t_once = since(t0);
      if (p > 0) {  // pose 0 analyzes in both
        reuse += t_keep;
        fresh += t_once;
        reuse_an += keep.seconds.analyze;
        fresh_an += once.seconds.analyze;
      }
      max_dk =
          std::max(max_dk, (keep.K - once.K).cwiseAbs().maxCoeff() / once.K.cwiseAbs().maxCoeff());
      std::printf(
          "pose %d: reused analysis %s, %.3f s (diagnose %.3f, pattern %.3f, assemble %.3f, "
          "analyze %.3f, factorize %.3f, solve %.3f); fresh workspace %.3f s\n",
          p, keep.reused_analysis ? "yes" : "no ", t_keep, keep.seconds.diagnose,
          keep.seconds.pattern, keep.seconds.assemble, keep.seconds.analyze, keep.seconds.factorize,
          keep.seconds.solve, t_once);
    }
    if (n_poses > 1)
      std::printf(
          "pose sweep (%d poses after the first): reuse %.3f s vs fresh %.3f s "
          "(saves %.0f%%; analyze %.3f s vs %.3f s); max |ΔK|/|K| = %.1e\n",
          n_poses - 1, reuse, fresh, 100 * (1 - reuse / fresh), reuse_an, fresh_an, max_dk);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "stiffx_bench_beam: %s\n", e.what());
    return 2;
  }
}
