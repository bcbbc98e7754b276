#pragma once
// pugixml documents with positions: parse errors and bad values name file:line:col, computed
// from pugixml's byte offsets over the same buffer.
#include <memory>
#include <string>
#include <string_view>

#include <pugixml.hpp>

namespace divenav {

class XmlDocument {
 public:
  // Throws InputError at the parse error's line and column.
  XmlDocument(std::string_view text, std::string source);

  [[nodiscard]] const pugi::xml_document& document() const { return document_; }
  [[nodiscard]] const std::string& source() const { return source_; }
  // An InputError at `node` (its start tag); for a bad attribute value the message names it.
  [[noreturn]] void fail(const pugi::xml_node& node, const std::string& what) const;
  // A number attribute "12.5 m" -> 12.5 after checking the unit; NaN when the attribute is
  // absent; InputError when malformed or in another unit.
  [[nodiscard]] double number_with_unit(const pugi::xml_node& node, const char* attribute,
                                        std::string_view unit) const;
  // A plain number in an element's text; NaN when the element is absent.
  [[nodiscard]] double child_number(const pugi::xml_node& node, const char* child) const;

 private:
  std::string_view text_;
  std::string source_;
  pugi::xml_document document_;
};

// True when `head` starts (after an optional XML declaration and comments) with <name.
[[nodiscard]] bool xml_root_is(std::string_view head, std::string_view name);

}  // namespace divenav
