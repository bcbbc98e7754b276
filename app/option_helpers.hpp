#pragma once
// Small conventions on top of CLI11 shared by the commands' option declarations.
#include <CLI/CLI.hpp>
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

}  // namespace divenav::cli
