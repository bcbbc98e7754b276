#pragma once
// Writes a track for other tools: csv (DiveNav's track.csv, with lat/lon when the origin is
// known), GeoJSON (RFC 7946 LineString), GPX 1.1 (a <trk>, depth also in Garmin's
// TrackPointExtension), KML 2.2 (the 3-D line and the 95 % ellipses as polygons), and the dive
// logs Subsurface XML and UDDF (export/dive_log_export.hpp). GeoJSON, GPX and KML need
// latitude/longitude: the track's origin (from a surface GPS fix) or one given explicitly.
// Without either they refuse with a clear error; an origin is never invented. Depth is written
// as a negative elevation (metres above sea level).
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>

#include "geo/georeference.hpp"
#include "track/track.hpp"

namespace divenav {

enum class TrackFormat { csv, geojson, gpx, kml, ssrf, uddf };

// nullopt for an unknown word; "json" is accepted for GeoJSON.
[[nodiscard]] std::optional<TrackFormat> track_format_from_string(const std::string& word);
[[nodiscard]] std::string to_string(TrackFormat format);
// From a file name's extension (.csv, .geojson/.json, .gpx, .kml, .ssrf/.xml, .uddf).
[[nodiscard]] std::optional<TrackFormat> track_format_from_path(const std::filesystem::path& path);

struct TrackExportSettings {
  // Geographic formats keep one point every this many seconds (0 = every sample): a 2-hour,
  // 100 Hz track would otherwise write 720,000 points, far more than a map needs.
  double every_s = 1.0;
  std::optional<LatLon> origin;  // overrides the track's own origin
  std::string name = "DiveNav track";
  std::optional<double> start_utc_s;  // clock time of t = 0, when the recording gives it
  double ellipse_every_s = 60.0;      // KML: one 95 % ellipse polygon this often (0 = none)
};

// Raised when a format cannot be written for this track (e.g. no origin for GPX).
struct ExportError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

[[nodiscard]] std::string format_track(const Track& track, TrackFormat format,
                                       const TrackExportSettings& settings = {});
// Atomic write (temporary file, then rename).
void export_track(const std::filesystem::path& path, const Track& track, TrackFormat format,
                  const TrackExportSettings& settings = {});

}  // namespace divenav
