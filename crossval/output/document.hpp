#pragma once
/// \file
/// A report as a format-free document: headings, paragraphs, tables, lists, preformatted text
/// and inline SVG figures. The content is written once (crossval/output/case_report.hpp) and
/// rendered by one writer per format (report_markdown.hpp, report_html.hpp).
#include <string>
#include <vector>

#include "crossval/output/table.hpp"

namespace stiffx::crossval {

/// One block of a document.
struct Block {
  enum class Kind { heading, paragraph, table, list, preformatted, svg };
  Kind kind = Kind::paragraph;
  int level = 2;                   ///< heading level (1 = title)
  std::string text;                ///< heading, paragraph, preformatted text or SVG markup
  Table table;                     ///< for Kind::table
  std::vector<std::string> items;  ///< for Kind::list
};

/// A document: its title and blocks in order.
struct Document {
  std::string title;
  std::vector<Block> blocks;

  /// Appends a heading of `level` (2 = section, 3 = subsection).
  void heading(int level, const std::string& text);
  /// Appends a paragraph of plain text.
  void paragraph(const std::string& text);
  /// Appends a table.
  void table(const Table& t);
  /// Appends a bulleted list.
  void list(const std::vector<std::string>& items);
  /// Appends preformatted text.
  void preformatted(const std::string& text);
  /// Appends an SVG figure (rendered inline in HTML; omitted from Markdown).
  void svg(const std::string& markup);
};

}  // namespace stiffx::crossval
