// divenav: with a sub-command, runs headless (no display needed); without one, opens the window.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "command_registry.hpp"
#include "io/input_error.hpp"

#ifdef DIVENAV_HAS_UI
#include "main_window_entry.hpp"
#endif

namespace {

void print_help() {
  std::cout << "DiveNav — reconstruct a diver's 3-D track from an inertial log.\n\n"
               "usage: divenav [FILE]            open the window (on the demo dive without FILE)\n"
               "       divenav COMMAND [ARGS]    run headless\n\ncommands:\n";
  for (const auto& [name, command] : divenav::cli::command_table()) {
    std::printf("  %-18s %s\n", name.c_str(), command.summary.c_str());
  }
  std::cout << "\n`divenav help COMMAND` shows a command's options.\n";
}

#ifdef DIVENAV_HAS_UI
// A window needs an X or Wayland display, or a Qt platform chosen explicitly (offscreen, vnc...).
bool has_display() {
  for (const char* name : {"DISPLAY", "WAYLAND_DISPLAY", "QT_QPA_PLATFORM"}) {
    const char* value = std::getenv(name);
    if (value && *value) return true;
  }
  return false;
}
#endif

int run_command(const std::string& name, const std::vector<std::string>& words) {
  const auto& table = divenav::cli::command_table();
  const auto found = table.find(name);
  if (found == table.end()) {
    std::cerr << "divenav: unknown command '" << name << "' (see divenav --help)\n";
    return 2;
  }
  try {
    return found->second.run(words);
  } catch (const divenav::InputError& error) {
    std::cerr << "divenav " << name << ": " << error.what() << "\n";
    return 1;
  } catch (const std::invalid_argument& error) {
    std::cerr << "divenav " << name << ": " << error.what() << "\nusage: " << found->second.usage
              << "\n";
    return 2;
  } catch (const std::exception& error) {
    std::cerr << "divenav " << name << ": " << error.what() << "\n";
    return 1;
  }
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> words(argv + 1, argv + argc);
  if (!words.empty() && (words[0] == "--help" || words[0] == "-h")) {
    print_help();
    return 0;
  }
  if (!words.empty() && words[0] == "help") {
    const auto& table = divenav::cli::command_table();
    if (words.size() > 1 && table.count(words[1])) {
      std::cout << "usage: " << table.at(words[1]).usage << "\n";
      return 0;
    }
    print_help();
    return 0;
  }
  if (!words.empty() && divenav::cli::command_table().count(words[0])) {
    return run_command(words[0], {words.begin() + 1, words.end()});
  }
#ifdef DIVENAV_HAS_UI
  if (!has_display()) {
    // Qt would abort with a message about platform plugins; say what to do instead.
    std::cerr << "divenav: no display to open the window on (DISPLAY and WAYLAND_DISPLAY are "
                 "unset).\nRun it under xvfb-run, set QT_QPA_PLATFORM, or use a headless command "
                 "(divenav --help), e.g. `divenav process LOG --out DIR`.\n";
    return 2;
  }
  return divenav::ui::run_main_window(argc, argv);
#else
  if (words.empty()) {
    print_help();
    return 0;
  }
  std::cerr << "divenav: unknown command '" << words[0] << "' (this build has no window)\n";
  return 2;
#endif
}
