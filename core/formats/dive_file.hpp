#pragma once
// What every dive-log reader returns (docs/formats.md, "Dive logs"): the dives of one file, each
// with its depth profile, GPS fixes in degrees, events and, when the device keeps one, its own
// route. Phone loggers carry IMU rows instead, as the native SensorLog the pipeline processes.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "io/sensor_log.hpp"

namespace divenav {

// One profile sample. NaN = not recorded at this time (values are carried forward where the
// format says a missing value means "unchanged", e.g. Subsurface's temp and bearing).
struct DiveSample {
  double t_s = 0.0;  // since the dive's start
  double depth_m = 0.0;
  double temp_c = 0.0;
  double bearing_deg = 0.0;  // compass heading, degrees clockwise from (magnetic) north
};

// What a position is: where the diver went in, came out, a fix logged on the way, or only the
// dive site's catalogue position.
enum class FixKind { entry, exit, gps, site };
[[nodiscard]] std::string to_string(FixKind kind);

struct DiveFix {
  double t_s = 0.0;  // since the dive's start; NaN for a site position
  double lat_deg = 0.0;
  double lon_deg = 0.0;
  FixKind kind = FixKind::gps;
};

struct DiveEvent {
  double t_s = 0.0;
  std::string name;
  std::string value;  // as written (e.g. a heading in degrees), empty when none
};

// The device's own route (Suunto DiveRoute, a scooter console), metres from its start.
struct RoutePoint {
  double t_s = 0.0;
  double north_m = 0.0;
  double east_m = 0.0;
  double depth_m = 0.0;     // positive down
  double course_deg = 0.0;  // NaN when the device does not log one
  double speed_mps = 0.0;   // NaN when the device does not log one
};

// A device's re-fix at the surface (a scooter console's GPS): the jump it made, which the reader
// takes out of the route so the route stays continuous. The jumps so far are the drift the route
// had accumulated since its start.
struct RouteRefix {
  double t_s = 0.0;
  double north_m = 0.0;
  double east_m = 0.0;
};

struct DiveRecord {
  std::optional<double> start_utc_s;  // Unix seconds; nullopt when the file gives no clock time
  bool start_is_local = false;  // the file writes a wall-clock time without zone (taken as UTC)
  std::string computer;         // model / device name (the first dive computer's)
  std::vector<std::string> other_computers;  // further dive computers of the same dive
  std::string site;                          // dive-site name, when given
  std::vector<DiveSample> samples;
  std::vector<DiveFix> fixes;
  std::vector<DiveEvent> events;
  std::vector<RoutePoint> route;
  std::vector<RouteRefix> route_refixes;
  // When the device's route stops being the diver's (Suunto: the surfacing); nullopt = its end.
  std::optional<double> route_end_s;
  std::optional<double> declared_duration_s;      // the file's own figure, for comparison
  std::optional<double> declared_max_depth_m;     // the file's own figure, for comparison
  std::optional<double> declared_route_length_m;  // Suunto DiveRouteDistance, Seacraft Distance

  [[nodiscard]] double duration_s() const;      // from the samples (route when no samples)
  [[nodiscard]] double max_depth_m() const;     // NaN without depth samples
  [[nodiscard]] double route_length_m() const;  // 3-D length of the route, 0 without one
};

struct DiveFile {
  std::string format;  // e.g. "suunto-json", "fit", "subsurface-xml"
  std::string source;  // file name, for messages
  std::vector<DiveRecord> dives;
  std::optional<SensorLog> imu;       // phone loggers and the native CSV
  std::vector<std::string> warnings;  // "FILE:LINE:COL: text"
};

// A file of one dive, as most devices write.
[[nodiscard]] DiveFile one_dive_file(std::string format, std::string source, DiveRecord dive);

// A phone or IMU recording: one dive whose fixes are the log's, and the log itself.
[[nodiscard]] DiveFile imu_recording_file(std::string format, SensorLog log,
                                          std::optional<double> start_utc_s);

// The dive a `--dive N` (1-based) picks; throws InputError naming the file and how many it has.
[[nodiscard]] const DiveRecord& pick_dive(const DiveFile& file, std::size_t dive_number);

}  // namespace divenav
