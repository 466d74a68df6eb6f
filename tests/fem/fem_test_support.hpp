#pragma once
/// \file
/// What the fem tests share: the steel they model (E = 210 GPa, ν = 0.3, ρ = 7850 kg/m³) and the
/// 4-digit scientific text of a measured deviation in their messages.
#include <cstdio>
#include <string>

#include "fem/model.hpp"

namespace stiffx::fem::test {

/// Structural steel [Pa, -, kg/m³].
inline const Material kSteel = Material::from_E_nu("steel", 210e9, 0.3, 7850);

/// "1.234e-05": a deviation as the test messages print it.
inline std::string sci(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3e", v);
  return b;
}

}  // namespace stiffx::fem::test
