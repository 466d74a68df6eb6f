#include "crossval/analytic_builder.hpp"

#include <sstream>

#include "core/errors.hpp"

namespace stiffx::crossval {

double shear_factor(const SectionSpec& s, double nu) {
  if (s.kappa > 0) return s.kappa;
  switch (s.shape) {
    case SectionSpec::Shape::circle:
      return 6 * (1 + nu) / (7 + 6 * nu);
    case SectionSpec::Shape::tube: {
      // Cowper 1966, hollow circle with m = d_in/d.
      const double m = s.d_in / s.d, m2 = m * m;
      const double a = 6 * (1 + nu) * (1 + m2) * (1 + m2);
      const double b = (7 + 6 * nu) * (1 + m2) * (1 + m2) + (20 + 12 * nu) * m2;
      return a / b;
    }
    case SectionSpec::Shape::rectangle:
      return 10 * (1 + nu) / (12 + 11 * nu);
    case SectionSpec::Shape::general:
      return 5.0 / 6.0;
  }
  return 5.0 / 6.0;
}

MatX passive_twists(const PlacedJoint& j, const Vec3& ref) {
  std::vector<Twist> cols;
  for (int c = 0; c < 6; ++c) {
    if (!j.free[c]) continue;
    const Vec3 a = j.frame.col(c % 3);
    Twist t;
    if (c < 3) {
      t << a, Vec3::Zero();
    } else {
      // Rotation about the axis through the joint point: velocity of the reference point.
      t << a.cross(ref - j.point), a;
    }
    cols.push_back(t);
  }
  MatX T(6, cols.size());
  for (std::size_t i = 0; i < cols.size(); ++i) T.col(i) = cols[i];
  return T;
}

namespace {

/// Compliance quadratic form of a limb: returns the m×m matrix Wᵀ C W of the wrench basis W.
MatX limb_compliance(const Case& c, const PlacedLimb& l, const MatX& W, const Vec3& P,
                     const AnalyticOptions& opt) {
  const int m = static_cast<int>(W.cols());
  MatX M = MatX::Zero(m, m);
  const Mat3& S = l.section_frame;  // x = leg, y, z = section axes
  for (const auto& seg : l.segments) {
    const auto& sec = c.sections.at(seg.spec->section);
    const auto& mat = c.materials.at(seg.spec->material);
    Vec6 flex;  // [N Vy Vz T My Mz] compliances per unit length
    const double kap = shear_factor(sec, mat.nu);
    const double shear = opt.shear ? 1 / (kap * mat.G * sec.A) : 0;
    flex << 1 / (mat.E * sec.A), shear, shear, 1 / (mat.G * sec.J), 1 / (mat.E * sec.Iy),
        1 / (mat.E * sec.Iz);
    // Internal forces are linear along the segment, so the quadratic energy density is
    // integrated exactly by Simpson's rule.
    const double wts[3] = {1.0 / 6, 4.0 / 6, 1.0 / 6};
    for (int g = 0; g < 3; ++g) {
      const Vec3 s = seg.start + 0.5 * g * (seg.end - seg.start);
      MatX Q(6, m);  // section forces per basis wrench
      for (int a = 0; a < m; ++a) {
        const Vec3 f = W.col(a).head<3>();
        const Vec3 mo = W.col(a).tail<3>() + (P - s).cross(f);
        Q.col(a) << S.transpose() * f, S.transpose() * mo;
      }
      M += wts[g] * seg.length * Q.transpose() * flex.asDiagonal() * Q;
    }
  }
  for (const auto& j : l.joints) {
    Vec6 comp = Vec6::Zero();
    if (opt.joint_springs)
      for (int k = 0; k < 6; ++k)
        if (!j.free[k] && j.spec->springs[k] > 0) comp[k] = 1 / j.spec->springs[k];
    if (j.actuated_component >= 0 && j.actuator_stiffness > 0)
      comp[j.actuated_component] = 1 / j.actuator_stiffness;
    if (comp.isZero()) continue;
    MatX Q(6, m);
    for (int a = 0; a < m; ++a) {
      const Vec3 f = W.col(a).head<3>();
      const Vec3 mo = W.col(a).tail<3>() + (P - j.point).cross(f);
      Q.col(a) << j.frame.transpose() * f, j.frame.transpose() * mo;
    }
    M += Q.transpose() * comp.asDiagonal() * Q;
  }
  return M;
}

}  // namespace

AnalyticResult build_analytic(const Case& c, const Placement& pl, const AnalyticOptions& opt) {
  AnalyticResult res;
  const Vec3 P = pl.reference_point;
  res.jacobian.reference_point = P;
  for (const auto& l : pl.limbs) {
    // Passive twists of the whole limb (the actuators locked).
    std::vector<MatX> parts;
    int n = 0;
    for (const auto& j : l.joints) {
      parts.push_back(passive_twists(j, P));
      n += static_cast<int>(parts.back().cols());
    }
    MatX T(6, n);
    int col = 0;
    for (const auto& p : parts) {
      T.middleCols(col, p.cols()) = p;
      col += static_cast<int>(p.cols());
    }
    // Transmitted wrenches: reciprocal (w·t = 0 in (f; m)·(v; ω) ordering) to every passive
    // twist, i.e. the null space of Tᵀ.
    MatX W;
    if (n == 0) {
      W = MatX::Identity(6, 6);
    } else {
      Eigen::JacobiSVD<MatX> svd(T.transpose(), Eigen::ComputeFullV);
      const auto& s = svd.singularValues();
      int rank = 0;
      for (int i = 0; i < s.size(); ++i)
        if (s[i] > 1e-9 * std::max(1.0, s[0])) ++rank;
      W = svd.matrixV().rightCols(6 - rank);
    }
    // Constraint wrenches are reciprocal to the actuated twists as well.
    MatX Ta = T;
    for (const auto& j : l.joints) {
      if (j.actuated_component < 0) continue;
      PlacedJoint tmp = j;
      tmp.free = {};
      tmp.free[j.actuated_component] = true;
      MatX a = passive_twists(tmp, P);
      MatX Tn(6, Ta.cols() + 1);
      Tn << Ta, a;
      Ta = Tn;
    }
    int n_c = 6;
    if (Ta.cols() > 0) {
      Eigen::JacobiSVD<MatX> svd(Ta.transpose());
      const auto& s = svd.singularValues();
      int rank = 0;
      for (int i = 0; i < s.size(); ++i)
        if (s[i] > 1e-9 * std::max(1.0, s[0])) ++rank;
      n_c = 6 - rank;
    }
    res.n_wrenches.push_back(static_cast<int>(W.cols()));
    res.n_constraints.push_back(n_c);
    res.wrench_bases.push_back(W);
    if (W.cols() == 0) continue;
    const MatX M = limb_compliance(c, l, W, P, opt);
    // Eigen-rows: M = Q Λ Qᵀ gives rows w_i = W q_i with k_i = 1/λ_i, so Σ k_i w_i w_iᵀ =
    // W M⁻¹ Wᵀ in the J^T k J form of analytic::overall_stiffness.
    Eigen::SelfAdjointEigenSolver<MatX> es(M);
    STIFFX_CHECK(es.info() == Eigen::Success && es.eigenvalues().minCoeff() > 0, SolverError,
                 "limb '" << l.spec->name << "': compliance on its wrench system is not positive");
    for (int i = 0; i < M.rows(); ++i) {
      analytic::LimbWrench row;
      Wrench w = W * es.eigenvectors().col(i);
      // Scale to the paper convention: |f| = 1 for a force-type row, else |m| = 1.
      const double fn = w.head<3>().norm();
      const double scale = fn > 1e-9 ? fn : w.tail<3>().norm();
      row.wrench = w / scale;
      row.stiffness = scale * scale / es.eigenvalues()[i];
      row.label = l.spec->name + (fn > 1e-9 ? " force" : " couple");
      // A row does work on the actuated twist iff it carries actuation.
      row.actuation = false;
      for (const auto& j : l.joints) {
        if (j.actuated_component < 0) continue;
        PlacedJoint tmp = j;
        tmp.free = {};
        tmp.free[j.actuated_component] = true;
        if (std::abs(passive_twists(tmp, P).col(0).dot(row.wrench)) > 1e-6) row.actuation = true;
      }
      res.jacobian.rows.push_back(row);
    }
  }
  res.K = analytic::overall_stiffness(res.jacobian);

  // Mechanism check: the transmitted wrenches of all limbs must span R⁶. Moments are scaled by
  // the largest leg length so that the rank test is dimensionless.
  double L = 0;
  for (const auto& l : pl.limbs) L = std::max(L, l.length);
  MatX Ws(6, 0);
  for (const auto& W : res.wrench_bases) {
    MatX n(6, Ws.cols() + W.cols());
    n << Ws, W;
    Ws = n;
  }
  Mat6 S = Mat6::Identity();
  S.bottomRightCorner<3, 3>() *= L;  // twist scaling: (v; ω L)
  Eigen::JacobiSVD<MatX> svd(Ws.transpose() * S.inverse(), Eigen::ComputeFullV);
  const auto& sv = svd.singularValues();
  const int n_sv = static_cast<int>(sv.size());
  if (n_sv < 6 || sv[n_sv - 1] < 1e-9 * sv[0]) {
    // The free platform twist t: every limb follows it with its passive joints (t = T q); the
    // joints with non-zero rate are the ones the motion uses.
    const Twist t = S.inverse() * svd.matrixV().col(5);
    std::ostringstream os;
    os << "mechanism: the platform can move along the twist (v; ω) = (" << t.transpose()
       << ") about the reference point without straining any link; joints that move:";
    for (const auto& l : pl.limbs) {
      std::vector<const PlacedJoint*> owner;
      std::vector<MatX> parts;
      int n = 0;
      for (const auto& j : l.joints) {
        parts.push_back(passive_twists(j, P));
        for (int k = 0; k < parts.back().cols(); ++k) owner.push_back(&j);
        n += static_cast<int>(parts.back().cols());
      }
      if (n == 0) continue;
      MatX T(6, n);
      int col = 0;
      for (const auto& p : parts) {
        T.middleCols(col, p.cols()) = p;
        col += static_cast<int>(p.cols());
      }
      const VecX q = T.completeOrthogonalDecomposition().solve(t);
      std::string last;
      for (int k = 0; k < n; ++k)
        if (std::abs(q[k]) > 1e-6 * q.cwiseAbs().maxCoeff() && owner[k]->spec->name != last) {
          last = owner[k]->spec->name;
          os << " '" << last << "'";
        }
    }
    throw SingularStiffness(os.str());
  }
  return res;
}

}  // namespace stiffx::crossval
