#include "command_line.hpp"

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "command_registry.hpp"
#include "io/input_error.hpp"

namespace divenav::cli {
namespace {

struct CommandApp {
  std::unique_ptr<CLI::App> app;
  std::shared_ptr<CLI::Formatter> formatter;
  CommandRunner run;
};

// One CLI11 app per command, named "divenav NAME" so help and usage read as typed. Every option
// shows its default (captured from the options struct) in the help.
CommandApp make_command_app(const std::string& name) {
  const Command& command = command_table().at(name);
  CommandApp out;
  out.app = std::make_unique<CLI::App>(command.summary, "divenav " + name);
  out.app->option_defaults()->always_capture_default();
  out.app->set_help_flag("-h,--help", "print this help and exit");
  out.formatter = std::make_shared<CLI::Formatter>();
  out.formatter->label("Usage", "usage");
  out.formatter->column_width(34);
  out.app->formatter(out.formatter);
  out.run = command.setup(*out.app);
  return out;
}

std::string usage_line(const CommandApp& command) {
  std::string usage = command.formatter->make_usage(command.app.get(), command.app->get_name());
  while (!usage.empty() && usage.back() == '\n') usage.pop_back();
  return usage;
}

// CLI11 lists every word it could not place; name the first unknown option, as a typo usually is.
std::string extras_message(const CLI::App& app) {
  const std::vector<std::string> extras = app.remaining();
  for (const std::string& word : extras) {
    if (word.size() > 1 && word[0] == '-') {
      return fmt::format("unknown option {}", word.substr(0, word.find('=')));
    }
  }
  return extras.empty() ? std::string("unexpected arguments")
                        : fmt::format("unexpected argument '{}'", extras.front());
}

int usage_error(const std::string& name, const CommandApp& command, const std::string& reason) {
  std::cerr << fmt::format("divenav {}: {}\n{}\nsee `divenav help {}` for every option\n", name,
                           reason, usage_line(command), name);
  return kUsageError;
}

nlohmann::json option_json(const CLI::Option& option) {
  const bool flag = option.get_type_size_max() == 0;
  return {{"name", option.get_name()},
          {"names", option.get_name(false, true)},
          {"positional", option.get_positional()},
          {"flag", flag},
          {"type", option.get_type_name()},
          {"default", option.get_default_str()},
          {"description", option.get_description()},
          {"required", option.get_required()},
          {"repeatable", option.get_items_expected_max() > 1 ||
                             option.get_multi_option_policy() == CLI::MultiOptionPolicy::TakeAll}};
}

}  // namespace

bool is_command(const std::string& name) {
  return command_table().count(name) != 0;
}

int run_command(const std::string& name, const std::vector<std::string>& words) {
  CommandApp command = make_command_app(name);
  std::vector<std::string> reversed(words.rbegin(), words.rend());  // CLI11 pops from the back
  try {
    command.app->parse(reversed);
  } catch (const CLI::CallForHelp&) {
    std::cout << command.app->help();
    return 0;
  } catch (const CLI::ExtrasError&) {
    return usage_error(name, command, extras_message(*command.app));
  } catch (const CLI::ParseError& error) {
    return usage_error(name, command, error.what());
  }
  try {
    return command.run();
  } catch (const InputError& error) {
    std::cerr << fmt::format("divenav {}: {}\n", name, error.what());
    return 1;
  } catch (const std::invalid_argument& error) {
    // A value CLI11 accepted but the command cannot use (e.g. a malformed T,LAT,LON).
    return usage_error(name, command, error.what());
  } catch (const std::exception& error) {
    std::cerr << fmt::format("divenav {}: {}\n", name, error.what());
    return 1;
  }
}

std::string command_help(const std::string& name) {
  return make_command_app(name).app->help();
}

std::string all_commands_help_json(const std::string& version) {
  nlohmann::json commands = nlohmann::json::array();
  for (const auto& [name, command] : command_table()) {
    const CommandApp parsed = make_command_app(name);
    nlohmann::json options = nlohmann::json::array();
    for (const CLI::Option* option : parsed.app->get_options())
      options.push_back(option_json(*option));
    commands.push_back({{"name", name},
                        {"summary", command.summary},
                        {"usage", usage_line(parsed)},
                        {"footer", parsed.app->get_footer()},
                        {"help", parsed.app->help()},
                        {"options", options}});
  }
  return nlohmann::json{{"program", "divenav"}, {"version", version}, {"commands", commands}}.dump(
             2) +
         "\n";
}

}  // namespace divenav::cli
