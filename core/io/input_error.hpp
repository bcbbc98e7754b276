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

// Input text as it may appear in a message: control bytes and bytes that are not UTF-8 are
// written as C escapes (\t, \x7f), so a binary file cannot garble the terminal, and text longer
// than `max_chars` is cut with "...". Valid UTF-8 (µT, °C) is kept as it is.
[[nodiscard]] std::string escape_input(std::string_view text, std::size_t max_chars = 80);

// True when `text` holds bytes no text file has (NUL and other control bytes besides tab, CR, LF).
[[nodiscard]] bool looks_binary(std::string_view text);

}  // namespace divenav
