#pragma once
// How long each step of opening the window and taking a dive lasts, on whichever thread runs it:
// with DIVENAV_TRACE_STEPS=1 in the environment every step prints one line to stderr
// ("step <name>: <ms> ms on <thread> ending <s> s after start"). This is how the GUI-thread
// stalls in docs/benchmarks-ui.md are split into their causes; without the variable a step
// costs one clock read.
#include <QElapsedTimer>

namespace divenav::ui {

class StepTrace {
 public:
  explicit StepTrace(const char* name);
  ~StepTrace();
  StepTrace(const StepTrace&) = delete;
  StepTrace& operator=(const StepTrace&) = delete;

  [[nodiscard]] static bool enabled();

 private:
  const char* name_;
  QElapsedTimer clock_;
};

}  // namespace divenav::ui
