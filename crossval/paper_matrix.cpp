#include "crossval/paper_matrix.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>

#include "core/errors.hpp"

namespace stiffx::crossval {
namespace {

// Uniform in [0, 1) from 53 bits of a 64-bit Mersenne twister: the engine's sequence is fixed
// by the C++ standard, unlike std::uniform_real_distribution's, so the band is portable.
double unit_uniform(std::mt19937_64& g) {
  return static_cast<double>(g() >> 11) * 0x1.0p-53;
}

bool positive_definite(const Mat6& K) {
  return Eigen::LLT<Mat6>(K).info() == Eigen::Success;
}

std::array<double, 8> components(const Twist& d) {
  std::array<double, 8> v{};
  for (int i = 0; i < 6; ++i) v[static_cast<std::size_t>(i)] = d[i];
  v[6] = d.head<3>().norm();
  v[7] = d.tail<3>().norm();
  return v;
}

}  // namespace

PaperMatrixAnalysis analyse_paper_matrix(const PaperMatrixSpec& spec, const Wrench& load) {
  PaperMatrixAnalysis a;
  a.present = true;
  const Mat6& K = spec.K;
  const Mat6 Ks = 0.5 * (K + K.transpose());
  a.eigenvalues = Eigen::SelfAdjointEigenSolver<Mat6>(Ks, Eigen::EigenvaluesOnly).eigenvalues();
  for (int k = 1; k <= 6; ++k) a.leading_minors[k - 1] = K.topLeftCorner(k, k).determinant();
  a.positive_definite = (a.leading_minors.array() > 0).all();
  const Eigen::FullPivLU<Mat6> lu(K);
  if (!lu.isInvertible())
    throw SolverError("the printed matrix '" + spec.name + "' (" + spec.where +
                      ") is singular: no deflection solves it");
  a.deflection = lu.solve(load);

  // The band: each independent entry (upper triangle with the diagonal) drawn within ±½ of
  // its print resolution, mirrored, so every draw is a matrix the print could have come from.
  a.samples = spec.samples;
  std::mt19937_64 g(20201231u);
  std::array<std::vector<double>, 8> draws;
  for (auto& d : draws) d.reserve(static_cast<std::size_t>(spec.samples));
  int indefinite = 0;
  for (int s = 0; s < spec.samples; ++s) {
    Mat6 Kd = K;
    for (int i = 0; i < 6; ++i)
      for (int j = i; j < 6; ++j) {
        const double e = (unit_uniform(g) - 0.5) * spec.resolution;
        Kd(i, j) += e;
        if (j != i) Kd(j, i) += e;
      }
    if (!positive_definite(Kd)) ++indefinite;
    const auto v = components(Eigen::PartialPivLU<Mat6>(Kd).solve(load));
    for (std::size_t k = 0; k < 8; ++k) draws[k].push_back(v[k]);
  }
  a.share_indefinite = static_cast<double>(indefinite) / spec.samples;
  const double points[3] = {0.05, 0.50, 0.95};
  for (std::size_t k = 0; k < 8; ++k) {
    std::sort(draws[k].begin(), draws[k].end());
    for (std::size_t p = 0; p < 3; ++p) {
      const auto rank = static_cast<std::size_t>(
          std::floor(points[p] * static_cast<double>(draws[k].size() - 1) + 0.5));
      a.band[p][k] = draws[k][rank];
    }
  }
  return a;
}

}  // namespace stiffx::crossval
