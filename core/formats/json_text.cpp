#include "formats/json_text.hpp"

#include "formats/text_position.hpp"
#include "io/input_error.hpp"

namespace divenav {
namespace {

// nlohmann says "number overflow parsing '1e1013'" without an offset: the number's first place
// in the text is where it is (the first occurrence is the one the parser stopped at, since the
// parse stops at the first error).
TextPosition position_of_quoted_number(std::string_view text, const std::string& message) {
  const std::size_t open = message.find('\'');
  const std::size_t close = open == std::string::npos ? open : message.find('\'', open + 1);
  if (close == std::string::npos) return {};
  const std::size_t at = text.find(message.substr(open + 1, close - open - 1));
  return at == std::string_view::npos ? TextPosition{} : position_of_offset(text, at);
}

}  // namespace

nlohmann::json parse_json_text(std::string_view text, const std::string& file,
                               const std::string& what) {
  try {
    return nlohmann::json::parse(text.begin(), text.end());
  } catch (const nlohmann::json::parse_error& error) {
    const TextPosition at = position_of_offset(text, error.byte > 0 ? error.byte - 1 : 0);
    throw InputError(file, at.line, at.column, what + ": " + error.what());
  } catch (const nlohmann::json::out_of_range& error) {
    const TextPosition at = position_of_quoted_number(text, error.what());
    throw InputError(file, at.line, at.column, what + ": " + error.what());
  }
}

}  // namespace divenav
