// The `materials` and `sections` blocks (docs/case-format.md, "Top level" and "Sections").
#include <cmath>

#include "core/section.hpp"
#include "crossval/schema/blocks.hpp"
#include "crossval/schema/limits.hpp"

namespace stiffx::crossval::schema {

namespace {

const std::string kSize = range_bound(kMinSectionSize, kMaxLength, "m");
const std::string kModulus = range_bound(kMinModulus, kMaxModulus, "Pa");

KeyDecl size_key(const char* name, const char* doc) {
  return {name, ValueType::number, Need::required, "length", kSize, doc};
}
KeyDecl shape_key(const char* shape) {
  return {
      "shape", ValueType::choice, Need::required, "", shape, "circle, tube, rectangle or general"};
}
KeyDecl kappa_key() {
  return {"kappa",        ValueType::number,
          Need::optional, "-",
          "[0.001, 1]",   "shear factor; default Cowper's for the shape and the material's nu"};
}

}  // namespace

const BlockDecl& material_block() {
  static const BlockDecl b{
      "materials.<name>",
      "An isotropic linear elastic material: E and exactly one of G and nu.",
      {{"E", ValueType::number, Need::required, "modulus", kModulus, "Young's modulus"},
       {"G", ValueType::number, Need::conditional, "modulus", kModulus + ", G > E/3",
        "shear modulus (or nu)"},
       {"nu", ValueType::number, Need::conditional, "-", "(-1, 0.5)", "Poisson's ratio (or G)"},
       {"density", ValueType::number, Need::optional, "kg/m^3",
        range_bound(kMinDensity, kMaxDensity, "kg/m^3"), "mass density (link masses of modes)"}}};
  return b;
}

const BlockDecl& circle_section_block() {
  static const BlockDecl b{"sections.<name> (circle)",
                           "A solid round section.",
                           {shape_key("circle"), size_key("d", "diameter"), kappa_key()}};
  return b;
}

const BlockDecl& tube_section_block() {
  static const BlockDecl b{"sections.<name> (tube)",
                           "A round tube.",
                           {shape_key("tube"),
                            size_key("d", "outer diameter"),
                            {"d_in", ValueType::number, Need::required, "length",
                             kSize + ", d_in < d", "inner diameter"},
                            kappa_key()}};
  return b;
}

const BlockDecl& rectangle_section_block() {
  static const BlockDecl b{"sections.<name> (rectangle)",
                           "A solid rectangle; b along the section y axis, h along z.",
                           {shape_key("rectangle"), size_key("b", "width along the section y axis"),
                            size_key("h", "height along the section z axis"), kappa_key()}};
  return b;
}

const BlockDecl& general_section_block() {
  const std::string a =
      range_bound(kMinSectionSize * kMinSectionSize, kMaxLength * kMaxLength, "m^2");
  const std::string i4 = range_bound(std::pow(kMinSectionSize, 4), std::pow(kMaxLength, 4), "m^4");
  static const BlockDecl b{
      "sections.<name> (general)",
      "Section constants only: the solid model has no shape to mesh and is unavailable.",
      {shape_key("general"),
       {"A", ValueType::number, Need::required, "length^2", a, "area"},
       {"Iy", ValueType::number, Need::required, "length^4", i4, "second moment about y"},
       {"Iz", ValueType::number, Need::required, "length^4", i4, "second moment about z"},
       {"J", ValueType::number, Need::required, "length^4", i4, "torsion constant"},
       kappa_key()}};
  return b;
}

MaterialSpec parse_material(const Field& f, const std::string& name, const Units& u) {
  f.keys(material_block());
  MaterialSpec m;
  m.name = name;
  m.E = f["E"].in_range(u.modulus, kMinModulus, kMaxModulus, "Pa");
  if (f.has("G") && f.has("nu")) f.fail("give either G or nu, not both");
  if (f.has("G")) {
    m.G = f["G"].in_range(u.modulus, kMinModulus, kMaxModulus, "Pa");
    m.nu = m.E / (2 * m.G) - 1;
    if (!(m.nu > -1 && m.nu < 0.5))
      f["G"].fail(
          "expected G > E/3 (Poisson's ratio E/(2G) - 1 below 0.5), found "
          "nu = " +
          g(m.nu));
  } else if (f.has("nu")) {
    m.nu = f["nu"].num();
    if (!(m.nu > -1 && m.nu < 0.5)) f["nu"].fail("expected -1 < nu < 0.5");
    m.G = m.E / (2 * (1 + m.nu));
  } else {
    f.fail("missing required key 'G' or 'nu'");
  }
  if (f.has("density")) m.density = f["density"].in_range(1, kMinDensity, kMaxDensity, "kg/m^3");
  return m;
}

namespace {

void parse_round(const Field& f, const Units& u, SectionSpec& s) {
  const double L = u.length;
  s.d = f["d"].in_range(L, kMinSectionSize, kMaxLength, "m");
  if (s.shape == SectionShape::tube) {
    s.d_in = f["d_in"].in_range(L, kMinSectionSize, kMaxLength, "m");
    if (s.d_in >= s.d) f["d_in"].fail("expected d_in < d");
  }
  // The circle's own expressions (not the tube's with d_in = 0): the same bits as before the
  // schema was split, so results stay byte-identical.
  if (s.shape == SectionShape::tube) {
    s.A = kPi * (s.d * s.d - s.d_in * s.d_in) / 4;
    s.Iy = s.Iz = kPi * (std::pow(s.d, 4) - std::pow(s.d_in, 4)) / 64;
  } else {
    s.A = kPi * s.d * s.d / 4;
    s.Iy = s.Iz = kPi * std::pow(s.d, 4) / 64;
  }
  s.J = 2 * s.Iy;
}

void parse_rectangle(const Field& f, const Units& u, SectionSpec& s) {
  const double L = u.length;
  s.b = f["b"].in_range(L, kMinSectionSize, kMaxLength, "m");
  s.h = f["h"].in_range(L, kMinSectionSize, kMaxLength, "m");
  s.A = s.b * s.h;
  s.Iy = s.b * std::pow(s.h, 3) / 12;
  s.Iz = s.h * std::pow(s.b, 3) / 12;
  // Saint-Venant torsion constant of a rectangle (Roark, series truncated; <0.5% error).
  const double a = std::max(s.b, s.h), c = std::min(s.b, s.h);
  s.J = a * std::pow(c, 3) * (1.0 / 3 - 0.21 * c / a * (1 - std::pow(c / a, 4) / 12));
}

void parse_general(const Field& f, const Units& u, SectionSpec& s) {
  const double L = u.length;
  // The square and fourth power of the section size bounds.
  s.A = f["A"].in_range(L * L, kMinSectionSize * kMinSectionSize, kMaxLength * kMaxLength, "m^2");
  const double lo4 = std::pow(kMinSectionSize, 4), hi4 = std::pow(kMaxLength, 4);
  s.Iy = f["Iy"].in_range(std::pow(L, 4), lo4, hi4, "m^4");
  s.Iz = f["Iz"].in_range(std::pow(L, 4), lo4, hi4, "m^4");
  s.J = f["J"].in_range(std::pow(L, 4), lo4, hi4, "m^4");
}

}  // namespace

SectionSpec parse_section(const Field& f, const std::string& name, const Units& u) {
  SectionSpec s;
  s.name = name;
  const std::string shape = f["shape"].str();
  if (shape == "circle") {
    f.keys(circle_section_block());
    s.shape = SectionShape::circle;
    parse_round(f, u, s);
  } else if (shape == "tube") {
    f.keys(tube_section_block());
    s.shape = SectionShape::tube;
    parse_round(f, u, s);
  } else if (shape == "rectangle") {
    f.keys(rectangle_section_block());
    s.shape = SectionShape::rectangle;
    parse_rectangle(f, u, s);
  } else if (shape == "general") {
    f.keys(general_section_block());
    s.shape = SectionShape::general;
    parse_general(f, u, s);
  } else {
    f["shape"].fail("unknown shape '" + shape + "' (expected circle, tube, rectangle, general)");
  }
  // kappa is the shear factor, 5/6 for a rectangle, 0.9 for a circle; (0, 1] always.
  if (f.has("kappa")) s.kappa = f["kappa"].in_range(1, 1e-3, 1, "(shear factor)");
  return s;
}

}  // namespace stiffx::crossval::schema

namespace stiffx::crossval {

double shear_factor(const SectionSpec& s, double nu) {
  if (s.kappa > 0) return s.kappa;
  return cowper_shear_factor(s.shape, nu, s.shape == SectionShape::tube ? s.d_in / s.d : 0);
}

}  // namespace stiffx::crossval
