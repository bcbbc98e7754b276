#include "plan/json_fields.hpp"

#include <sstream>

#include "formats/json_text.hpp"
#include "io/input_error.hpp"

namespace divenav {
namespace {

nlohmann::json parse_or_throw(const std::string& file, const std::string& text) {
  return parse_json_text(text, file);
}

std::string join(const std::set<std::string>& words) {
  std::string out;
  for (const auto& w : words) out += (out.empty() ? "" : ", ") + w;
  return out;
}

}  // namespace

std::string readable_pointer(const std::string& pointer) {
  std::string out;
  std::stringstream in(pointer);
  std::string part;
  std::getline(in, part, '/');  // leading empty part
  while (std::getline(in, part, '/')) {
    const bool index = !part.empty() && part.find_first_not_of("0123456789") == std::string::npos;
    if (index) {
      out += "[" + part + "]";
    } else {
      out += (out.empty() ? "" : ".") + part;
    }
  }
  return out.empty() ? "(top level)" : out;
}

JsonDocument::JsonDocument(std::string file, const std::string& text)
    : file_(std::move(file)), root_(parse_or_throw(file_, text)), locations_(text) {}

const nlohmann::json* JsonDocument::find(const std::string& pointer) const {
  const nlohmann::json::json_pointer p(pointer);
  return root_.contains(p) ? &root_.at(p) : nullptr;
}

void JsonDocument::fail_at_value(const std::string& pointer, const std::string& what) const {
  const TextPosition at = locations_.value(pointer);
  throw InputError(file_, at.line, at.column, what);
}

void JsonDocument::fail_at_key(const std::string& pointer, const std::string& what) const {
  const TextPosition at = locations_.key(pointer);
  throw InputError(file_, at.line, at.column, what);
}

void JsonDocument::require_object(const std::string& pointer) const {
  const nlohmann::json* value = find(pointer);
  if (!value) fail_at_value(pointer, "missing '" + readable_pointer(pointer) + "'");
  if (!value->is_object()) fail_at_value(pointer, readable_pointer(pointer) + " must be an object");
}

void JsonDocument::require_keys_within(const std::string& pointer,
                                       const std::set<std::string>& allowed) const {
  require_object(pointer);
  for (const auto& [key, value] : find(pointer)->items()) {
    if (allowed.count(key)) continue;
    const std::string child = pointer + "/" + escape_pointer_token(key);
    fail_at_key(child, "unknown key '" + key + "' in " + readable_pointer(pointer) +
                           " (allowed: " + join(allowed) + ")");
  }
}

std::size_t JsonDocument::array_size(const std::string& pointer, std::size_t min_size) const {
  const nlohmann::json* value = find(pointer);
  if (!value) fail_at_value(pointer, "missing '" + readable_pointer(pointer) + "'");
  if (!value->is_array()) fail_at_value(pointer, readable_pointer(pointer) + " must be an array");
  if (value->size() < min_size) {
    fail_at_value(pointer, readable_pointer(pointer) + " needs at least " +
                               std::to_string(min_size) + " element(s)");
  }
  return value->size();
}

std::optional<double> JsonDocument::optional_number(const std::string& pointer, double min,
                                                    double max) const {
  const nlohmann::json* value = find(pointer);
  if (!value) return std::nullopt;
  if (!value->is_number()) fail_at_value(pointer, readable_pointer(pointer) + " must be a number");
  const double x = value->get<double>();
  if (!(x >= min && x <= max)) {
    std::ostringstream message;
    message << readable_pointer(pointer) << " = " << x << " is outside [" << min << ", " << max
            << "]";
    fail_at_value(pointer, message.str());
  }
  return x;
}

double JsonDocument::number(const std::string& pointer, std::optional<double> fallback, double min,
                            double max) const {
  if (const auto x = optional_number(pointer, min, max)) return *x;
  if (!fallback) fail_at_value(pointer, "missing '" + readable_pointer(pointer) + "'");
  return *fallback;
}

std::string JsonDocument::text(const std::string& pointer, std::optional<std::string> fallback,
                               const std::set<std::string>& allowed) const {
  const nlohmann::json* value = find(pointer);
  if (!value) {
    if (!fallback) fail_at_value(pointer, "missing '" + readable_pointer(pointer) + "'");
    return *fallback;
  }
  if (!value->is_string()) fail_at_value(pointer, readable_pointer(pointer) + " must be a string");
  const std::string word = value->get<std::string>();
  if (!allowed.empty() && !allowed.count(word)) {
    fail_at_value(
        pointer, readable_pointer(pointer) + " = \"" + word + "\" is not one of: " + join(allowed));
  }
  return word;
}

}  // namespace divenav
