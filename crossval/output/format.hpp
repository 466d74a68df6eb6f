#pragma once
/// \file
/// Number and text formatting shared by every human-readable writer (Markdown, HTML, SVG, JUnit,
/// the CLI's tables).
#include <string>

#include "core/dof_names.hpp"  // kDofNames: the six platform dofs in report order

namespace stiffx::crossval {

/// A number with `digits` significant digits ("—" for NaN or ±inf).
std::string fmt(double v, int digits = 4);

/// Round-trip text of a double (17 significant digits; "nan" for NaN), for the machine-read
/// files (CSV, VTK ASCII).
std::string exact_text(double v);

/// A fraction as a percentage with two decimals ("1.23%"; "—" if not finite).
std::string pct(double fraction);

/// A fraction as a percentage with 3 significant digits (for small GCIs).
std::string sig_pct(double fraction);

/// (v − ref) / |ref| as a signed percentage with two decimals ("+4.10%"; "—" when undefined).
std::string signed_pct(double v, double ref);

/// Escapes <, >, & and " for HTML and XML text and attributes.
std::string html_escape(const std::string& s);

/// SI unit of a K diagonal entry of dof i: "N/m" for translations, "N·m/rad" for rotations.
std::string unit_of_dof(int i);

}  // namespace stiffx::crossval
