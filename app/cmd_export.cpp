// divenav export: writes a track (from a track.csv, a log processed first, or a device's own
// route) as csv, GeoJSON, GPX or KML for maps and other tools, or as a Subsurface / UDDF dive log.
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "command_registry.hpp"
#include "export/track_export.hpp"
#include "formats/dive_file_reader.hpp"
#include "formats/route_track.hpp"
#include "formats/utc_time.hpp"
#include "io/file_text.hpp"
#include "io/input_error.hpp"
#include "option_helpers.hpp"
#include "pipeline/process.hpp"
#include "track/track_detect.hpp"
#include "track/track_io.hpp"

namespace divenav::cli {
namespace {

struct ExportOptions {
  std::filesystem::path input;
  std::filesystem::path out;
  std::optional<std::string> format;
  double every_s = 1.0;
  std::optional<std::string> origin;
  std::optional<std::string> name;
  std::string platform = "diver";
  std::optional<double> declination_deg;
};

void declare(CLI::App& app, ExportOptions& o) {
  app.add_option("INPUT", o.input,
                 "a track.csv, any IMU input `process` reads (processed first), or a file with the "
                 "device's own route (Suunto DiveRoute, Seacraft console)")
      ->required()
      ->type_name("FILE");
  app.add_option("--out", o.out, "the file to write")->required()->type_name("FILE");
  app.add_option("--format", o.format, "output format (default: from FILE's extension)")
      ->check(CLI::IsMember({"csv", "geojson", "gpx", "kml", "ssrf", "uddf"}));
  app.add_option("--every", o.every_s,
                 "seconds between points of the geographic formats (0 = every sample)")
      ->type_name("S")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--origin", o.origin,
                 "latitude and longitude of the entry point in degrees (default: the log's GPS "
                 "fix)")
      ->type_name("LAT,LON");
  app.add_option("--name", o.name, "the track's name in the file (default: INPUT's stem)")
      ->type_name("TEXT");
  add_platform_option(app, o.platform, "what carried the device (when INPUT is a log)");
  add_declination_option(app, o.declination_deg, " (when INPUT is a log)");
  app.footer(
      "GeoJSON, GPX and KML need the entry point's latitude/longitude: from the log's GPS "
      "fix, or --origin. KML adds the 95 % ellipses every 60 s; ssrf/uddf write the site, "
      "entry/exit positions, depth and heading.");
}

LatLon parse_origin(const std::string& text) {
  LatLon origin;
  char comma = 0;
  if (std::sscanf(text.c_str(), "%lf%c%lf", &origin.lat_deg, &comma, &origin.lon_deg) != 3 ||
      comma != ',' || std::fabs(origin.lat_deg) > 90.0 || std::fabs(origin.lon_deg) > 180.0) {
    throw std::invalid_argument("--origin needs LAT,LON in degrees, e.g. --origin 52.6291,1.2923");
  }
  return origin;
}

// A track.csv as it is, a device's own route, or a log processed with the default settings (and
// --platform, --declination when given); the input's clock time, when known, goes into `settings`.
Track track_of_input(const std::filesystem::path& input, const ExportOptions& o,
                     TrackExportSettings& export_settings) {
  if (!std::filesystem::is_directory(input)) {
    const std::string text = read_file_text(input);
    if (looks_like_track_csv(text)) return parse_track_csv(text, input.string());
  }
  DiveFile file = read_dive_file(input);
  if (!file.imu) {
    const DiveRecord& dive = pick_dive(file, 1);
    if (dive.route.empty()) {
      throw InputError(
          file.source, 0, 0,
          "a " + file.format + " file without IMU rows or a route: nothing to export as a track");
    }
    export_settings.start_utc_s = dive.start_utc_s;
    return route_track(dive);
  }
  ProcessSettings settings;
  settings.platform = platform_from_string(o.platform);
  if (o.declination_deg) settings.declination_deg = *o.declination_deg;
  const SensorLog log = sensor_log_of(std::move(file));
  if (const auto start = log.meta("start_utc"))
    export_settings.start_utc_s = parse_iso8601_utc(*start);
  return process_log(log, settings).track;
}

int run_export(const ExportOptions& o) {
  const std::filesystem::path& out = o.out;
  std::optional<TrackFormat> format;
  if (const auto& word = o.format) {
    format = track_format_from_string(*word);
    if (!format)
      throw std::invalid_argument("--format is csv, geojson, gpx, kml, ssrf or uddf, not '" +
                                  *word + "'");
  } else {
    format = track_format_from_path(out);
    if (!format)
      throw std::invalid_argument("give --format (the file name's extension does not say)");
  }
  TrackExportSettings settings;
  settings.every_s = o.every_s;
  if (const auto& origin = o.origin) settings.origin = parse_origin(*origin);
  settings.name = o.name.value_or(o.input.stem().string());
  const Track track = track_of_input(o.input, o, settings);
  export_track(out, track, *format, settings);
  std::cout << "exported a track of " << track.size() << " samples as " << to_string(*format)
            << " -> " << out.string() << "\n";
  return 0;
}

const CommandRegistration kRegistration{
    "export", make_command("write a track as csv, GeoJSON, GPX, KML, Subsurface XML or UDDF",
                           declare, run_export)};

}  // namespace
}  // namespace divenav::cli
