#pragma once
// Parsing a sub-command's words with its CLI11 declaration, and its help as text or JSON.
#include <string>
#include <vector>

namespace divenav::cli {

// Exit code of a usage error (unknown command or option, missing or malformed value).
inline constexpr int kUsageError = 2;

[[nodiscard]] bool is_command(const std::string& name);

// Parses `words` (the arguments after the command's name) and runs the command. Usage errors
// print the reason and the usage line and return kUsageError; input errors return 1.
int run_command(const std::string& name, const std::vector<std::string>& words);

// The command's full help, as `divenav NAME --help` prints it.
[[nodiscard]] std::string command_help(const std::string& name);

// Every command's help, machine-readable (`divenav help --all`): for each command its summary,
// usage line, full help text, footer and every option (names, type, default, description,
// required, repeatable, flag, positional). A man page generator reads this.
[[nodiscard]] std::string all_commands_help_json(const std::string& version);

}  // namespace divenav::cli
