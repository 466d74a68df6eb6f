#include "crossval/output/sweep_svg.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "crossval/output/format.hpp"

namespace stiffx::crossval {

namespace {

// A colour of a sequential map (dark blue → yellow) for t in [0, 1].
std::string seq_colour(double t) {
  static const double stops[5][3] = {
      {68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}};
  t = std::clamp(t, 0.0, 1.0) * 4;
  const int i = std::min(3, static_cast<int>(t));
  const double f = t - i;
  std::ostringstream os;
  os << "rgb(";
  for (int c = 0; c < 3; ++c)
    os << (c ? "," : "") << static_cast<int>(stops[i][c] + f * (stops[i + 1][c] - stops[i][c]));
  os << ")";
  return os.str();
}
// Diverging (blue – white – red) for t in [−1, 1].
std::string div_colour(double t) {
  t = std::clamp(t, -1.0, 1.0);
  const int a = static_cast<int>(255 * (1 - std::abs(t)));
  std::ostringstream os;
  if (t >= 0)
    os << "rgb(255," << a << "," << a << ")";
  else
    os << "rgb(" << a << "," << a << ",255)";
  return os.str();
}

}  // namespace

std::string heatmap_svg(const SweepSpec& s, const std::vector<double>& v, const std::string& title,
                        bool diverging) {
  const int n0 = static_cast<int>(s.axes[0].values.size());
  const int n1 = static_cast<int>(s.axes[1].values.size());
  const double W = 260, H = 260, L = 50, T = 24;
  const double cw = W / n0, ch = H / n1;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (double x : v)
    if (std::isfinite(x)) lo = std::min(lo, x), hi = std::max(hi, x);
  const double amax = std::max(std::abs(lo), std::abs(hi));
  std::ostringstream os;
  os << "<svg xmlns='http://www.w3.org/2000/svg' width='" << L + W + 20 << "' height='"
     << T + H + 56 << "'><text x='" << L << "' y='16' font-size='12'>" << html_escape(title)
     << "</text>";
  for (int i = 0; i < n0; ++i)
    for (int j = 0; j < n1; ++j) {
      const double x = v[static_cast<std::size_t>(i * n1 + j)];
      std::string fill = "#bbb";
      if (std::isfinite(x))
        fill = diverging ? div_colour(amax > 0 ? x / amax : 0)
                         : seq_colour(hi > lo ? (x - lo) / (hi - lo) : 0.5);
      os << "<rect x='" << fmt(L + i * cw, 5) << "' y='" << fmt(T + H - (j + 1) * ch, 5)
         << "' width='" << fmt(cw + 0.3, 4) << "' height='" << fmt(ch + 0.3, 4) << "' fill='"
         << fill << "'/>";
    }
  const auto& a0 = s.axes[0];
  const auto& a1 = s.axes[1];
  os << "<text x='" << L << "' y='" << T + H + 14 << "' font-size='10'>" << fmt(a0.shown.front())
     << "</text><text x='" << L + W - 30 << "' y='" << T + H + 14 << "' font-size='10'>"
     << fmt(a0.shown.back()) << "</text><text x='" << L + W / 2 - 20 << "' y='" << T + H + 26
     << "' font-size='11'>" << html_escape(a0.name + " [" + a0.unit + "]") << "</text>";
  os << "<text x='2' y='" << T + H << "' font-size='10'>" << fmt(a1.shown.front())
     << "</text><text x='2' y='" << T + 10 << "' font-size='10'>" << fmt(a1.shown.back())
     << "</text><text x='2' y='" << T + H / 2 << "' font-size='11'>" << html_escape(a1.name)
     << "</text>";
  os << "<text x='" << L << "' y='" << T + H + 44 << "' font-size='11'>"
     << (diverging ? "blue −" + fmt(amax) + " · white 0 · red +" + fmt(amax)
                   : "min " + fmt(lo) + " (dark) · max " + fmt(hi) + " (yellow)")
     << "</text></svg>";
  return os.str();
}

std::string line_svg(const SweepSpec& s,
                     const std::vector<std::pair<std::string, std::vector<double>>>& series,
                     const std::string& title) {
  static const char* colours[4] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd"};
  const auto& ax = s.axes[0];
  const double W = 320, H = 200, L = 60, T = 24;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& [n, v] : series)
    for (double x : v)
      if (std::isfinite(x)) lo = std::min(lo, x), hi = std::max(hi, x);
  if (!(hi > lo))
    hi = lo + (std::isfinite(lo) ? std::max(1e-300, std::abs(lo) * 1e-6) : 1),
    lo = std::isfinite(lo) ? lo : 0;
  const double x0 = ax.shown.front(), x1 = ax.shown.size() > 1 ? ax.shown.back() : x0 + 1;
  auto X = [&](double x) { return L + W * (x - x0) / (x1 - x0); };
  auto Y = [&](double y) { return T + H - H * (y - lo) / (hi - lo); };
  std::ostringstream os;
  os << "<svg xmlns='http://www.w3.org/2000/svg' width='" << L + W + 130 << "' height='"
     << T + H + 40 << "'><text x='" << L << "' y='16' font-size='12'>" << html_escape(title)
     << "</text><rect x='" << L << "' y='" << T << "' width='" << W << "' height='" << H
     << "' fill='none' stroke='#888'/>";
  os << "<text x='2' y='" << T + 10 << "' font-size='10'>" << fmt(hi) << "</text><text x='2' y='"
     << T + H << "' font-size='10'>" << fmt(lo) << "</text>";
  os << "<text x='" << L << "' y='" << T + H + 14 << "' font-size='10'>" << fmt(x0)
     << "</text><text x='" << L + W - 30 << "' y='" << T + H + 14 << "' font-size='10'>" << fmt(x1)
     << "</text><text x='" << L + W / 2 - 20 << "' y='" << T + H + 28 << "' font-size='11'>"
     << html_escape(ax.name + " [" + ax.unit + "]") << "</text>";
  int k = 0;
  for (const auto& [name, v] : series) {
    std::string pts;
    for (std::size_t i = 0; i < v.size() && i < ax.shown.size(); ++i)
      if (std::isfinite(v[i])) pts += fmt(X(ax.shown[i]), 6) + "," + fmt(Y(v[i]), 6) + " ";
    os << "<polyline fill='none' stroke-width='1.5' stroke='" << colours[k % 4] << "' points='"
       << pts << "'/><text x='" << L + W + 8 << "' y='" << T + 14 + 14 * k
       << "' font-size='11' fill='" << colours[k % 4] << "'>" << html_escape(name) << "</text>";
    ++k;
  }
  os << "</svg>";
  return os.str();
}

}  // namespace stiffx::crossval
