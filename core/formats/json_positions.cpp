#include "formats/json_positions.hpp"

#include <string>

namespace divenav {
namespace {

// Offset just past the string starting at `at` (a '"').
std::size_t skip_string(std::string_view text, std::size_t at) {
  for (++at; at < text.size(); ++at) {
    if (text[at] == '\\') {
      ++at;
    } else if (text[at] == '"') {
      return at + 1;
    }
  }
  return text.size();
}

bool is_blank(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

}  // namespace

std::vector<std::size_t> json_array_element_offsets(std::string_view text, std::string_view key) {
  std::vector<std::size_t> offsets;
  const std::string quoted = "\"" + std::string(key) + "\"";
  std::size_t at = text.find(quoted);
  if (at == std::string_view::npos) return offsets;
  at += quoted.size();
  while (at < text.size() && (is_blank(text[at]) || text[at] == ':')) ++at;
  if (at >= text.size() || text[at] != '[') return offsets;
  ++at;
  int depth = 0;
  bool expecting_element = true;
  for (; at < text.size(); ++at) {
    const char c = text[at];
    if (is_blank(c)) continue;
    if (depth == 0 && c == ']') break;
    if (depth == 0 && c == ',') {
      expecting_element = true;
      continue;
    }
    if (depth == 0 && expecting_element) {
      offsets.push_back(at);
      expecting_element = false;
    }
    if (c == '"') {
      at = skip_string(text, at) - 1;
    } else if (c == '{' || c == '[') {
      ++depth;
    } else if (c == '}' || c == ']') {
      --depth;
    }
  }
  return offsets;
}

}  // namespace divenav
