#pragma once
// An error in a file the user gave us. The message always starts "FILE:LINE:COLUMN:" (the
// compiler convention, so editors can jump to it); line and column are 1-based, 0 = unknown.
#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

namespace divenav {

class InputError : public std::runtime_error {
 public:
  InputError(std::string file, std::size_t line, std::size_t column, const std::string& what);

  [[nodiscard]] const std::string& file() const { return file_; }
  [[nodiscard]] std::size_t line() const { return line_; }
  [[nodiscard]] std::size_t column() const { return column_; }

 private:
  std::string file_;
  std::size_t line_;
  std::size_t column_;
};

// 1-based line and column of a byte offset into `text` (a parser's error position), for messages.
[[nodiscard]] std::pair<std::size_t, std::size_t> line_column(std::string_view text,
                                                              std::size_t offset);

// "FILE:LINE:COLUMN: text" — shared by errors and warnings so both point at the same place.
[[nodiscard]] std::string format_location(const std::string& file, std::size_t line,
                                          std::size_t column, const std::string& text);

}  // namespace divenav
