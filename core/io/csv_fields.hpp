#pragma once
// Low-level CSV pieces shared by every reader: a line cursor that counts lines, a field splitter
// that remembers each field's column, and a strict number parser. Kept allocation-free on the hot
// path so a 720,000-row log parses in a fraction of a second.
#include <cstddef>
#include <string_view>
#include <vector>

namespace divenav {

struct FieldSpan {
  std::string_view text;  // trimmed of blanks and surrounding double quotes
  std::size_t column;     // 1-based character column of the field's first character
};

// Walks a text buffer line by line; handles "\n" and "\r\n"; line numbers are 1-based.
class LineCursor {
 public:
  explicit LineCursor(std::string_view text) : text_(text) {}
  // False at the end of the text. A last line without a newline is still returned.
  bool next(std::string_view& line);
  [[nodiscard]] std::size_t line_number() const { return line_number_; }
  // True when the line returned last had no terminating newline (a possibly truncated file).
  [[nodiscard]] bool last_line_unterminated() const { return unterminated_; }
  [[nodiscard]] std::size_t remaining_bytes() const {
    return position_ < text_.size() ? text_.size() - position_ : 0;
  }
  // Lines left after the one returned last (an upper bound on the data rows still to come).
  [[nodiscard]] std::size_t remaining_lines() const;

 private:
  std::string_view text_;
  std::size_t position_ = 0;
  std::size_t line_number_ = 0;
  bool unterminated_ = false;
};

// Splits on commas. `fields` is reused between calls to avoid allocation.
void split_csv_line(std::string_view line, std::vector<FieldSpan>& fields);

enum class NumberStatus { ok, empty, invalid, not_finite };

// Parses the whole field as a decimal number ('.' decimal point). "nan"/"inf" are not_finite.
[[nodiscard]] NumberStatus parse_number(std::string_view text, double& value);

[[nodiscard]] std::string_view trim_blanks(std::string_view text);

}  // namespace divenav
