// divenav: with a sub-command, runs headless (no display needed); without one, opens the window.
#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "command_line.hpp"
#include "command_registry.hpp"
#include "version.hpp"

#ifdef DIVENAV_HAS_UI
#include "main_window_entry.hpp"
#endif

namespace {

using divenav::cli::kUsageError;

void print_help() {
  std::cout
      << "DiveNav — reconstruct a diver's 3-D track from an inertial log.\n\n"
         "usage: divenav [FILE]            open the window (on the demo dive without FILE)\n"
         "       divenav [FILE] [--dive N]  open any log, dive-computer or scooter file;\n"
         "                                 N picks one dive of a file that holds several\n"
         "       divenav [FILE] --screenshot PNG [--size WxH]\n"
         "                                 save the window once every view has drawn\n"
         "       divenav [FILE] --plan PLAN.json\n"
         "                                 planning mode on a divenav-plan (drawn over FILE)\n"
         "       divenav [FILE] --restore ask|accept|decline\n"
         "                                 answer the offer of a session autosaved by a\n"
         "                                 run that did not close cleanly (state folder:\n"
         "                                 $DIVENAV_STATE_DIR or ~/.local/share/DiveNav)\n"
         "       divenav COMMAND [ARGS]    run headless\n"
         "       divenav --version         print the version and the git commit\n\n"
         "commands:\n";
  for (const auto& [name, command] : divenav::cli::command_table()) {
    std::cout << fmt::format("  {:<22} {}\n", name, command.summary);
  }
  std::cout << "\n`divenav help COMMAND` (or `divenav COMMAND --help`) shows a command's options;\n"
               "`divenav help --all` prints every command's help as JSON.\n";
}

// `divenav help`, `divenav help COMMAND`, `divenav help --all`.
int run_help(const std::vector<std::string>& words) {
  if (words.empty()) {
    print_help();
    return 0;
  }
  if (words.size() == 1 && words[0] == "--all") {
    std::cout << divenav::cli::all_commands_help_json(divenav::cli::version_number());
    return 0;
  }
  if (words.size() == 1 && divenav::cli::is_command(words[0])) {
    std::cout << divenav::cli::command_help(words[0]);
    return 0;
  }
  std::cerr << fmt::format("divenav help: unknown command '{}'; see divenav help\n", words[0]);
  return kUsageError;
}

// Neither a command nor an existing file: say so without trying to open a window.
int not_a_command(const std::string& word) {
  if (word.size() > 1 && word[0] == '-') {
    std::cerr << fmt::format("divenav: unknown option '{}'; see divenav help\n", word);
  } else {
    std::cerr << fmt::format("divenav: unknown command '{}'; see divenav help\n", word);
    if (word.find_first_of("./") != std::string::npos) {
      std::cerr << fmt::format("(there is no file '{}' either)\n", word);
    }
  }
  return kUsageError;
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

int open_window(int argc, char** argv) {
#ifdef DIVENAV_HAS_UI
  if (!has_display()) {
    // Qt would abort with a message about platform plugins; say what to do instead.
    std::cerr << "divenav: no display to open the window on (DISPLAY and WAYLAND_DISPLAY are "
                 "unset).\nRun it under xvfb-run, set QT_QPA_PLATFORM, or use a headless command "
                 "(divenav --help), e.g. `divenav process LOG --out DIR`.\n";
    return kUsageError;
  }
  return divenav::ui::run_main_window(argc, argv);
#else
  (void)argc;
  (void)argv;
  print_help();
  return 0;
#endif
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> words(argv + 1, argv + argc);
  if (words.empty()) return open_window(argc, argv);
  const std::string& first = words[0];
  const std::vector<std::string> rest(words.begin() + 1, words.end());
  if (first == "--help" || first == "-h") {
    print_help();
    return 0;
  }
  if (first == "--version" || first == "-V") {
    std::cout << divenav::cli::version_line() << "\n";
    return 0;
  }
  if (first == "help") return run_help(rest);
  if (divenav::cli::is_command(first)) return divenav::cli::run_command(first, rest);
#ifdef DIVENAV_HAS_UI
  if (divenav::ui::is_window_option(first)) return open_window(argc, argv);
#endif
  std::error_code error;
  if (std::filesystem::exists(first, error)) {
#ifdef DIVENAV_HAS_UI
    return open_window(argc, argv);
#else
    std::cerr << "divenav: this build has no window to open a file in; see divenav help\n";
    return kUsageError;
#endif
  }
  return not_a_command(first);
}
