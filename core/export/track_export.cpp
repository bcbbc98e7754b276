#include "export/track_export.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <numbers>

#include "export/dive_log_export.hpp"
#include "export/track_thinning.hpp"
#include "export/xml_text.hpp"
#include "formats/utc_time.hpp"
#include "io/file_text.hpp"
#include "io/number_format.hpp"
#include "track/track_io.hpp"

namespace divenav {

namespace {

struct GeoPoint {
  double lat_deg;
  double lon_deg;
  double elevation_m;  // -depth
  double t_s;
  std::size_t row;
};

Georeference georeference_of(const Track& track, const TrackExportSettings& settings,
                             TrackFormat format) {
  const std::optional<LatLon> origin = settings.origin ? settings.origin : track.origin;
  if (!origin) {
    throw ExportError(to_string(format) +
                      " needs latitude/longitude, and this track has no origin: its log had no "
                      "surface GPS fix. Export csv (metres from the entry point), or give the "
                      "entry point's position if you know it (divenav export --origin LAT,LON).");
  }
  return Georeference(origin->lat_deg, origin->lon_deg);
}

// The samples a geographic format writes: thinned in time, first and last always kept.
std::vector<GeoPoint> geo_points(const Track& track, const TrackExportSettings& settings,
                                 TrackFormat format) {
  const Georeference georeference = georeference_of(track, settings, format);
  std::vector<GeoPoint> points;
  for (const std::size_t i : thinned_rows(track, settings.every_s)) {
    const Eigen::Vector3d& p = track.position_enu_m[i];
    const LatLon ll = georeference.to_lat_lon(p.x(), p.y(), 0.0);
    const double depth = std::isnan(track.depth_m[i]) ? -p.z() : track.depth_m[i];
    // Centimetres, and + 0.0 turns a negative zero (surface) into "0.00" rather than "-0.00".
    const double elevation_m = std::round(-depth * 100.0) / 100.0 + 0.0;
    points.push_back({ll.lat_deg, ll.lon_deg, elevation_m, track.t_s[i], i});
  }
  return points;
}

std::string geojson(const Track& track, const TrackExportSettings& settings) {
  const std::vector<GeoPoint> points = geo_points(track, settings, TrackFormat::geojson);
  nlohmann::json coordinates = nlohmann::json::array();
  nlohmann::json times = nlohmann::json::array();
  for (const GeoPoint& p : points) {
    // RFC 7946: longitude, latitude, elevation.
    coordinates.push_back({std::round(p.lon_deg * 1e8) / 1e8, std::round(p.lat_deg * 1e8) / 1e8,
                           std::round(p.elevation_m * 1e3) / 1e3});
    times.push_back(std::round(p.t_s * 1e3) / 1e3);
  }
  const nlohmann::json feature = {
      {"type", "Feature"},
      {"geometry", {{"type", "LineString"}, {"coordinates", coordinates}}},
      {"properties",
       {{"name", settings.name},
        {"elevation", "metres above sea level (negative = depth)"},
        {"t_s", times}}}};
  return nlohmann::json({{"type", "FeatureCollection"}, {"features", {feature}}}).dump() + "\n";
}

// GPX 1.1 with depth twice: as a negative <ele> (every GPX reader) and as Garmin's
// TrackPointExtension v2 <depth> and <wtemp> (dive-aware readers), the heading as its <course>.
std::string gpx(const Track& track, const TrackExportSettings& settings) {
  const std::vector<GeoPoint> points = geo_points(track, settings, TrackFormat::gpx);
  std::string out =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<gpx version=\"1.1\" creator=\"DiveNav\" xmlns=\"http://www.topografix.com/GPX/1/1\" "
      "xmlns:gpxtpx=\"http://www.garmin.com/xmlschemas/TrackPointExtension/v2\">\n"
      "  <trk>\n    <name>" +
      xml_escape(settings.name) +
      "</name>\n    <desc>Elevation is metres above sea level (negative = depth); " +
      std::string(settings.start_utc_s ? "times are UTC."
                                       : "no clock time is known, so points carry none.") +
      "</desc>\n    <trkseg>\n";
  for (const GeoPoint& p : points) {
    out += "      <trkpt lat=\"";
    append_fixed(out, p.lat_deg, 8);
    out += "\" lon=\"";
    append_fixed(out, p.lon_deg, 8);
    out += "\"><ele>";
    append_fixed(out, p.elevation_m, 2);
    out += "</ele>";
    if (settings.start_utc_s)
      out += "<time>" + format_iso8601_utc(*settings.start_utc_s + p.t_s, true) + "</time>";
    out += "<extensions><gpxtpx:TrackPointExtension>";
    const double temp = track.temp_c.size() > p.row ? track.temp_c[p.row] : std::nan("");
    if (!std::isnan(temp)) {
      out += "<gpxtpx:wtemp>";
      append_fixed(out, temp, 1);
      out += "</gpxtpx:wtemp>";
    }
    out += "<gpxtpx:depth>";
    append_fixed(out, -p.elevation_m + 0.0, 2);
    out += "</gpxtpx:depth>";
    const double heading =
        track.heading_deg.size() > p.row ? track.heading_deg[p.row] : std::nan("");
    if (!std::isnan(heading)) {
      out += "<gpxtpx:course>";
      append_fixed(out, heading, 1);
      out += "</gpxtpx:course>";
    }
    out += "</gpxtpx:TrackPointExtension></extensions></trkpt>\n";
  }
  out += "    </trkseg>\n  </trk>\n</gpx>\n";
  return out;
}

// The 95 % ellipse of a row as a closed ring of lon,lat,altitude (36 segments).
void append_ellipse_ring(std::string& out, const Track& track, std::size_t row,
                         const Georeference& georeference, double elevation_m) {
  const ErrorEllipse ellipse = ellipse_95(track.cov_en_m2[row]);
  const double axis = ellipse.major_axis_heading_deg * std::numbers::pi / 180.0;
  const Eigen::Vector3d& centre = track.position_enu_m[row];
  constexpr int kSegments = 36;
  for (int k = 0; k <= kSegments; ++k) {
    const double a = 2.0 * std::numbers::pi * (k % kSegments) / kSegments;
    const double along = ellipse.semi_major_m * std::cos(a);
    const double across = ellipse.semi_minor_m * std::sin(a);
    // The major axis points `axis` clockwise from north: its east part is sin, north part cos.
    const double east = centre.x() + along * std::sin(axis) + across * std::cos(axis);
    const double north = centre.y() + along * std::cos(axis) - across * std::sin(axis);
    const LatLon ll = georeference.to_lat_lon(east, north, 0.0);
    out += "                ";
    append_fixed(out, ll.lon_deg, 8);
    out += ',';
    append_fixed(out, ll.lat_deg, 8);
    out += ',';
    append_fixed(out, elevation_m, 2);
    out += '\n';
  }
}

std::string kml_ellipses(const Track& track, const TrackExportSettings& settings) {
  if (!(settings.ellipse_every_s > 0.0) || track.cov_en_m2.size() != track.size()) return "";
  const Georeference georeference = georeference_of(track, settings, TrackFormat::kml);
  std::string out = "    <Folder>\n      <name>95 % position ellipses</name>\n";
  for (const std::size_t row : thinned_rows(track, settings.ellipse_every_s)) {
    if (track.cov_en_m2[row].hasNaN()) continue;  // e.g. a device's own route: no covariance
    const double depth =
        std::isnan(track.depth_m[row]) ? -track.position_enu_m[row].z() : track.depth_m[row];
    out += "      <Placemark>\n        <name>t = ";
    append_fixed(out, track.t_s[row], 0);
    out +=
        " s</name>\n        <Polygon>\n          <altitudeMode>absolute</altitudeMode>\n"
        "          <outerBoundaryIs>\n            <LinearRing>\n              <coordinates>\n";
    append_ellipse_ring(out, track, row, georeference, std::round(-depth * 100.0) / 100.0 + 0.0);
    out +=
        "              </coordinates>\n            </LinearRing>\n          </outerBoundaryIs>\n"
        "        </Polygon>\n      </Placemark>\n";
  }
  return out + "    </Folder>\n";
}

std::string kml(const Track& track, const TrackExportSettings& settings) {
  const std::vector<GeoPoint> points = geo_points(track, settings, TrackFormat::kml);
  std::string out =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<kml xmlns=\"http://www.opengis.net/kml/2.2\">\n  <Document>\n    <name>" +
      xml_escape(settings.name) + "</name>\n    <Placemark>\n      <name>" +
      xml_escape(settings.name) +
      "</name>\n      <description>Altitude is metres above sea level (negative = "
      "depth).</description>\n      <LineString>\n        <altitudeMode>absolute</altitudeMode>\n"
      "        <coordinates>\n";
  for (const GeoPoint& p : points) {
    out += "          ";
    append_fixed(out, p.lon_deg, 8);
    out += ',';
    append_fixed(out, p.lat_deg, 8);
    out += ',';
    append_fixed(out, p.elevation_m, 2);
    out += '\n';
  }
  out += "        </coordinates>\n      </LineString>\n    </Placemark>\n";
  out += kml_ellipses(track, settings);
  out += "  </Document>\n</kml>\n";
  return out;
}

}  // namespace

std::optional<TrackFormat> track_format_from_string(const std::string& word) {
  std::string lower = word;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (lower == "csv") return TrackFormat::csv;
  if (lower == "geojson" || lower == "json") return TrackFormat::geojson;
  if (lower == "gpx") return TrackFormat::gpx;
  if (lower == "kml") return TrackFormat::kml;
  if (lower == "ssrf" || lower == "subsurface") return TrackFormat::ssrf;
  if (lower == "uddf") return TrackFormat::uddf;
  return std::nullopt;
}

std::string to_string(TrackFormat format) {
  switch (format) {
    case TrackFormat::csv:
      return "csv";
    case TrackFormat::geojson:
      return "geojson";
    case TrackFormat::gpx:
      return "gpx";
    case TrackFormat::kml:
      return "kml";
    case TrackFormat::ssrf:
      return "ssrf";
    case TrackFormat::uddf:
      return "uddf";
  }
  return "?";
}

std::optional<TrackFormat> track_format_from_path(const std::filesystem::path& path) {
  std::string extension = path.extension().string();
  if (!extension.empty()) extension.erase(0, 1);
  if (extension == "xml") return TrackFormat::ssrf;
  return track_format_from_string(extension);
}

std::string format_track(const Track& track, TrackFormat format,
                         const TrackExportSettings& settings) {
  switch (format) {
    case TrackFormat::csv: {
      if (!settings.origin) return format_track_csv(track);
      Track with_origin = track;
      with_origin.origin = settings.origin;
      return format_track_csv(with_origin);
    }
    case TrackFormat::geojson:
      return geojson(track, settings);
    case TrackFormat::gpx:
      return gpx(track, settings);
    case TrackFormat::kml:
      return kml(track, settings);
    case TrackFormat::ssrf:
      return format_subsurface_xml(track, settings);
    case TrackFormat::uddf:
      return format_uddf(track, settings);
  }
  throw ExportError("unknown track format");
}

void export_track(const std::filesystem::path& path, const Track& track, TrackFormat format,
                  const TrackExportSettings& settings) {
  write_file_text(path, format_track(track, format, settings));
}

}  // namespace divenav
