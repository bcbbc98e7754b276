#include "formats/dive_inspection.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "formats/route_track.hpp"
#include "formats/utc_time.hpp"
#include "geo/georeference.hpp"
#include "pipeline/depth_from_pressure.hpp"

namespace divenav {
namespace {

using nlohmann::json;

json number_or_null(double value, double scale = 1000.0) {
  if (std::isnan(value)) return nullptr;
  return std::round(value * scale) / scale;
}

double median_interval_s(const std::vector<double>& t_s) {
  std::vector<double> intervals;
  for (std::size_t i = 1; i < t_s.size(); ++i) {
    if (t_s[i] > t_s[i - 1]) intervals.push_back(t_s[i] - t_s[i - 1]);
  }
  if (intervals.empty()) return std::nan("");
  std::nth_element(intervals.begin(),
                   intervals.begin() + static_cast<std::ptrdiff_t>(intervals.size() / 2),
                   intervals.end());
  return intervals[intervals.size() / 2];
}

json fixes_json(const DiveRecord& dive) {
  json fixes = json::array();
  for (const DiveFix& fix : dive.fixes) {
    fixes.push_back({{"t_s", number_or_null(fix.t_s)},
                     {"lat", number_or_null(fix.lat_deg, 1e8)},
                     {"lon", number_or_null(fix.lon_deg, 1e8)},
                     {"kind", to_string(fix.kind)}});
  }
  return fixes;
}

// How far the device's route ends from the first GPS fix after it, with the route placed at the
// entry fix: the route's own drift, seen where the diver surfaced. NaN without both fixes.
double route_end_to_fix_m(const DiveRecord& dive) {
  const DiveFix* entry = nullptr;
  const DiveFix* after = nullptr;
  for (const DiveFix& fix : dive.fixes) {
    if (fix.kind == FixKind::entry && !entry) entry = &fix;
    if (fix.kind == FixKind::gps && !after && fix.t_s >= dive.route.back().t_s) after = &fix;
  }
  if (!entry || !after) return std::nan("");
  const Georeference georeference(entry->lat_deg, entry->lon_deg);
  const Eigen::Vector3d fix = georeference.to_enu_m(after->lat_deg, after->lon_deg);
  return std::hypot(fix.x() - dive.route.back().east_m, fix.y() - dive.route.back().north_m);
}

json dive_json(const DiveRecord& dive, std::size_t number) {
  std::vector<double> sample_times;
  for (const DiveSample& sample : dive.samples) sample_times.push_back(sample.t_s);
  json out = {{"number", number},
              {"start_utc", dive.start_utc_s ? json(format_iso8601_utc(*dive.start_utc_s, true))
                                             : json(nullptr)},
              {"start_is_local_time", dive.start_is_local},
              {"computer", dive.computer},
              {"duration_s", number_or_null(dive.duration_s())},
              {"max_depth_m", number_or_null(dive.max_depth_m())},
              {"samples", dive.samples.size()},
              {"sample_interval_s", number_or_null(median_interval_s(sample_times))},
              {"fixes", fixes_json(dive)},
              {"events", dive.events.size()}};
  if (!dive.site.empty()) out["site"] = dive.site;
  if (!dive.other_computers.empty()) out["other_computers"] = dive.other_computers;
  if (dive.declared_duration_s)
    out["declared_duration_s"] = number_or_null(*dive.declared_duration_s);
  if (dive.declared_max_depth_m)
    out["declared_max_depth_m"] = number_or_null(*dive.declared_max_depth_m);
  if (!dive.route.empty()) {
    out["route"] = {{"points", dive.route.size()},
                    {"length_m", number_or_null(dive.route_length_m())}};
    out["route"]["end_to_next_gps_fix_m"] = number_or_null(route_end_to_fix_m(dive), 100);
    if (dive.declared_route_length_m)
      out["route"]["declared_length_m"] = number_or_null(*dive.declared_route_length_m);
    // The route corrected by the fixes (position/route_drift.hpp): how far the last fix was from
    // where the route put the diver, how many fixes were used, the learnt drift scale λ and the
    // 95 % ellipse at the route's end.
    const RouteTrack corrected = corrected_route_track(dive);
    const ErrorEllipse end = ellipse_95(corrected.track.cov_en_m2.back());
    out["route"]["correction"] = {
        {"fixes_used", corrected.drift.fixes_used},
        {"closure_m", number_or_null(corrected.drift.closure_m, 100)},
        {"drift_scale", number_or_null(corrected.drift.drift_scale, 100)},
        {"end_ellipse95_semi_major_m", number_or_null(end.semi_major_m, 100)},
        {"notes", corrected.drift.notes}};
  }
  return out;
}

// Rate of a channel with NaN where it did not sample: samples per second of the log.
double channel_rate_hz(const std::vector<double>& values, double duration_s) {
  const auto count =
      std::count_if(values.begin(), values.end(), [](double v) { return !std::isnan(v); });
  return duration_s > 0.0 ? static_cast<double>(count) / duration_s : std::nan("");
}

json imu_json(const SensorLog& log) {
  const double interval = log.median_interval_s();
  const double row_rate = interval > 0.0 ? 1.0 / interval : std::nan("");
  json sensors = json::array();
  sensors.push_back({{"name", "accelerometer"}, {"rate_hz", number_or_null(row_rate, 100)}});
  sensors.push_back({{"name", "gyroscope"}, {"rate_hz", number_or_null(row_rate, 100)}});
  if (log.has_mag())
    sensors.push_back({{"name", "magnetometer"}, {"rate_hz", number_or_null(row_rate, 100)}});
  json out = {{"rows", log.size()},
              {"duration_s", number_or_null(log.duration_s())},
              {"device", log.device}};
  if (log.has_pressure()) {
    sensors.push_back(
        {{"name", "barometer"},
         {"rate_hz", number_or_null(channel_rate_hz(log.pressure_hpa, log.duration_s()), 100)}});
    // Depth as `process` would take it (sea water, surface pressure from the first seconds).
    const DepthEstimate depth = depth_from_pressure(log.t_s, log.pressure_hpa, DepthSettings{});
    double deepest = std::nan("");
    for (const double d : depth.depth_m) {
      if (!std::isnan(d) && !(d <= deepest)) deepest = d;
    }
    out["max_depth_from_pressure_m"] = number_or_null(deepest);
  }
  if (log.has_depth())
    sensors.push_back(
        {{"name", "depth"},
         {"rate_hz", number_or_null(channel_rate_hz(log.depth_m, log.duration_s()), 100)}});
  if (log.has_temperature())
    sensors.push_back(
        {{"name", "temperature"},
         {"rate_hz", number_or_null(channel_rate_hz(log.temp_c, log.duration_s()), 100)}});
  out["sensors"] = sensors;
  out["fixes"] = log.fixes.size();
  return out;
}

}  // namespace

json inspect_dive_file(const DiveFile& file) {
  json out = {{"file", file.source}, {"format", file.format}, {"dives", json::array()}};
  for (std::size_t i = 0; i < file.dives.size(); ++i)
    out["dives"].push_back(dive_json(file.dives[i], i + 1));
  if (file.imu) {
    out["imu"] = imu_json(*file.imu);
    // An IMU recording's duration and depth come from its rows, not from a profile.
    json& dive = out["dives"][0];
    dive["duration_s"] = out["imu"]["duration_s"];
    if (out["imu"].contains("max_depth_from_pressure_m"))
      dive["max_depth_m"] = out["imu"]["max_depth_from_pressure_m"];
  }
  std::vector<std::string> warnings = file.warnings;
  if (file.imu)
    warnings.insert(warnings.end(), file.imu->warnings.begin(), file.imu->warnings.end());
  out["warnings"] = warnings;
  return out;
}

std::string format_inspection(const json& inspection) {
  std::ostringstream out;
  const auto text = [](const json& value) {
    if (value.is_null()) return std::string("unknown");
    if (!value.is_number_float()) return value.dump();
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.10g", value.get<double>());
    return std::string(buffer);
  };
  out << inspection["file"].get<std::string>() << ": " << inspection["format"].get<std::string>()
      << ", " << inspection["dives"].size() << " dive(s)\n";
  for (const json& dive : inspection["dives"]) {
    out << "dive " << dive["number"] << ": start "
        << (dive["start_utc"].is_null() ? "unknown" : dive["start_utc"].get<std::string>())
        << (dive["start_is_local_time"].get<bool>() ? " (wall clock, zone unknown)" : "")
        << ", duration " << text(dive["duration_s"]) << " s, max depth "
        << text(dive["max_depth_m"]) << " m, " << dive["samples"] << " samples, " << dive["events"]
        << " events";
    if (!dive["computer"].get<std::string>().empty())
      out << ", " << dive["computer"].get<std::string>();
    out << "\n";
    if (dive.contains("site")) out << "  site: " << dive["site"].get<std::string>() << "\n";
    if (dive.contains("route")) {
      const json& route = dive["route"];
      out << "  route: " << route["points"] << " points, " << text(route["length_m"]) << " m";
      const json& correction = route["correction"];
      if (correction["fixes_used"].get<int>() > 0) {
        out << "; corrected by " << correction["fixes_used"] << " fixes (closure "
            << text(correction["closure_m"]) << " m, drift scale "
            << text(correction["drift_scale"]) << ", end ellipse 95 % "
            << text(correction["end_ellipse95_semi_major_m"]) << " m)";
      }
      out << "\n";
      for (const json& note : correction["notes"])
        out << "  note: " << note.get<std::string>() << "\n";
    }
    for (const json& fix : dive["fixes"]) {
      out << "  fix (" << fix["kind"].get<std::string>() << "): t=" << text(fix["t_s"])
          << " s lat=" << text(fix["lat"]) << " lon=" << text(fix["lon"]) << "\n";
    }
  }
  if (inspection.contains("imu")) {
    const json& imu = inspection["imu"];
    out << "IMU: " << imu["rows"] << " rows over " << text(imu["duration_s"]) << " s;";
    for (const json& sensor : imu["sensors"]) {
      out << " " << sensor["name"].get<std::string>() << " " << text(sensor["rate_hz"]) << " Hz";
    }
    out << "\n";
  }
  for (const json& warning : inspection["warnings"])
    out << "warning: " << warning.get<std::string>() << "\n";
  return out.str();
}

}  // namespace divenav
