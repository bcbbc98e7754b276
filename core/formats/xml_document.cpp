#include "formats/xml_document.hpp"

#include <charconv>
#include <cmath>
#include <limits>

#include "formats/text_position.hpp"
#include "io/csv_fields.hpp"
#include "io/input_error.hpp"

namespace divenav {

XmlDocument::XmlDocument(std::string_view text, std::string source)
    : text_(text), source_(std::move(source)) {
  const pugi::xml_parse_result result =
      document_.load_buffer(text.data(), text.size(), pugi::parse_default, pugi::encoding_utf8);
  if (!result) {
    const TextPosition at = position_of_offset(text, static_cast<std::size_t>(result.offset));
    const std::size_t offset = static_cast<std::size_t>(result.offset);
    throw InputError(
        source_, at.line, at.column,
        std::string("not well-formed XML: ") + result.description() + " near " +
            quote_escaped(text.substr(offset < text.size() ? offset : text.size(), 20)));
  }
}

void XmlDocument::fail(const pugi::xml_node& node, const std::string& what) const {
  const std::ptrdiff_t offset = node.offset_debug();
  const TextPosition at =
      position_of_offset(text_, offset > 0 ? static_cast<std::size_t>(offset) : 0);
  // offset_debug points at the element name; step back onto its '<'.
  throw InputError(source_, at.line, at.column > 1 ? at.column - 1 : at.column,
                   "<" + std::string(node.name()) + ">: " + what);
}

double XmlDocument::number_with_unit(const pugi::xml_node& node, const char* attribute,
                                     std::string_view unit) const {
  const pugi::xml_attribute found = node.attribute(attribute);
  if (!found) return std::numeric_limits<double>::quiet_NaN();
  std::string_view text = trim_blanks(found.value());
  if (!unit.empty() && text.size() > unit.size() &&
      text.substr(text.size() - unit.size()) == unit) {
    text = trim_blanks(text.substr(0, text.size() - unit.size()));
  } else if (!unit.empty()) {
    fail(node, std::string(attribute) + "=" + quote_escaped(found.value()) + " is not in " +
                   std::string(unit));
  }
  double value = 0.0;
  if (parse_number(text, value) != NumberStatus::ok) {
    fail(node, std::string(attribute) + "=" + quote_escaped(found.value()) + " is not a number");
  }
  return value;
}

double XmlDocument::child_number(const pugi::xml_node& node, const char* child) const {
  const pugi::xml_node element = node.child(child);
  if (!element) return std::numeric_limits<double>::quiet_NaN();
  double value = 0.0;
  if (parse_number(trim_blanks(element.child_value()), value) != NumberStatus::ok) {
    fail(element, quote_escaped(element.child_value()) + " is not a number");
  }
  return value;
}

bool xml_root_is(std::string_view head, std::string_view name) {
  std::size_t at = 0;
  while (at < head.size()) {
    at = head.find('<', at);
    if (at == std::string_view::npos || at + 1 >= head.size()) return false;
    const char next = head[at + 1];
    if (next == '?' || next == '!') {  // declaration, comment, doctype
      const std::size_t end = head.find('>', at);
      if (end == std::string_view::npos) return false;
      at = end + 1;
      continue;
    }
    const std::string_view tag = head.substr(at + 1, name.size());
    const std::size_t after = at + 1 + name.size();
    return tag == name && after < head.size() &&
           (head[after] == ' ' || head[after] == '>' || head[after] == '\n' ||
            head[after] == '\t' || head[after] == '\r' || head[after] == '/');
  }
  return false;
}

}  // namespace divenav
