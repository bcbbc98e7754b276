#include "formats/dive_file.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "io/input_error.hpp"

namespace divenav {

std::string to_string(FixKind kind) {
  switch (kind) {
    case FixKind::entry:
      return "entry";
    case FixKind::exit:
      return "exit";
    case FixKind::gps:
      return "gps";
    case FixKind::site:
      return "site";
  }
  return "?";
}

double DiveRecord::duration_s() const {
  if (!samples.empty()) return samples.back().t_s - std::min(0.0, samples.front().t_s);
  if (!route.empty()) return route.back().t_s - std::min(0.0, route.front().t_s);
  return 0.0;
}

double DiveRecord::max_depth_m() const {
  double deepest = std::numeric_limits<double>::quiet_NaN();
  for (const DiveSample& sample : samples) {
    if (!std::isnan(sample.depth_m) && !(sample.depth_m <= deepest)) deepest = sample.depth_m;
  }
  return deepest;
}

double DiveRecord::route_length_m() const {
  double length = 0.0;
  for (std::size_t i = 1; i < route.size(); ++i) {
    length +=
        std::hypot(route[i].north_m - route[i - 1].north_m, route[i].east_m - route[i - 1].east_m,
                   route[i].depth_m - route[i - 1].depth_m);
  }
  return length;
}

DiveFile one_dive_file(std::string format, std::string source, DiveRecord dive) {
  DiveFile file;
  file.format = std::move(format);
  file.source = std::move(source);
  file.dives.push_back(std::move(dive));
  return file;
}

DiveFile imu_recording_file(std::string format, SensorLog log, std::optional<double> start_utc_s) {
  DiveRecord dive;
  dive.start_utc_s = start_utc_s;
  dive.computer = log.device;
  for (const SurfaceFix& fix : log.fixes) {
    dive.fixes.push_back({fix.t_s, fix.lat_deg, fix.lon_deg, FixKind::gps});
  }
  std::string source = log.source;
  DiveFile file = one_dive_file(std::move(format), std::move(source), std::move(dive));
  file.imu = std::move(log);
  return file;
}

const DiveRecord& pick_dive(const DiveFile& file, std::size_t dive_number) {
  if (file.dives.empty()) throw InputError(file.source, 0, 0, "the file holds no dive");
  if (dive_number < 1 || dive_number > file.dives.size()) {
    throw InputError(file.source, 0, 0,
                     "--dive " + std::to_string(dive_number) + ": the file holds " +
                         std::to_string(file.dives.size()) + " dive(s), numbered from 1");
  }
  return file.dives[dive_number - 1];
}

}  // namespace divenav
