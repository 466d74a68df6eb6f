#include "crossval/output/table.hpp"

#include <sstream>

#include "crossval/output/format.hpp"

namespace stiffx::crossval {

namespace {

// A cell's text in a Markdown table: a literal '|' (as in the quantity |dt|) is escaped.
std::string md_cell(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '|') o += '\\';
    o += c;
  }
  return o;
}

}  // namespace

std::string Table::md() const {
  std::ostringstream os;
  os << "|";
  for (const auto& h : head) os << ' ' << md_cell(h) << " |";
  os << "\n|";
  for (std::size_t i = 0; i < head.size(); ++i) os << (i == 0 ? "---|" : "---:|");
  os << "\n";
  for (const auto& r : rows) {
    os << "|";
    for (const auto& c : r) os << ' ' << md_cell(c) << " |";
    os << "\n";
  }
  return os.str();
}

std::string Table::html() const {
  std::ostringstream os;
  os << "<table><thead><tr>";
  for (const auto& h : head) os << "<th>" << html_escape(h) << "</th>";
  os << "</tr></thead><tbody>\n";
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const auto& r = rows[k];
    os << (k < muted.size() && muted[k] ? "<tr class=\"muted\">" : "<tr>");
    for (std::size_t i = 0; i < r.size(); ++i) {
      const bool fail = r[i].rfind("FAIL", 0) == 0;
      os << (i == 0 ? "<th>" : (fail ? "<td class=\"fail\">" : "<td>")) << html_escape(r[i])
         << (i == 0 ? "</th>" : "</td>");
    }
    os << "</tr>\n";
  }
  os << "</tbody></table>\n";
  return os.str();
}

}  // namespace stiffx::crossval
