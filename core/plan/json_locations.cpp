#include "plan/json_locations.hpp"

#include <cctype>
#include <vector>

namespace divenav {
namespace {

// A scanner over valid JSON that records the start of every value and key.
class Scanner {
 public:
  Scanner(const std::string& text, std::map<std::string, TextPosition>& values,
          std::map<std::string, TextPosition>& keys)
      : text_(text), values_(values), keys_(keys) {}

  void run() {
    skip_space();
    value("");
  }

 private:
  void advance() {
    if (i_ >= text_.size()) return;
    const unsigned char c = static_cast<unsigned char>(text_[i_]);
    if (c == '\n') {
      ++line_;
      column_ = 1;
    } else if ((c & 0xC0) != 0x80) {
      ++column_;  // count characters, not UTF-8 continuation bytes
    }
    ++i_;
  }
  [[nodiscard]] char peek() const { return i_ < text_.size() ? text_[i_] : '\0'; }
  void skip_space() {
    while (i_ < text_.size() && std::isspace(static_cast<unsigned char>(peek()))) advance();
  }
  [[nodiscard]] TextPosition here() const { return {line_, column_}; }

  std::string string_token() {
    std::string out;
    advance();  // opening quote
    while (i_ < text_.size() && peek() != '"') {
      if (peek() == '\\') {
        advance();
        out += peek();  // escapes are kept raw: keys of a plan are plain ASCII
      } else {
        out += peek();
      }
      advance();
    }
    advance();  // closing quote
    return out;
  }

  void value(const std::string& pointer) {
    values_[pointer] = here();
    const char c = peek();
    if (c == '{') {
      object(pointer);
    } else if (c == '[') {
      array(pointer);
    } else if (c == '"') {
      string_token();
    } else {
      while (i_ < text_.size() && peek() != ',' && peek() != '}' && peek() != ']' &&
             !std::isspace(static_cast<unsigned char>(peek())))
        advance();
    }
  }

  void object(const std::string& pointer) {
    advance();
    skip_space();
    while (i_ < text_.size() && peek() != '}') {
      const TextPosition key_at = here();
      const std::string child = pointer + "/" + escape_pointer_token(string_token());
      keys_[child] = key_at;
      skip_space();
      advance();  // ':'
      skip_space();
      value(child);
      skip_space();
      if (peek() == ',') advance();
      skip_space();
    }
    advance();
  }

  void array(const std::string& pointer) {
    advance();
    skip_space();
    for (std::size_t index = 0; i_ < text_.size() && peek() != ']'; ++index) {
      const std::string child = pointer + "/" + std::to_string(index);
      keys_[child] = here();
      value(child);
      skip_space();
      if (peek() == ',') advance();
      skip_space();
    }
    advance();
  }

  const std::string& text_;
  std::map<std::string, TextPosition>& values_;
  std::map<std::string, TextPosition>& keys_;
  std::size_t i_ = 0;
  std::size_t line_ = 1;
  std::size_t column_ = 1;
};

TextPosition lookup(const std::map<std::string, TextPosition>& map, std::string pointer) {
  for (;;) {
    const auto found = map.find(pointer);
    if (found != map.end()) return found->second;
    if (pointer.empty()) return {};
    pointer = pointer.substr(0, pointer.rfind('/'));
  }
}

}  // namespace

std::string escape_pointer_token(const std::string& key) {
  std::string out;
  for (const char c : key) {
    if (c == '~') {
      out += "~0";
    } else if (c == '/') {
      out += "~1";
    } else {
      out += c;
    }
  }
  return out;
}

JsonLocations::JsonLocations(const std::string& text) {
  Scanner(text, values_, keys_).run();
}

TextPosition JsonLocations::value(const std::string& pointer) const {
  return lookup(values_, pointer);
}

TextPosition JsonLocations::key(const std::string& pointer) const {
  if (keys_.count(pointer)) return keys_.at(pointer);
  return lookup(values_, pointer);
}

TextPosition position_of_offset(const std::string& text, std::size_t offset) {
  TextPosition p{1, 1};
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c == '\n') {
      ++p.line;
      p.column = 1;
    } else if ((c & 0xC0) != 0x80) {
      ++p.column;
    }
  }
  return p;
}

}  // namespace divenav
