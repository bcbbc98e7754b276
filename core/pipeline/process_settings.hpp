#pragma once
// What the caller of `divenav process` (the command line, the window's import dialog, a
// session) chooses; everything else is learned from the log.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "geo/earth_model.hpp"
#include "io/platform.hpp"
#include "io/sensor_log.hpp"
#include "position/diver_dead_reckoning.hpp"

namespace divenav {

// From attitude/attitude_estimate.hpp, kept out of this header (the window includes it widely).
enum class AttitudeMethod;

struct ProcessSettings {
  Platform platform = Platform::diver;
  Water water = Water::sea;
  std::optional<double> surface_pressure_hpa;
  std::optional<double> declination_deg;  // magnetic → true north; unknown = magnetic headings
  DeadReckoningSettings dead_reckoning;
  bool stride_given = false;
  bool current_given = false;
  std::vector<SurfaceFix> extra_fixes;            // --fix, besides the log's own `# fix:` lines
  std::optional<AttitudeMethod> attitude_method;  // default: kBestAttitudeMethod
  bool compare_headings = false;  // also run every attitude method for the comparison view
  // Motion modes by the rules (default) or by the learned forest (modes/learned_mode_classifier:
  // `modes_model`, or the shipped one when empty); docs/benchmarks.md compares them.
  bool learned_modes = false;
  std::string modes_model;
};

// Called with a fraction in [0, 1] and the stage's name; may be called from a worker thread.
using ProgressCallback = std::function<void(double fraction, const std::string& stage)>;

}  // namespace divenav
