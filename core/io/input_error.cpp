#include "io/input_error.hpp"

#include <cstdio>

namespace divenav {
namespace {

// Length of the valid UTF-8 sequence starting at text[i] (2 to 4 bytes), 0 when there is none.
std::size_t utf8_sequence_length(std::string_view text, std::size_t i) {
  const auto lead = static_cast<unsigned char>(text[i]);
  std::size_t length = 0;
  if (lead >= 0xC2 && lead <= 0xDF)
    length = 2;
  else if (lead >= 0xE0 && lead <= 0xEF)
    length = 3;
  else if (lead >= 0xF0 && lead <= 0xF4)
    length = 4;
  if (length == 0 || i + length > text.size()) return 0;
  for (std::size_t k = 1; k < length; ++k) {
    if ((static_cast<unsigned char>(text[i + k]) & 0xC0) != 0x80) return 0;
  }
  return length;
}

void append_escaped_byte(std::string& out, unsigned char byte) {
  switch (byte) {
    case '\t':
      out += "\\t";
      return;
    case '\n':
      out += "\\n";
      return;
    case '\r':
      out += "\\r";
      return;
    default:
      break;
  }
  char code[5];
  std::snprintf(code, sizeof code, "\\x%02x", byte);
  out += code;
}

}  // namespace

std::string escape_input(std::string_view text, std::size_t max_chars) {
  std::string out;
  std::size_t chars = 0;
  std::size_t i = 0;
  while (i < text.size()) {
    if (chars == max_chars) return out + "...";
    const auto byte = static_cast<unsigned char>(text[i]);
    if (byte >= 0x20 && byte < 0x7F) {
      out += static_cast<char>(byte);
      ++i;
    } else if (const std::size_t length = byte >= 0x80 ? utf8_sequence_length(text, i) : 0) {
      out.append(text.substr(i, length));
      i += length;
    } else {
      append_escaped_byte(out, byte);
      ++i;
    }
    ++chars;
  }
  return out;
}

bool looks_binary(std::string_view text) {
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if ((byte < 0x20 && byte != '\t' && byte != '\r' && byte != '\n') || byte == 0x7F) return true;
  }
  return false;
}

std::string format_location(const std::string& file, std::size_t line, std::size_t column,
                            const std::string& text) {
  std::string out = file;
  if (line > 0) out.append(":").append(std::to_string(line));
  if (column > 0) out.append(":").append(std::to_string(column));
  return out.append(": ").append(text);
}

InputError::InputError(std::string file, std::size_t line, std::size_t column,
                       const std::string& what)
    // Escaped again as a whole: a reader that quotes input unescaped cannot garble the terminal.
    : std::runtime_error(format_location(file, line, column, escape_input(what, what.size()))),
      file_(std::move(file)),
      line_(line),
      column_(column) {}

std::pair<std::size_t, std::size_t> line_column(std::string_view text, std::size_t offset) {
  std::size_t line = 1;
  std::size_t column = 1;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return {line, column};
}

}  // namespace divenav
