#include "crossval/output/document.hpp"

namespace stiffx::crossval {

void Document::heading(int level, const std::string& text) {
  Block b;
  b.kind = Block::Kind::heading;
  b.level = level;
  b.text = text;
  blocks.push_back(std::move(b));
}

void Document::paragraph(const std::string& text) {
  if (text.empty()) return;
  Block b;
  b.kind = Block::Kind::paragraph;
  b.text = text;
  blocks.push_back(std::move(b));
}

void Document::table(const Table& t) {
  Block b;
  b.kind = Block::Kind::table;
  b.table = t;
  blocks.push_back(std::move(b));
}

void Document::list(const std::vector<std::string>& items) {
  if (items.empty()) return;
  Block b;
  b.kind = Block::Kind::list;
  b.items = items;
  blocks.push_back(std::move(b));
}

void Document::preformatted(const std::string& text) {
  Block b;
  b.kind = Block::Kind::preformatted;
  b.text = text;
  blocks.push_back(std::move(b));
}

void Document::svg(const std::string& markup) {
  if (markup.empty()) return;
  Block b;
  b.kind = Block::Kind::svg;
  b.text = markup;
  blocks.push_back(std::move(b));
}

}  // namespace stiffx::crossval
