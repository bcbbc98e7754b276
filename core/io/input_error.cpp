#include "io/input_error.hpp"

namespace divenav {

std::string format_location(const std::string& file, std::size_t line, std::size_t column,
                            const std::string& text) {
  std::string out = file;
  if (line > 0) out.append(":").append(std::to_string(line));
  if (column > 0) out.append(":").append(std::to_string(column));
  return out.append(": ").append(text);
}

InputError::InputError(std::string file, std::size_t line, std::size_t column,
                       const std::string& what)
    : std::runtime_error(format_location(file, line, column, what)),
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
