#pragma once
// Where each value of a JSON text is: JSON pointer ("/route/legs/0/course_deg") -> line and
// column (1-based, columns in characters), so that an error about a value parsed by nlohmann-json
// (which keeps no positions) can name its place in the file. Also turns the byte offset of a
// nlohmann parse error into line and column.
#include <cstddef>
#include <map>
#include <string>

namespace divenav {

struct TextPosition {
  std::size_t line = 0;
  std::size_t column = 0;
};

class JsonLocations {
 public:
  // `text` must be valid JSON (parse it with nlohmann first); an invalid text gives a partial map.
  explicit JsonLocations(const std::string& text);

  // The value's position; for a pointer not in the text (a missing key), its nearest ancestor's.
  [[nodiscard]] TextPosition value(const std::string& pointer) const;
  // The position of the object key naming the value (the value's own for array elements).
  [[nodiscard]] TextPosition key(const std::string& pointer) const;

 private:
  std::map<std::string, TextPosition> values_;
  std::map<std::string, TextPosition> keys_;
};

// A key as one JSON pointer token ("~" -> "~0", "/" -> "~1", RFC 6901).
[[nodiscard]] std::string escape_pointer_token(const std::string& key);

// Line and column of byte `offset` (0-based) in `text`.
[[nodiscard]] TextPosition position_of_offset(const std::string& text, std::size_t offset);

}  // namespace divenav
