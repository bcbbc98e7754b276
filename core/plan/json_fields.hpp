#pragma once
// Strict reading of a JSON document for input files: every object is checked against the keys it
// may hold, every value for type and range, and each error is an InputError naming the file and
// the line and column of the offending key or value.
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>

#include "plan/json_locations.hpp"

namespace divenav {

class JsonDocument {
 public:
  // Parses `text`; malformed JSON throws InputError at the parser's position.
  JsonDocument(std::string file, const std::string& text);

  [[nodiscard]] const nlohmann::json& root() const { return root_; }
  [[nodiscard]] const std::string& file() const { return file_; }

  // The value at `pointer`, or nullptr when absent.
  [[nodiscard]] const nlohmann::json* find(const std::string& pointer) const;

  // Throws for any key of the object at `pointer` not in `allowed` (and if it is no object).
  void require_keys_within(const std::string& pointer, const std::set<std::string>& allowed) const;
  void require_object(const std::string& pointer) const;
  // The array's size (throws if absent or not an array; `min_size` elements at least).
  [[nodiscard]] std::size_t array_size(const std::string& pointer, std::size_t min_size) const;

  // A number in [min, max]; `fallback` when absent (nullopt: required).
  [[nodiscard]] double number(const std::string& pointer, std::optional<double> fallback,
                              double min, double max) const;
  [[nodiscard]] std::optional<double> optional_number(const std::string& pointer, double min,
                                                      double max) const;
  [[nodiscard]] std::string text(const std::string& pointer, std::optional<std::string> fallback,
                                 const std::set<std::string>& allowed = {}) const;

  [[noreturn]] void fail_at_value(const std::string& pointer, const std::string& what) const;
  [[noreturn]] void fail_at_key(const std::string& pointer, const std::string& what) const;

 private:
  std::string file_;
  nlohmann::json root_;
  JsonLocations locations_;
};

// "/route/legs/0" -> "route.legs[0]": how a key is named in a message.
[[nodiscard]] std::string readable_pointer(const std::string& pointer);

}  // namespace divenav
