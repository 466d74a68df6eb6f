// The report table (crossval/output/table.cpp): Markdown and escaped HTML.
#include <gtest/gtest.h>

#include "crossval/output/table.hpp"
#include "tests/crossval/output/writer_fixture.hpp"

using namespace stiffx;
using namespace stiffx::crossval;
using namespace stiffx::test;

TEST(Table, TableRendersMarkdownAndEscapedHtmlWithFailuresMarked) {
  Table t;
  t.head = {"check", "value"};
  t.rows = {{"a<b & c>", "FAIL"}, {"|dt|", "1"}};
  // A literal '|' in a cell (the quantity |dt|) is escaped, so the row keeps its two columns.
  EXPECT_EQ(t.md(), "| check | value |\n|---|---:|\n| a<b & c> | FAIL |\n| \\|dt\\| | 1 |\n");
  const std::string h = t.html();
  EXPECT_NE(h.find("<th>a&lt;b &amp; c&gt;</th>"), std::string::npos) << h;
  EXPECT_NE(h.find("<td class=\"fail\">FAIL</td>"), std::string::npos) << h;
  EXPECT_EQ(count(h, "<tr>"), 3);
}
