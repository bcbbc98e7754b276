#include "support/window_fixture.hpp"

#include <QSignalSpy>
#include <QTest>
#include <stdexcept>

#include "main_window.hpp"
#include "support/test_paths.hpp"

namespace divenav::test {
namespace {

// Under AddressSanitizer (`./run.sh sanitize`) the demo's first start, simulation and
// reconstruction included, runs about five times slower: 82 s at load 10 against the 60 s the
// Release build is given. The waits stretch with it; what the tests check does not change.
#if defined(__SANITIZE_ADDRESS__)
constexpr int kSlowdown = 5;
#else
constexpr int kSlowdown = 1;
#endif

}  // namespace

const std::filesystem::path& small_dive_log() {
  static const std::filesystem::path log = [] {
    const auto dir = scratch_dir("ui_small_dive");
    std::string output;
    if (run_divenav(
            "simulate --scenario dive --duration 600 --rate 20 --seed 3 --out " + dir.string(),
            &output) != 0) {
      throw std::runtime_error("simulate failed: " + output);
    }
    return dir / "log.csv";
  }();
  return log;
}

bool open_and_wait(ui::MainWindow& window, const std::string& path, int timeout_ms) {
  window.resize(1400, 900);
  window.show();
  if (!QTest::qWaitForWindowExposed(&window)) return false;
  QSignalSpy finished(&window, &ui::MainWindow::load_finished);
  if (path.empty()) {
    window.open_demo();
  } else {
    window.open_path(QString::fromStdString(path));
  }
  if (!finished.wait(timeout_ms * kSlowdown)) return false;
  QTest::qWait(100);  // let the views paint
  return finished.first().first().toBool();
}

}  // namespace divenav::test
