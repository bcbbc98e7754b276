#pragma once
// Sub-commands register themselves (one file per command, `cmd_*.cpp`), so adding a command
// touches no shared table. Each command declares its options on a CLI11 app: the same
// declaration parses the words, prints `divenav COMMAND --help` and feeds `divenav help --all`.
#include <CLI/CLI.hpp>
#include <functional>
#include <map>
#include <memory>
#include <string>

namespace divenav::cli {

// Runs the command on the options its declaration bound; returns the exit code.
using CommandRunner = std::function<int()>;

// Declares the command's options on `app` and returns the runner that reads them after parsing.
using CommandSetup = std::function<CommandRunner(CLI::App& app)>;

struct Command {
  std::string summary;  // one line for `divenav --help`
  CommandSetup setup;
};

// A command whose options live in an `Options` struct (defaults in its member initialisers):
// `declare` binds them to `app`, `run` does the work once they are parsed.
template <typename Options>
[[nodiscard]] Command make_command(std::string summary, void (*declare)(CLI::App&, Options&),
                                   int (*run)(const Options&)) {
  return {std::move(summary), [declare, run](CLI::App& app) {
            auto options = std::make_shared<Options>();
            declare(app, *options);
            return CommandRunner([options, run] { return run(*options); });
          }};
}

[[nodiscard]] std::map<std::string, Command>& command_table();

struct CommandRegistration {
  CommandRegistration(const std::string& name, Command command);
};

}  // namespace divenav::cli
