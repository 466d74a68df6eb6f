#include "crossval/convergence.hpp"

#include <algorithm>
#include <cmath>

namespace stiffx::crossval {

ConvergenceEstimate richardson_gci(const double h[3], const double phi[3], double formal_order) {
  // Celik et al. 2008: 1 = finest, 3 = coarsest.
  ConvergenceEstimate e;
  const double h1 = h[2], h2 = h[1], h3 = h[0];
  const double f1 = phi[2], f2 = phi[1], f3 = phi[0];
  e.r21 = h2 / h1;
  e.r32 = h3 / h2;
  const double e21 = f2 - f1, e32 = f3 - f2;
  e.e_a21 = std::abs(e21 / f1);
  if (!(e.r21 > 1 && e.r32 > 1)) {
    e.note = "refinement ratios not > 1";
    return e;
  }
  if (std::abs(e21) <= 1e-12 * std::abs(f1) || std::abs(e32) <= 1e-12 * std::abs(f1)) {
    e.note = "changes at round-off level";
    return e;
  }
  const double ratio = e32 / e21;
  const double s = ratio > 0 ? 1.0 : -1.0;
  double p = std::abs(std::log(std::abs(ratio))) / std::log(e.r21);
  for (int it = 0; it < 200; ++it) {
    const double q = std::log((std::pow(e.r21, p) - s) / (std::pow(e.r32, p) - s));
    const double pn = std::abs(std::log(std::abs(ratio)) + q) / std::log(e.r21);
    if (!std::isfinite(pn)) break;
    const bool done = std::abs(pn - p) < 1e-12 * std::max(1.0, p);
    p = pn;
    if (done) break;
  }
  e.order = p;
  const double rp = std::pow(e.r21, p);
  e.extrapolated = (rp * f1 - f2) / (rp - 1);
  e.p_gci = std::min(p, formal_order);
  e.gci_fine = 1.25 * e.e_a21 / (std::pow(e.r21, e.p_gci) - 1);
  e.valid = s > 0 && std::isfinite(p) && p > 0;
  e.note = s < 0              ? "oscillatory (ε32/ε21 < 0): GCI not reliable"
           : p > formal_order ? "monotone; p above the formal order: coarsest level "
                                "pre-asymptotic, GCI uses the formal order"
                              : "monotone";
  return e;
}

}  // namespace stiffx::crossval
