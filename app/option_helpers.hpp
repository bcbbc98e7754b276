#pragma once
// Small conventions on top of CLI11 shared by the commands' option declarations.
#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

namespace divenav::cli {

// A repeatable option: every `--NAME VALUE` adds one value (`--fix A --fix B` keeps both).
inline CLI::Option* add_repeated(CLI::App& app, const std::string& name,
                                 std::vector<std::string>& values, const std::string& help,
                                 const std::string& type_name) {
  return app.add_option(name, values, help)
      ->type_name(type_name)
      ->allow_extra_args(false)  // one value per occurrence; the next word is not swallowed
      ->default_str("");         // no "=[]" in the help
}

// --platform: what carried the device (the pipeline's settings for a diver, a foot, a vehicle).
inline CLI::Option* add_platform_option(CLI::App& app, std::string& platform,
                                        const std::string& help) {
  return app.add_option("--platform", platform, help)
      ->check(CLI::IsMember({"diver", "foot", "vehicle"}));
}

// --declination DEG: magnetic to true north; absent, headings stay magnetic.
inline CLI::Option* add_declination_option(CLI::App& app, std::optional<double>& declination_deg,
                                           const std::string& when = "") {
  return app
      .add_option("--declination", declination_deg,
                  "magnetic declination in degrees, east positive" + when +
                      " (default: headings stay magnetic)")
      ->type_name("DEG");
}

}  // namespace divenav::cli
