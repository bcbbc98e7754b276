#include "formats/fit_dive.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

#include "io/input_error.hpp"

namespace divenav {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

enum FitGlobal : std::uint16_t {
  kFileId = 0,
  kSession = 18,
  kRecord = 20,
  kEvent = 21,
  kDiveSummary = 268,
};

struct FitRecordRow {
  double t_fit_s;
  double depth_m;
  double temp_c;
  double lat_deg;
  double lon_deg;
};

struct FitSession {
  double start_fit_s = kNaN;
  double elapsed_s = kNaN;
  double entry_lat = kNaN, entry_lon = kNaN, exit_lat = kNaN, exit_lon = kNaN;
  double max_depth_m = kNaN;
  double bottom_time_s = kNaN;
};

struct FitEvent {
  double t_fit_s;
  double event;
  double type;
};

// A FIT number as written, whole: a field declared float or 64-bit may hold values no int holds,
// so no cast (undefined outside int's range; found by fuzz_fit).
std::string whole_number_text(double value) {
  char text[64];
  std::snprintf(text, sizeof text, "%.0f", value);
  return text;
}

std::string manufacturer_name(double id) {
  if (id == 1) return "Garmin";
  if (id == 23) return "Suunto";
  return std::isnan(id) ? "" : "FIT manufacturer " + whole_number_text(id);
}

void add_position(DiveRecord& dive, double t_s, double lat, double lon, FixKind kind) {
  if (std::isnan(lat) || std::isnan(lon)) return;
  dive.fixes.push_back({t_s, lat, lon, kind});
}

DiveRecord dive_of_session(const FitSession& session, const std::vector<FitRecordRow>& records,
                           const std::vector<FitEvent>& events, double end_fit_s) {
  DiveRecord dive;
  const double start = session.start_fit_s;
  dive.start_utc_s = start + kFitEpochUnixS;
  if (!std::isnan(session.elapsed_s)) dive.declared_duration_s = session.elapsed_s;
  if (!std::isnan(session.max_depth_m)) dive.declared_max_depth_m = session.max_depth_m;
  add_position(dive, 0.0, session.entry_lat, session.entry_lon, FixKind::entry);
  for (const FitRecordRow& row : records) {
    if (row.t_fit_s < start || row.t_fit_s > end_fit_s) continue;
    const double t_s = row.t_fit_s - start;
    if (!std::isnan(row.depth_m)) dive.samples.push_back({t_s, row.depth_m, row.temp_c, kNaN});
    add_position(dive, t_s, row.lat_deg, row.lon_deg, FixKind::gps);
  }
  const double exit_t = std::isnan(session.elapsed_s) ? dive.duration_s() : session.elapsed_s;
  add_position(dive, exit_t, session.exit_lat, session.exit_lon, FixKind::exit);
  for (const FitEvent& event : events) {
    if (event.t_fit_s < start || event.t_fit_s > end_fit_s) continue;
    dive.events.push_back({event.t_fit_s - start, "fit-event " + whole_number_text(event.event),
                           std::isnan(event.type) ? "" : whole_number_text(event.type)});
  }
  return dive;
}

}  // namespace

double semicircles_to_degrees(double semicircles) {
  return semicircles * (180.0 / 2147483648.0);
}

DiveFile parse_fit_dives(std::string_view bytes, const std::string& source) {
  std::vector<FitRecordRow> records;
  std::vector<FitSession> sessions;
  std::vector<FitEvent> events;
  std::vector<std::pair<double, double>> summaries;  // (max depth, bottom time) per session
  std::string computer;
  decode_fit(bytes, source, [&](const FitMessage& m) {
    const double t = m.timestamp ? static_cast<double>(*m.timestamp) : kNaN;
    switch (m.global) {
      case kRecord:
        if (std::isnan(t)) return;
        records.push_back({t, m.number(92) / 1000.0, m.number(13),
                           semicircles_to_degrees(m.number(0)),
                           semicircles_to_degrees(m.number(1))});
        break;
      case kSession: {
        FitSession session;
        session.start_fit_s = m.number(2);
        session.elapsed_s = m.number(7) / 1000.0;
        session.entry_lat = semicircles_to_degrees(m.number(3));
        session.entry_lon = semicircles_to_degrees(m.number(4));
        session.exit_lat = semicircles_to_degrees(m.number(38));
        session.exit_lon = semicircles_to_degrees(m.number(39));
        if (std::isnan(session.start_fit_s)) session.start_fit_s = t;
        sessions.push_back(session);
        break;
      }
      case kDiveSummary:
        if (m.number(0) == static_cast<double>(kSession))
          summaries.push_back({m.number(3) / 1000.0, m.number(11) / 1000.0});
        break;
      case kEvent:
        events.push_back({t, m.number(0), m.number(1)});
        break;
      case kFileId:
        computer = manufacturer_name(m.number(1));
        break;
      default:
        break;
    }
  });
  DiveFile file;
  file.format = "fit";
  file.source = source;
  if (sessions.empty() && !records.empty()) {  // a file without session: one dive of all records
    FitSession whole;
    whole.start_fit_s = records.front().t_fit_s;
    sessions.push_back(whole);
  }
  for (std::size_t i = 0; i < sessions.size(); ++i) {
    if (i < summaries.size()) {
      sessions[i].max_depth_m = summaries[i].first;
      sessions[i].bottom_time_s = summaries[i].second;
    }
    const double end = std::isnan(sessions[i].elapsed_s)
                           ? std::numeric_limits<double>::infinity()
                           : sessions[i].start_fit_s + sessions[i].elapsed_s;
    if (std::isnan(sessions[i].start_fit_s)) {
      throw InputError(source, 0, 0, "session " + std::to_string(i + 1) + " has no start time");
    }
    file.dives.push_back(dive_of_session(sessions[i], records, events, end));
    file.dives.back().computer = computer;
  }
  if (file.dives.empty())
    throw InputError(source, 0, 0, "a FIT file without records or sessions: no dive in it");
  return file;
}

}  // namespace divenav
