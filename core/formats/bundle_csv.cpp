#include "formats/bundle_csv.hpp"

#include <cctype>
#include <cmath>
#include <limits>

#include "formats/text_position.hpp"
#include "io/csv_fields.hpp"
#include "io/input_error.hpp"

namespace divenav {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Dialect {
  char separator = ',';
  bool decimal_comma = false;
};

Dialect dialect_of(std::string_view header) {
  if (header.find('\t') != std::string_view::npos) return {'\t', false};
  if (header.find(';') != std::string_view::npos) return {';', true};
  return {',', false};
}

// Splits on the separator; fields keep their 1-based start column; quotes are stripped.
void split(std::string_view line, char separator, std::vector<FieldSpan>& fields) {
  fields.clear();
  std::size_t start = 0;
  while (true) {
    std::size_t end = line.find(separator, start);
    if (end == std::string_view::npos) end = line.size();
    std::string_view text = trim_blanks(line.substr(start, end - start));
    if (text.size() >= 2 && text.front() == '"' && text.back() == '"')
      text = text.substr(1, text.size() - 2);
    fields.push_back({text, start + 1});
    if (end == line.size()) break;
    start = end + 1;
  }
}

}  // namespace

std::string header_key(std::string_view header) {
  std::string key;
  int depth = 0;
  for (const char c : header) {
    if (c == '(' || c == '[') ++depth;
    if (depth == 0 && c != '"')
      key += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if ((c == ')' || c == ']') && depth > 0) --depth;
  }
  return std::string(trim_blanks(key));
}

void read_bundle_csv(const FileBundle& bundle, const std::string& member,
                     const std::function<std::vector<int>(const std::vector<std::string>&)>& select,
                     const std::function<bool(const std::vector<double>&, std::size_t)>& row) {
  const std::string name = bundle.display_name(member);
  Dialect dialect;
  std::vector<int> indices;
  std::vector<FieldSpan> fields;
  std::vector<double> values;
  std::string number_text;
  bool header_seen = false;
  std::size_t header_fields = 0;
  bundle.for_each_line(member, [&](std::string_view line, std::size_t number) {
    if (trim_blanks(line).empty()) return true;
    if (!header_seen) {
      if (line.size() >= 3 && line.substr(0, 3) == "\xEF\xBB\xBF") line.remove_prefix(3);
      dialect = dialect_of(line);
      split(line, dialect.separator, fields);
      std::vector<std::string> headers;
      for (const FieldSpan& field : fields) headers.emplace_back(field.text);
      header_fields = headers.size();
      indices = select(headers);
      values.assign(indices.size(), kNaN);
      header_seen = true;
      return true;
    }
    split(line, dialect.separator, fields);
    if (fields.size() != header_fields) {
      throw InputError(name, number, 1,
                       "expected " + std::to_string(header_fields) +
                           " fields as in the header, found " + std::to_string(fields.size()) +
                           " (file truncated?)");
    }
    for (std::size_t i = 0; i < indices.size(); ++i) {
      values[i] = kNaN;
      if (indices[i] < 0) continue;
      const FieldSpan& field = fields[static_cast<std::size_t>(indices[i])];
      std::string_view text = field.text;
      if (dialect.decimal_comma) {
        number_text.assign(text);
        for (char& c : number_text) {
          if (c == ',') c = '.';
        }
        text = number_text;
      }
      double value = 0.0;
      const NumberStatus status = parse_number(text, value);
      if (status == NumberStatus::ok) {
        values[i] = value;
      } else if (status == NumberStatus::invalid) {
        throw InputError(name, number, field.column,
                         quote_escaped(field.text) + " is not a number");
      }  // empty and NaN cells stay NaN
    }
    return row(values, number);
  });
  if (!header_seen) throw InputError(name, 1, 1, "empty file: no header line");
}

}  // namespace divenav
