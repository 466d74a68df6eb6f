#include "analytic/elastic_limb.hpp"

#include "analytic/screw.hpp"
#include "core/errors.hpp"

namespace stiffx::analytic {

Vec6 beam_section_compliance(double E, double G, double A, double Iy, double Iz, double J,
                             double kappa) {
  STIFFX_CHECK(E > 0 && G > 0 && A > 0 && Iy > 0 && Iz > 0 && J > 0, InputError,
               "beam section: E, G, A, Iy, Iz, J must be > 0 (got "
                   << E << ", " << G << ", " << A << ", " << Iy << ", " << Iz << ", " << J << ")");
  const double shear = kappa > 0 ? 1 / (kappa * G * A) : 0;
  Vec6 c;
  c << 1 / (E * A), shear, shear, 1 / (G * J), 1 / (E * Iy), 1 / (E * Iz);
  return c;
}

MatX component_twists(const ElasticJoint& j, const std::array<bool, 6>& components,
                      const Vec3& reference) {
  int n = 0;
  for (bool c : components) n += c ? 1 : 0;
  MatX T(6, n);
  int col = 0;
  for (int c = 0; c < 6; ++c) {
    if (!components[c]) continue;
    const Vec3 a = j.frame.col(c % 3);
    T.col(col++) =
        c < 3 ? translation_twist(a) : twist_about_line(j.point, a, /*pitch=*/0, reference);
  }
  return T;
}

MatX passive_twists(const ElasticJoint& j, const Vec3& reference) {
  return component_twists(j, j.free, reference);
}

Twist actuated_twist(const ElasticJoint& j, const Vec3& reference) {
  STIFFX_CHECK(j.actuated_component >= 0 && j.actuated_component < 6, InputError,
               "joint '" << j.name << "': not actuated (component " << j.actuated_component << ")");
  std::array<bool, 6> one{};
  one[static_cast<std::size_t>(j.actuated_component)] = true;
  return component_twists(j, one, reference).col(0);
}

}  // namespace stiffx::analytic
