// One QApplication for all UI tests, created the way the window creates it.
#include <gtest/gtest.h>

#include <unistd.h>
#include <QApplication>
#include <QStandardPaths>
#include <cstdlib>
#include <iostream>
#include <vector>

#include "app_setup.hpp"

namespace {

// Without an X server the tests restart themselves under xvfb-run (./run.sh already provides
// one; this is for a developer running the binary or ctest by hand).
[[noreturn]] void restart_under_xvfb(int argc, char** argv) {
  std::vector<char*> words{const_cast<char*>("xvfb-run"), const_cast<char*>("-a"),
                           const_cast<char*>("-s"), const_cast<char*>("-screen 0 1280x1024x24")};
  for (int i = 0; i < argc; ++i) words.push_back(argv[i]);
  words.push_back(nullptr);
  execvp("xvfb-run", words.data());
  std::cerr << "divenav_ui_tests needs an X server for the 3-D view and xvfb-run was not found:\n"
               "  install xvfb and xauth, or run under xvfb-run -a -s \"-screen 0 1280x1024x24\"\n";
  std::exit(1);
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<char*> original(argv, argv + argc);
  testing::InitGoogleTest(&argc, argv);
  if (GTEST_FLAG_GET(list_tests)) return RUN_ALL_TESTS();  // test discovery: no display needed
  if (std::getenv("DISPLAY") == nullptr) {
    restart_under_xvfb(static_cast<int>(original.size()), const_cast<char**>(original.data()));
  }
  divenav::ui::set_default_surface_format();
  QApplication application(argc, argv);
  divenav::ui::set_application_identity();
  // Settings and the demo cache go to a test folder (~/.qttest), not the user's.
  QStandardPaths::setTestModeEnabled(true);
  return RUN_ALL_TESTS();
}
