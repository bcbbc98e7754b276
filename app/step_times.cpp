#include "step_times.hpp"

#include <fmt/format.h>

#include <ostream>
#include <utility>

namespace divenav::cli {

void StepTimes::begin(std::string name) {
  end();
  open_name_ = std::move(name);
  open_since_ = Clock::now();
  open_ = true;
}

void StepTimes::end() {
  if (!open_) return;
  const std::chrono::duration<double> wall = Clock::now() - open_since_;
  steps_.push_back({std::move(open_name_), wall.count()});
  open_ = false;
}

void StepTimes::print(std::ostream& out) const {
  double total_s = 0.0;
  for (const Step& step : steps_) {
    out << fmt::format("  {:<26} {:7.3f} s\n", step.name, step.wall_s);
    total_s += step.wall_s;
  }
  out << fmt::format("  {:<26} {:7.3f} s\n", "total", total_s);
}

}  // namespace divenav::cli
