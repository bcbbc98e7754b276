#pragma once
// Wall time of each step of a command, for `divenav process --timings`: where a long log's
// seconds go (reading, each pipeline stage, writing), measured in the user's own run.
#include <chrono>
#include <iosfwd>
#include <string>
#include <vector>

namespace divenav::cli {

class StepTimes {
 public:
  // Ends the step in progress (if any) and starts one called `name`.
  void begin(std::string name);
  // Ends the step in progress.
  void end();
  // One line per step, "  NAME  SECONDS s", then the total.
  void print(std::ostream& out) const;

 private:
  struct Step {
    std::string name;
    double wall_s = 0.0;
  };
  using Clock = std::chrono::steady_clock;
  std::vector<Step> steps_;
  std::string open_name_;
  Clock::time_point open_since_{};
  bool open_ = false;
};

}  // namespace divenav::cli
