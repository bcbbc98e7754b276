#pragma once
// JSON text parsed with every error as an InputError at the file's line and column. nlohmann's
// parse throws parse_error for bad syntax but out_of_range for a number beyond a double (e.g.
// 1e1013): both are the file's fault and must name where (fuzz_plan_file found the second one
// escaping as an uncaught exception).
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace divenav {

// `what` prefixes the message, e.g. "not valid JSON" or "device profile".
[[nodiscard]] nlohmann::json parse_json_text(std::string_view text, const std::string& file,
                                             const std::string& what = "not valid JSON");

}  // namespace divenav
