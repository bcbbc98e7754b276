#pragma once
// Positions and quoting for error messages about text files: a byte offset turned into the
// 1-based line and column editors jump to, and a piece of input quoted with unprintable bytes
// escaped (a binary file given by mistake must not spill control characters on the terminal).
#include <cstddef>
#include <string>
#include <string_view>

namespace divenav {

struct TextPosition {
  std::size_t line = 1;
  std::size_t column = 1;
};

[[nodiscard]] TextPosition position_of_offset(std::string_view text, std::size_t offset);

// 'abc' with \n, \t, \xNN escapes, cut to `max_chars` characters of input ("..." appended).
[[nodiscard]] std::string quote_escaped(std::string_view text, std::size_t max_chars = 40);

}  // namespace divenav
