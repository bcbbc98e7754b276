#include "formats/dive_file_reader.hpp"

#include <stdexcept>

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

enum class TextFormat { fit, suunto_json, subsurface_xml, uddf, seacraft_csv, csv_log };

// The single-file formats, tried in this order (a FIT header is binary; the CSV log is the
// loosest test, so it comes last).
std::optional<TextFormat> text_format_of(std::string_view head) {
  if (looks_like_fit(head)) return TextFormat::fit;
  if (looks_like_suunto_json(head)) return TextFormat::suunto_json;
  if (looks_like_subsurface_xml(head)) return TextFormat::subsurface_xml;
  if (looks_like_uddf(head)) return TextFormat::uddf;
  if (looks_like_seacraft_csv(head)) return TextFormat::seacraft_csv;
  if (looks_like_csv_log(head)) return TextFormat::csv_log;
  return std::nullopt;
}

std::string format_name(TextFormat format) {
  switch (format) {
    case TextFormat::fit:
      return "fit";
    case TextFormat::suunto_json:
      return "suunto-json";
    case TextFormat::subsurface_xml:
      return "subsurface-xml";
    case TextFormat::uddf:
      return "uddf";
    case TextFormat::seacraft_csv:
      return "seacraft-csv";
    case TextFormat::csv_log:
      return "divenav-csv";
  }
  return "unknown";
}

DiveFile parse_text(TextFormat format, const std::string& text, const std::string& source) {
  switch (format) {
    case TextFormat::fit:
      return parse_fit_dives(text, source);
    case TextFormat::suunto_json:
      return parse_suunto_json(text, source);
    case TextFormat::subsurface_xml:
      return parse_subsurface_xml(text, source);
    case TextFormat::uddf:
      return parse_uddf(text, source);
    case TextFormat::seacraft_csv:
      return parse_seacraft_csv(text, source);
    case TextFormat::csv_log:
      return native_log(text, source);
  }
  throw std::logic_error("parse_text: unhandled format");
}

bool is_bundle_path(const std::filesystem::path& path) {
  std::error_code error;
  return std::filesystem::is_directory(path, error) || is_zip_file(path);
}

}  // namespace

std::optional<std::string> dive_format_of(const std::filesystem::path& path) {
  if (is_bundle_path(path)) {
    const FileBundle bundle(path);
    if (looks_like_sensor_logger(bundle)) return "sensor-logger";
    if (looks_like_phyphox(bundle)) return "phyphox";
    return std::nullopt;
  }
  const auto format = text_format_of(read_file_head(path, kHeadBytes));
  if (!format) return std::nullopt;
  return format_name(*format);
}

DiveFile read_dive_file(const std::filesystem::path& path) {
  if (is_bundle_path(path)) return read_bundle(path);
  const std::string text = read_file_text(path);
  const std::string source = path.string();
  const std::string_view head = std::string_view(text).substr(0, kHeadBytes);
  if (const auto format = text_format_of(head)) return parse_text(*format, text, source);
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
