// divenav export: writes a track (from a track.csv, or from a log processed first) as csv,
// GeoJSON, GPX or KML for maps and other tools, or as a Subsurface / UDDF dive log.
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "arguments.hpp"
#include "command_registry.hpp"
#include "export/track_export.hpp"
#include "formats/dive_file_reader.hpp"
#include "formats/route_track.hpp"
#include "formats/utc_time.hpp"
#include "io/file_text.hpp"
#include "io/input_error.hpp"
#include "pipeline/process.hpp"
#include "track/track_detect.hpp"
#include "track/track_io.hpp"

namespace divenav::cli {
namespace {

LatLon parse_origin(const std::string& text) {
  LatLon origin;
  char comma = 0;
  if (std::sscanf(text.c_str(), "%lf%c%lf", &origin.lat_deg, &comma, &origin.lon_deg) != 3 ||
      comma != ',' || std::fabs(origin.lat_deg) > 90.0 || std::fabs(origin.lon_deg) > 180.0) {
    throw std::invalid_argument("--origin needs LAT,LON in degrees, e.g. --origin 52.6291,1.2923");
  }
  return origin;
}

// A track.csv as it is, or a log processed with the default settings (and --platform,
// --declination when given); the log's clock time, when it has one, goes into `settings`.
Track track_of_input(const std::filesystem::path& input, const Arguments& args,
                     TrackExportSettings& export_settings) {
  if (!std::filesystem::is_directory(input)) {
    const std::string text = read_file_text(input);
    if (looks_like_track_csv(text)) return parse_track_csv(text, input.string());
  }
  DiveFile file = read_dive_file(input);
  if (!file.imu) {
    // A dive computer's or scooter's own route, as the device logged it.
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
  settings.platform = platform_from_string(args.value_or("platform", "diver"));
  if (args.value("declination")) settings.declination_deg = args.number_or("declination", 0.0);
  const SensorLog log = sensor_log_of(std::move(file));
  if (const auto start = log.meta("start_utc"))
    export_settings.start_utc_s = parse_iso8601_utc(*start);
  return process_log(log, settings).track;
}

int run_export(const std::vector<std::string>& words) {
  const Arguments args(words,
                       {"format", "out", "every", "origin", "name", "platform", "declination"}, {});
  if (args.positional().size() != 1) throw std::invalid_argument("give exactly one INPUT");
  const auto out = args.value("out");
  if (!out) throw std::invalid_argument("--out FILE is required");
  std::optional<TrackFormat> format;
  if (const auto word = args.value("format")) {
    format = track_format_from_string(*word);
    if (!format)
      throw std::invalid_argument("--format is csv, geojson, gpx, kml, ssrf or uddf, not '" +
                                  *word + "'");
  } else {
    format = track_format_from_path(*out);
    if (!format)
      throw std::invalid_argument("give --format (the file name's extension does not say)");
  }
  TrackExportSettings settings;
  settings.every_s = args.number_or("every", 1.0);
  if (settings.every_s < 0.0) throw std::invalid_argument("--every is seconds, 0 or more");
  if (const auto origin = args.value("origin")) settings.origin = parse_origin(*origin);
  settings.name =
      args.value_or("name", std::filesystem::path(args.positional()[0]).stem().string());
  const Track track = track_of_input(args.positional()[0], args, settings);
  export_track(*out, track, *format, settings);
  std::cout << "exported a track of " << track.size() << " samples as " << to_string(*format)
            << " -> " << *out << "\n";
  return 0;
}

const CommandRegistration kRegistration{
    "export",
    {"write a track as csv, GeoJSON, GPX, KML, Subsurface XML or UDDF",
     "divenav export INPUT --out FILE [--format csv|geojson|gpx|kml|ssrf|uddf] [--every S] "
     "[--origin LAT,LON] [--name TEXT] [--platform diver|foot|vehicle] [--declination DEG]\n"
     "  INPUT is a track.csv or a sensor log (processed first). --every: seconds between points of "
     "the geographic formats (default 1, 0 = every sample). GeoJSON/GPX/KML need the entry "
     "point's latitude/longitude: from the log's GPS fix, or --origin.",
     run_export}};

}  // namespace
}  // namespace divenav::cli
