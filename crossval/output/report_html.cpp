#include "crossval/output/report_html.hpp"

#include <sstream>

#include "crossval/output/case_report.hpp"
#include "crossval/output/format.hpp"

namespace stiffx::crossval {

std::string render_html(const Document& d) {
  std::ostringstream os;
  os << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>"
     << html_escape(d.title) << "</title>\n<style>\n"
     << "body{font-family:sans-serif;max-width:1200px;margin:1em auto;padding:0 1em;color:#222}\n"
     << "table{border-collapse:collapse;margin:0.5em 0 1em;font-size:13px}\n"
     << "td,th{border:1px solid #ccc;padding:2px 6px;text-align:right}\n"
     << "thead th{background:#eee;text-align:center}tbody th{text-align:left}\n"
     << "td.fail{background:#fdd;color:#900;font-weight:bold}tr.muted{color:#999}\n"
     << "h2{border-bottom:1px solid #ddd;margin-top:1.5em}pre{white-space:pre-wrap}\n"
     << "</style></head><body>\n<h1>" << html_escape(d.title) << "</h1>\n";
  for (const Block& b : d.blocks) {
    switch (b.kind) {
      case Block::Kind::heading:
        os << "<h" << b.level << ">" << html_escape(b.text) << "</h" << b.level << ">\n";
        break;
      case Block::Kind::paragraph:
        os << "<p>" << html_escape(b.text) << "</p>\n";
        break;
      case Block::Kind::table:
        os << b.table.html();
        break;
      case Block::Kind::list:
        os << "<ul>\n";
        for (const auto& i : b.items) os << "<li>" << html_escape(i) << "</li>\n";
        os << "</ul>\n";
        break;
      case Block::Kind::preformatted:
        os << "<pre>" << html_escape(b.text) << "</pre>\n";
        break;
      case Block::Kind::svg:
        os << b.text;
        break;
    }
  }
  os << "</body></html>\n";
  return os.str();
}

std::string report_html(const CaseRun& run) {
  return render_html(case_report(run));
}

}  // namespace stiffx::crossval
