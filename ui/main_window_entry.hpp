#pragma once
// The window's entry point for app/main.cpp. Qt-free on purpose: the executable's other sources
// never see a Qt or VTK header.

#include <string>

namespace divenav::ui {

// `divenav` opens the window on the demo dive; `divenav FILE` opens a log, a track.csv or a
// saved session. `--screenshot PNG` waits until every view has drawn the dive, saves the window
// to PNG, prints how long that took and the longest time the window did not answer, and quits
// (0 when saved; 1 with the reason when FILE cannot be opened or the PNG written);
// `--size WxH` sets the window's size. Returns the application's exit code.
int run_main_window(int argc, char** argv);

// An option of the window's (--screenshot, --size) rather than an unknown one.
[[nodiscard]] bool is_window_option(const std::string& word);

}  // namespace divenav::ui
