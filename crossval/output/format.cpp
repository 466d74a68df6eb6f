#include "crossval/output/format.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace stiffx::crossval {

std::string fmt(double v, int digits) {
  if (!std::isfinite(v)) return "—";
  std::ostringstream os;
  os << std::setprecision(digits) << v;
  return os.str();
}

std::string exact_text(double v) {
  if (std::isnan(v)) return "nan";
  std::ostringstream os;
  os << std::setprecision(17) << v;
  return os.str();
}

std::string pct(double fraction) {
  if (!std::isfinite(fraction)) return "—";
  std::ostringstream os;
  os << std::fixed << std::setprecision(2) << 100 * fraction << "%";
  return os.str();
}

std::string sig_pct(double fraction) {
  if (!std::isfinite(fraction)) return "—";
  std::ostringstream os;
  os << std::setprecision(3) << 100 * fraction << "%";
  return os.str();
}

std::string signed_pct(double v, double ref) {
  if (!std::isfinite(v) || !std::isfinite(ref) || std::abs(ref) < 1e-300) return "—";
  std::ostringstream os;
  os << std::showpos << std::fixed << std::setprecision(2) << 100 * (v - ref) / std::abs(ref)
     << "%";
  return os.str();
}

std::string html_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '<')
      o += "&lt;";
    else if (c == '>')
      o += "&gt;";
    else if (c == '&')
      o += "&amp;";
    else if (c == '"')
      o += "&quot;";
    else
      o += c;
  }
  return o;
}

std::string unit_of_dof(int i) {
  return i < 3 ? "N/m" : "N·m/rad";
}

}  // namespace stiffx::crossval
