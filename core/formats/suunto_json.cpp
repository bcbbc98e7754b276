#include "formats/suunto_json.hpp"

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <numbers>

#include "formats/json_positions.hpp"
#include "formats/json_text.hpp"
#include "formats/text_position.hpp"
#include "formats/utc_time.hpp"
#include "io/input_error.hpp"

namespace divenav {
namespace {

using nlohmann::json;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kKelvinToCelsius = 273.15;
constexpr double kDegreesPerRadian = 180.0 / std::numbers::pi;

// A parse in progress: the text (for positions), the samples and what has been gathered.
class SuuntoParser {
 public:
  SuuntoParser(std::string_view text, std::string source)
      : text_(text), source_(std::move(source)) {}
  DiveFile run();

 private:
  [[noreturn]] void fail(std::size_t index, const std::string& what) const {
    const std::size_t offset = index < offsets_.size() ? offsets_[index] : 0;
    const TextPosition at = position_of_offset(text_, offset);
    throw InputError(source_, at.line, at.column,
                     "DeviceLog.Samples[" + std::to_string(index) + "]: " + what);
  }
  double time_of(const json& sample, std::size_t index) const;
  static double number_or_nan(const json& value) {
    return value.is_number() ? value.get<double>() : kNaN;
  }
  void find_start(const json& samples);
  void read_sample(const json& sample, std::size_t index);
  void read_events(const json& sample, double t_s);
  void read_header(const json& header);

  std::string_view text_;
  std::string source_;
  std::vector<std::size_t> offsets_;
  DiveRecord dive_;
  double start_s_ = kNaN;
  double temp_c_ = kNaN;  // the last temperature, carried onto the depth samples
};

double SuuntoParser::time_of(const json& sample, std::size_t index) const {
  const auto it = sample.find("TimeISO8601");
  if (it == sample.end() || !it->is_string()) fail(index, "a sample without TimeISO8601");
  const std::string& text = it->get_ref<const std::string&>();
  const auto t = parse_iso8601_utc(text);
  if (!t) fail(index, "TimeISO8601 " + quote_escaped(text) + " is not an ISO 8601 time");
  return *t;
}

// The dive starts at DiveEvents.DiveStatus true (Nautic, Ocean) or at an Events[] state
// "Dive Active" (EON); else at the first sample.
void SuuntoParser::find_start(const json& samples) {
  for (std::size_t i = 0; i < samples.size() && std::isnan(start_s_); ++i) {
    const json& sample = samples[i];
    if (!sample.is_object()) fail(i, "a sample that is not an object");
    const auto dive_events = sample.find("DiveEvents");
    if (dive_events != sample.end() && dive_events->is_object() &&
        dive_events->value("DiveStatus", json()) == json(true)) {
      start_s_ = time_of(sample, i);
    }
    const auto events = sample.find("Events");
    if (events != sample.end() && events->is_array()) {
      for (const json& event : *events) {
        const json state = event.is_object() ? event.value("State", json()) : json();
        if (state.is_object() && state.value("Type", "") == "Dive Active" &&
            state.value("Active", false)) {
          start_s_ = time_of(sample, i);
        }
      }
    }
  }
  if (std::isnan(start_s_) && !samples.empty()) start_s_ = time_of(samples[0], 0);
}

// Suunto logs keep routing after the diver surfaced (Ocean logs pull the route back to its start
// then; docs/formats.md): the diver's route ends at the last switch of DiveState to "Recovering"
// that no "Diving" follows.
std::optional<double> surfacing_time_s(const std::vector<DiveEvent>& events) {
  std::optional<double> surfaced;
  for (const DiveEvent& event : events) {
    if (event.name != "DiveState") continue;
    if (event.value == "\"Recovering\"") surfaced = event.t_s;
    if (event.value == "\"Diving\"") surfaced.reset();
  }
  return surfaced;
}

void SuuntoParser::read_events(const json& sample, double t_s) {
  if (const auto it = sample.find("DiveEvents"); it != sample.end() && it->is_object()) {
    for (const auto& [name, value] : it->items()) dive_.events.push_back({t_s, name, value.dump()});
  }
  if (const auto it = sample.find("Events"); it != sample.end() && it->is_array()) {
    for (const json& event : *it) {
      if (!event.is_object()) continue;
      for (const auto& [name, value] : event.items()) {
        if (name != "ArrayBegin") dive_.events.push_back({t_s, name, value.dump()});
      }
    }
  }
}

void SuuntoParser::read_sample(const json& sample, std::size_t index) {
  const double t_s = time_of(sample, index) - start_s_;
  if (const auto it = sample.find("Temperature"); it != sample.end() && it->is_number()) {
    temp_c_ = it->get<double>() - kKelvinToCelsius;
  }
  if (const auto it = sample.find("Depth"); it != sample.end() && it->is_number()) {
    dive_.samples.push_back({t_s, it->get<double>(), temp_c_, kNaN});
  }
  if (const auto it = sample.find("DiveRoute"); it != sample.end()) {
    if (!it->is_object()) fail(index, "DiveRoute is not an object with X, Y, Z");
    const double x = number_or_nan(it->value("X", json()));
    const double y = number_or_nan(it->value("Y", json()));
    const double z = number_or_nan(it->value("Z", json()));
    if (std::isnan(x) || std::isnan(y) || std::isnan(z))
      fail(index, "DiveRoute needs numbers X, Y, Z");
    dive_.route.push_back({t_s, y, x, -z, kNaN, kNaN});
  }
  if (const auto it = sample.find("DiveRouteDistance"); it != sample.end() && it->is_number()) {
    dive_.declared_route_length_m = it->get<double>();
  }
  if (const auto it = sample.find("DiveRouteOrigin"); it != sample.end() && it->is_object()) {
    const double lat = number_or_nan(it->value("Latitude", json()));
    const double lon = number_or_nan(it->value("Longitude", json()));
    // 0/0 is how Suunto Ocean logs say "no fix".
    if (!std::isnan(lat) && !std::isnan(lon) && !(lat == 0.0 && lon == 0.0)) {
      if (std::abs(lat) > 90.0 || std::abs(lon) > 180.0)
        fail(index, "DiveRouteOrigin outside the globe");
      dive_.fixes.push_back({t_s, lat, lon, FixKind::entry});
    }
  }
  if (sample.contains("Latitude") && sample.contains("Longitude")) {
    // GPS samples are in radians (the origin above is in degrees).
    const double lat = number_or_nan(sample["Latitude"]) * kDegreesPerRadian;
    const double lon = number_or_nan(sample["Longitude"]) * kDegreesPerRadian;
    if (std::isnan(lat) || std::isnan(lon) || std::abs(lat) > 90.0 || std::abs(lon) > 180.0) {
      fail(index, "Latitude/Longitude must be radians on the globe");
    }
    dive_.fixes.push_back({t_s, lat, lon, FixKind::gps});
  }
  read_events(sample, t_s);
}

void SuuntoParser::read_header(const json& header) {
  if (!header.is_object()) return;
  if (const auto device = header.value("Device", json()); device.is_object()) {
    dive_.computer = device.value("Name", "");
  }
  if (const auto depth = header.value("Depth", json()); depth.is_object()) {
    if (const double max = number_or_nan(depth.value("Max", json())); !std::isnan(max)) {
      dive_.declared_max_depth_m = max;
    }
  }
  const double dive_time = number_or_nan(header.value("DiveTime", json()));
  const double duration = number_or_nan(header.value("Duration", json()));
  if (!std::isnan(dive_time)) {
    dive_.declared_duration_s = dive_time;
  } else if (!std::isnan(duration)) {
    dive_.declared_duration_s = duration;
  }
}

DiveFile SuuntoParser::run() {
  json document = parse_json_text(text_, source_);
  const json* samples = nullptr;
  if (document.is_object() && document.contains("DeviceLog") && document["DeviceLog"].is_object()) {
    const json& log = document["DeviceLog"];
    if (log.contains("Samples") && log["Samples"].is_array()) samples = &log["Samples"];
    read_header(log.value("Header", json()));
  }
  if (!samples)
    throw InputError(source_, 1, 1, "not a Suunto app export: no DeviceLog.Samples array");
  offsets_ = json_array_element_offsets(text_, "Samples");
  find_start(*samples);
  for (std::size_t i = 0; i < samples->size(); ++i) read_sample((*samples)[i], i);
  dive_.route_end_s = surfacing_time_s(dive_.events);
  if (!std::isnan(start_s_)) dive_.start_utc_s = start_s_;
  return one_dive_file("suunto-json", source_, std::move(dive_));
}

}  // namespace

bool looks_like_suunto_json(std::string_view head) {
  const std::size_t brace = head.find_first_not_of(" \t\r\n\xEF\xBB\xBF");
  return brace != std::string_view::npos && head[brace] == '{' &&
         head.find("\"DeviceLog\"") != std::string_view::npos;
}

DiveFile parse_suunto_json(std::string_view text, const std::string& source) {
  return SuuntoParser(text, source).run();
}

}  // namespace divenav
