#include "formats/dive_file_reader.hpp"

#include "formats/fit_dive.hpp"
#include "formats/phyphox.hpp"
#include "formats/seacraft_csv.hpp"
#include "formats/sensor_logger.hpp"
#include "formats/subsurface_xml.hpp"
#include "formats/suunto_json.hpp"
#include "formats/text_position.hpp"
#include "formats/uddf.hpp"
#include "formats/utc_time.hpp"
#include "formats/xml_document.hpp"
#include "io/file_text.hpp"
#include "io/input_error.hpp"
#include "io/log_reader.hpp"

namespace divenav {
namespace {

constexpr std::size_t kHeadBytes = 4096;

DiveFile read_bundle(const std::filesystem::path& path) {
  const FileBundle bundle(path);
  if (looks_like_sensor_logger(bundle)) return read_sensor_logger(bundle, path.string());
  if (looks_like_phyphox(bundle)) return read_phyphox(bundle, path.string());
  std::string message = bundle.is_zip() ? "a zip" : "a folder";
  message +=
      " that is neither a Sensor Logger recording (Accelerometer.csv + Metadata.csv) nor a "
      "phyphox export (Raw Data.csv or meta/time.csv); it holds:";
  for (std::size_t i = 0; i < bundle.members().size() && i < 6; ++i) {
    message += ' ';
    message += quote_escaped(bundle.members()[i]);
  }
  if (bundle.members().empty()) message += " nothing";
  throw InputError(path.string(), 0, 0, message);
}

DiveFile native_log(std::string_view text, const std::string& source) {
  SensorLog log = parse_sensor_log(text, source);
  std::optional<double> start_utc_s;
  if (const auto start = log.meta("start_utc")) start_utc_s = parse_iso8601_utc(*start);
  return imu_recording_file("divenav-csv", std::move(log), start_utc_s);
}

bool looks_like_csv_log(std::string_view head) {
  const std::size_t brace = head.find_first_not_of(" \t\r\n");
  if (brace == std::string_view::npos) return false;
  if (head[brace] == '#') return true;  // native metadata lines
  const std::string_view first = head.substr(brace, head.find('\n', brace) - brace);
  return first.find(',') != std::string_view::npos && first.find('<') == std::string_view::npos &&
         first.find('{') == std::string_view::npos;
}

}  // namespace

DiveFile read_dive_file(const std::filesystem::path& path) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error) || is_zip_file(path)) return read_bundle(path);
  const std::string text = read_file_text(path);
  const std::string source = path.string();
  const std::string_view head = std::string_view(text).substr(0, kHeadBytes);
  if (looks_like_fit(head)) return parse_fit_dives(text, source);
  if (looks_like_suunto_json(head)) return parse_suunto_json(text, source);
  if (looks_like_subsurface_xml(head)) return parse_subsurface_xml(text, source);
  if (looks_like_uddf(head)) return parse_uddf(text, source);
  if (looks_like_seacraft_csv(head)) return parse_seacraft_csv(text, source);
  if (looks_like_csv_log(head)) return native_log(text, source);
  throw InputError(
      source, 1, 1,
      "not a format DiveNav reads (FIT, Suunto JSON, Subsurface XML, UDDF, Seacraft CSV, "
      "Sensor Logger, phyphox, DiveNav/x-io CSV); it starts " +
          quote_escaped(head, 32));
}

SensorLog load_sensor_log(const std::filesystem::path& path, std::size_t dive_number) {
  return sensor_log_of(read_dive_file(path), dive_number);
}

SensorLog sensor_log_of(DiveFile file, std::size_t dive_number) {
  if (!file.imu) {
    throw InputError(
        file.source, 0, 0,
        "a " + file.format + " file holds " + std::to_string(file.dives.size()) +
            " dive(s) of depth profile" +
            (file.dives.empty() || file.dives[0].route.empty() ? std::string() : " and route") +
            " but no IMU rows, so there is nothing to dead-reckon; `divenav inspect` lists what it "
            "holds");
  }
  if (dive_number != 1) {
    throw InputError(file.source, 0, 0,
                     "--dive " + std::to_string(dive_number) + ": a " + file.format +
                         " recording holds one dive");
  }
  SensorLog log = std::move(*file.imu);
  // The recording's clock, so exports can stamp times (`# start_utc:` in the native log).
  if (!file.dives.empty() && file.dives[0].start_utc_s && !log.meta("start_utc")) {
    log.metadata["start_utc"] = format_iso8601_utc(*file.dives[0].start_utc_s, true);
  }
  return log;
}

}  // namespace divenav
