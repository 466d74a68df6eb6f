#include "crossval/output/report_markdown.hpp"

#include <sstream>

#include "crossval/output/case_report.hpp"

namespace stiffx::crossval {

std::string render_markdown(const Document& d) {
  std::ostringstream os;
  os << "# " << d.title << "\n\n";
  for (const Block& b : d.blocks) {
    switch (b.kind) {
      case Block::Kind::heading:
        os << std::string(static_cast<std::size_t>(b.level), '#') << ' ' << b.text << "\n\n";
        break;
      case Block::Kind::paragraph:
        os << b.text << "\n\n";
        break;
      case Block::Kind::table:
        os << b.table.md() << "\n";
        break;
      case Block::Kind::list:
        for (const auto& i : b.items) os << "- " << i << "\n";
        os << "\n";
        break;
      case Block::Kind::preformatted:
        os << "```\n"
           << b.text << (b.text.empty() || b.text.back() == '\n' ? "" : "\n") << "```\n\n";
        break;
      case Block::Kind::svg:
        os << "(figure in report.html)\n\n";
        break;
    }
  }
  return os.str();
}

std::string report_markdown(const CaseRun& run) {
  return render_markdown(case_report(run));
}

}  // namespace stiffx::crossval
