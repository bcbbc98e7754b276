#include "io/csv_fields.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace divenav {

bool LineCursor::next(std::string_view& line) {
  if (position_ >= text_.size()) return false;
  const std::size_t end = text_.find('\n', position_);
  const std::size_t stop = end == std::string_view::npos ? text_.size() : end;
  line = text_.substr(position_, stop - position_);
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  unterminated_ = end == std::string_view::npos;
  position_ = stop + 1;
  ++line_number_;
  return true;
}

std::size_t LineCursor::remaining_lines() const {
  if (position_ >= text_.size()) return 0;
  const std::string_view rest = text_.substr(position_);
  const auto newlines = static_cast<std::size_t>(std::count(rest.begin(), rest.end(), '\n'));
  return newlines + (rest.back() == '\n' ? 0 : 1);
}

std::string_view trim_blanks(std::string_view text) {
  while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
  while (!text.empty() && (text.back() == ' ' || text.back() == '\t')) text.remove_suffix(1);
  return text;
}

void split_csv_line(std::string_view line, std::vector<FieldSpan>& fields) {
  fields.clear();
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    const std::size_t stop = comma == std::string_view::npos ? line.size() : comma;
    std::string_view raw = line.substr(start, stop - start);
    std::size_t column = start + 1;
    const std::size_t lead = raw.find_first_not_of(" \t");
    if (lead != std::string_view::npos) column += lead;
    std::string_view text = trim_blanks(raw);
    if (text.size() >= 2 && text.front() == '"' && text.back() == '"') {
      text = text.substr(1, text.size() - 2);
    }
    fields.push_back({text, column});
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
}

NumberStatus parse_number(std::string_view text, double& value) {
  if (text.empty()) return NumberStatus::empty;
  const char* first = text.data();
  const char* last = text.data() + text.size();
  if (*first == '+') ++first;  // from_chars rejects a leading '+', CSV writers emit it
  const auto result = std::from_chars(first, last, value);
  if (result.ec == std::errc::result_out_of_range) return NumberStatus::not_finite;
  if (result.ec != std::errc() || result.ptr != last) return NumberStatus::invalid;
  if (!std::isfinite(value)) return NumberStatus::not_finite;
  return NumberStatus::ok;
}

}  // namespace divenav
