#include "main_window_entry.hpp"

#include <QApplication>
#include <QFileInfo>
#include <QImage>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "app_setup.hpp"
#include "main_window.hpp"
#include "vtk/gl_warm_up.hpp"
#include "window/stall_watch.hpp"
#include "window/step_trace.hpp"
#include "window/window_screenshot.hpp"

namespace divenav::ui {

namespace {

struct WindowOptions {
  std::optional<std::string> file;
  std::optional<std::string> screenshot;
  std::optional<QSize> size;
  std::size_t dive_number = 0;  // 0: ask when the file holds several
  // How to answer the offer of a session autosaved by a run that did not close cleanly.
  std::optional<MainWindow::RestoreAnswer> restore;
  std::optional<std::string> plan;  // a divenav-plan to open in the planning mode
};

std::optional<QSize> parse_size(const std::string& text) {
  int width = 0;
  int height = 0;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%dx%d%c", &width, &height, &tail) != 2 || width < 200 ||
      height < 150) {
    return std::nullopt;
  }
  return QSize(width, height);
}

// Throws std::invalid_argument with what is wrong.
WindowOptions parse_options(int argc, char** argv) {
  WindowOptions options;
  const std::vector<std::string> words(argv + 1, argv + argc);
  for (std::size_t i = 0; i < words.size(); ++i) {
    const std::string& word = words[i];
    const auto value = [&]() -> const std::string& {
      if (i + 1 >= words.size()) throw std::invalid_argument(word + " needs a value");
      return words[++i];
    };
    if (word == "--screenshot") {
      options.screenshot = value();
    } else if (word == "--size") {
      options.size = parse_size(value());
      if (!options.size) throw std::invalid_argument("--size wants WIDTHxHEIGHT, e.g. 1280x800");
    } else if (word == "--dive") {
      const std::string& number = value();
      char tail = 0;
      unsigned long n = 0;
      if (std::sscanf(number.c_str(), "%lu%c", &n, &tail) != 1 || n == 0)
        throw std::invalid_argument("--dive wants a dive number from 1, not '" + number + "'");
      options.dive_number = n;
    } else if (word == "--plan") {
      options.plan = value();
      if (!std::filesystem::exists(*options.plan))
        throw std::invalid_argument("--plan: there is no file " + *options.plan);
    } else if (word == "--restore") {
      const std::string& answer = value();
      if (answer == "ask") {
        options.restore = MainWindow::RestoreAnswer::ask;
      } else if (answer == "accept") {
        options.restore = MainWindow::RestoreAnswer::accept;
      } else if (answer == "decline") {
        options.restore = MainWindow::RestoreAnswer::decline;
      } else {
        throw std::invalid_argument("--restore is ask, accept or decline, not '" + answer + "'");
      }
    } else if (word.rfind("--", 0) == 0) {
      throw std::invalid_argument("unknown option " + word);
    } else if (options.file) {
      throw std::invalid_argument("give one FILE to open (or none for the demo dive)");
    } else if (!std::filesystem::exists(word)) {
      // Neither a command (main.cpp checked) nor a file: most likely a typo.
      throw std::invalid_argument("'" + word + "' is neither a command nor a file");
    } else {
      options.file = word;
    }
  }
  return options;
}

// When the window was constructed and when show() returned (s after start): show() creates the
// OpenGL context (loading the GL driver) and paints the first frame, all before the event loop
// runs, so it is part of the first stall the heartbeat sees.
struct StartupTimes {
  double created_s = 0.0;
  double shown_s = 0.0;
};
StartupTimes startup_times;

// Saves the picture the WindowScreenshot took and quits with 0 (1 when it cannot be written,
// or when the window could not show the file).
void save_screenshot_and_quit(WindowScreenshot& shot, const MainWindow& window,
                              const StallWatch& stalls, const QString& png_path) {
  QObject::connect(&shot, &WindowScreenshot::failed, [](const QString& reason) {
    std::cerr << "divenav: " << reason.toStdString() << "; no screenshot\n";
    QCoreApplication::exit(1);
  });
  QObject::connect(&shot, &WindowScreenshot::taken,
                   [&window, &stalls, png_path](const QImage& image, const ScreenshotTimes& times) {
                     if (image.isNull() || !image.save(png_path, "PNG")) {
                       std::cerr << "divenav: could not write " << png_path.toStdString() << "\n";
                       QCoreApplication::exit(1);
                       return;
                     }
                     std::printf(
                         "wrote %s (%dx%d) of \"%s\": window created %.2f s and shown %.2f s, dive "
                         "loaded %.1f s "
                         "and every view drawn %.1f s after start; longest GUI-thread stall %.0f "
                         "ms (ending %.1f "
                         "s after start)\n",
                         png_path.toLocal8Bit().constData(), image.width(), image.height(),
                         window.windowTitle().toLocal8Bit().constData(), startup_times.created_s,
                         startup_times.shown_s, times.loaded_s, times.drawn_s,
                         stalls.longest_stall_ms(), stalls.longest_stall_end_ms() / 1000.0);
                     std::fflush(stdout);
                     QCoreApplication::exit(0);
                   });
}

}  // namespace

bool is_window_option(const std::string& word) {
  return word == "--screenshot" || word == "--size" || word == "--dive" || word == "--restore" ||
         word == "--plan";
}

int run_main_window(int argc, char** argv) {
  WindowOptions options;
  try {
    options = parse_options(argc, argv);
  } catch (const std::invalid_argument& error) {
    std::cerr << "divenav: " << error.what() << " (see divenav --help)\n";
    return 2;
  }
  // Before Qt opens its own connection to the X server (see gl_warm_up.hpp).
  GlWarmUp gl_warm_up;
  set_default_surface_format();
  QApplication application(argc, argv);
  set_application_identity();
  const StallWatch stalls;
  // A screenshot is of the window as it opens the first time, not as it was left.
  std::optional<StepTrace> construct_step(std::in_place, "window constructed");
  MainWindow window(nullptr,
                    options.screenshot ? MainWindow::Layout::fresh : MainWindow::Layout::restored);
  construct_step.reset();
  if (options.size) window.resize(*options.size);
  // With a plan and no file, the planning mode opens on the plan alone (no demo dive).
  const bool plan_only = options.plan && !options.file;
  if (options.screenshot) {
    const QString png = QFileInfo(QString::fromStdString(*options.screenshot)).absoluteFilePath();
    auto* shot = new WindowScreenshot(window, stalls);
    save_screenshot_and_quit(*shot, window, stalls, png);
    if (plan_only) {
      shot->after_plan_evaluated();
    } else {
      shot->after_dive_drawn();
    }
  }
  // A screenshot leaves no trace and ignores a crashed session, unless --restore is given.
  const bool keeps_session = !options.screenshot || options.restore;
  if (keeps_session) window.start_autosave();
  startup_times.created_s = stalls.elapsed_ms() / 1000.0;
  {
    const StepTrace step("window.show()");
    window.show();
  }
  startup_times.shown_s = stalls.elapsed_ms() / 1000.0;
  if (keeps_session &&
      window.offer_restore(options.restore.value_or(MainWindow::RestoreAnswer::ask))) {
    // The restored session is what the user had open.
  } else if (plan_only) {
    // Nothing to load: the plan is opened below.
  } else if (options.file) {
    window.open_path(QFileInfo(QString::fromLocal8Bit(options.file->c_str())).absoluteFilePath(),
                     {}, options.dive_number);
  } else {
    window.open_demo();
  }
  if (options.plan)
    window.open_plan(QFileInfo(QString::fromStdString(*options.plan)).absoluteFilePath());
  return application.exec();
}

}  // namespace divenav::ui
