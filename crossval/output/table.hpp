#pragma once
/// \file
/// A table of preformatted cells, rendered to Markdown or HTML: the report writers build each
/// table once and render it in both formats.
#include <string>
#include <vector>

namespace stiffx::crossval {

/// A table as plain strings. The first column is a row header; a cell starting with "FAIL" is
/// marked.
struct Table {
  std::vector<std::string> head;               ///< column titles
  std::vector<std::vector<std::string>> rows;  ///< cells, one vector per row
  /// Rows (by index) rendered greyed in HTML (class "muted"), e.g. limb modes; may be shorter.
  std::vector<bool> muted;

  /// GitHub-flavoured Markdown (first column left-aligned, the others right-aligned).
  std::string md() const;
  /// An HTML <table> with escaped cells; cells starting with "FAIL" get class "fail".
  std::string html() const;
};

}  // namespace stiffx::crossval
