#include "window/step_trace.hpp"

#include <QCoreApplication>
#include <QThread>
#include <chrono>
#include <cstdio>
#include <cstdlib>

namespace divenav::ui {

namespace {
// The process's start, near enough: static initialisation of the executable.
const auto process_start = std::chrono::steady_clock::now();
}  // namespace

bool StepTrace::enabled() {
  static const bool on = [] {
    const char* value = std::getenv("DIVENAV_TRACE_STEPS");
    return value != nullptr && *value != '\0' && *value != '0';
  }();
  return on;
}

StepTrace::StepTrace(const char* name) : name_(name) {
  if (enabled()) clock_.start();
}

StepTrace::~StepTrace() {
  if (!enabled()) return;
  const double ms = static_cast<double>(clock_.nsecsElapsed()) / 1e6;
  const double end_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - process_start).count();
  const QCoreApplication* app = QCoreApplication::instance();
  const bool gui = app == nullptr || QThread::currentThread() == app->thread();
  std::fprintf(stderr, "step %s: %.1f ms on the %s thread, ending %.3f s after start\n", name_, ms,
               gui ? "GUI" : "worker", end_s);
}

}  // namespace divenav::ui
