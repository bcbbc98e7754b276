#include "export/dive_log_export.hpp"

#include <cmath>
#include <cstdio>

#include "export/track_thinning.hpp"
#include "export/xml_text.hpp"
#include "formats/utc_time.hpp"
#include "io/number_format.hpp"

namespace divenav {
namespace {

constexpr double kKelvinOfCelsius = 273.15;

struct DivePositions {
  std::optional<LatLon> entry;
  std::optional<LatLon> exit;  // the reconstructed end of the track
};

DivePositions positions_of(const Track& track, const TrackExportSettings& settings) {
  DivePositions positions;
  positions.entry = settings.origin ? settings.origin : track.origin;
  if (positions.entry && track.size()) {
    const Georeference georeference(positions.entry->lat_deg, positions.entry->lon_deg);
    const Eigen::Vector3d& end = track.position_enu_m.back();
    positions.exit = georeference.to_lat_lon(end.x(), end.y(), 0.0);
  }
  return positions;
}

double depth_of(const Track& track, std::size_t row) {
  const double depth =
      std::isnan(track.depth_m[row]) ? -track.position_enu_m[row].z() : track.depth_m[row];
  return std::max(0.0, depth);
}

double value_or_nan(const std::vector<double>& values, std::size_t row) {
  return row < values.size() ? values[row] : std::nan("");
}

// Subsurface's "M:SS min" (minutes may exceed 59).
std::string minutes_seconds(double t_s) {
  const long total = std::lround(std::max(0.0, t_s));
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%ld:%02ld min", total / 60, total % 60);
  return buffer;
}

std::string lat_lon_text(const LatLon& position, const char* separator) {
  std::string out;
  append_fixed(out, position.lat_deg, 6);
  out += separator;
  append_fixed(out, position.lon_deg, 6);
  return out;
}

double duration_of(const Track& track) {
  return track.size() ? track.t_s.back() - track.t_s.front() : 0.0;
}

double max_depth_of(const Track& track) {
  double deepest = 0.0;
  for (std::size_t i = 0; i < track.size(); ++i) deepest = std::max(deepest, depth_of(track, i));
  return deepest;
}

void append_uddf_site(std::string& out, const std::string& id, const std::string& name,
                      const LatLon& position) {
  out += "    <site id=\"" + id + "\">\n      <name>" + xml_escape(name) +
         "</name>\n      <geography>\n        <latitude>";
  append_fixed(out, position.lat_deg, 6);
  out += "</latitude>\n        <longitude>";
  append_fixed(out, position.lon_deg, 6);
  out += "</longitude>\n      </geography>\n    </site>\n";
}

}  // namespace

std::string format_subsurface_xml(const Track& track, const TrackExportSettings& settings) {
  const DivePositions positions = positions_of(track, settings);
  std::string out = "<divelog program='divenav' version='3'>\n<settings>\n</settings>\n";
  if (positions.entry) {
    out += "<divesites>\n<site uuid='d1e0a001' name='" + xml_escape(settings.name) + "' gps='" +
           lat_lon_text(*positions.entry, " ") + "'>\n</site>\n</divesites>\n";
  }
  out += "<dives>\n<dive number='1'";
  if (positions.entry) out += " divesiteid='d1e0a001'";
  if (settings.start_utc_s) {
    const CivilTime c = civil_from_unix(*settings.start_utc_s);
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, " date='%04d-%02u-%02u' time='%02u:%02u:%02u'", c.year,
                  c.month, c.day, c.hour, c.minute, c.second);
    out += buffer;
  }
  out += " duration='" + minutes_seconds(duration_of(track)) + "'>\n";
  out +=
      "  <notes>Reconstructed by DiveNav: bearing is the reconstructed heading; GPS2 is the "
      "reconstructed end of the track.</notes>\n";
  out += "  <divecomputer model='DiveNav reconstruction'>\n  <depth max='";
  append_fixed(out, max_depth_of(track), 2);
  out += " m' />\n";
  if (positions.entry)
    out += "  <extradata key='GPS1' value='" + lat_lon_text(*positions.entry, ", ") + "' />\n";
  if (positions.exit)
    out += "  <extradata key='GPS2' value='" + lat_lon_text(*positions.exit, ", ") + "' />\n";
  const double t0 = track.size() ? track.t_s.front() : 0.0;
  for (const std::size_t row : thinned_rows(track, settings.every_s)) {
    out += "  <sample time='" + minutes_seconds(track.t_s[row] - t0) + "' depth='";
    append_fixed(out, depth_of(track, row), 2);
    out += " m'";
    if (const double temp = value_or_nan(track.temp_c, row); !std::isnan(temp)) {
      out += " temp='";
      append_fixed(out, temp, 1);
      out += " C'";
    }
    if (const double heading = value_or_nan(track.heading_deg, row); !std::isnan(heading)) {
      out += " bearing='" + std::to_string(static_cast<int>(std::lround(heading)) % 360) + "'";
    }
    out += " />\n";
  }
  out += "  </divecomputer>\n</dive>\n</dives>\n</divelog>\n";
  return out;
}

std::string format_uddf(const Track& track, const TrackExportSettings& settings) {
  const DivePositions positions = positions_of(track, settings);
  std::string out =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<uddf version=\"3.2.1\">\n"
      "  <generator>\n    <name>DiveNav</name>\n    <type>converter</type>\n  </generator>\n";
  if (positions.entry) {
    out += "  <divesite>\n";
    append_uddf_site(out, "site1", settings.name, *positions.entry);
    // Entry and exit as sites too: UDDF 3.2 gives a position only to a site (uddf.cpp reads
    // the "-entry"/"-exit" ids back as the dive's entry and exit fixes).
    append_uddf_site(out, "site1-entry", settings.name + ": entry", *positions.entry);
    if (positions.exit) {
      append_uddf_site(out, "site1-exit", settings.name + ": exit (reconstructed)",
                       *positions.exit);
    }
    out += "  </divesite>\n";
  }
  out +=
      "  <profiledata>\n    <repetitiongroup id=\"rg1\">\n      <dive id=\"dive1\">\n"
      "        <informationbeforedive>\n";
  if (settings.start_utc_s)
    out += "          <datetime>" + format_iso8601_utc(*settings.start_utc_s) + "</datetime>\n";
  if (positions.entry) {
    out += "          <link ref=\"site1\"/>\n          <link ref=\"site1-entry\"/>\n";
  }
  if (positions.exit) out += "          <link ref=\"site1-exit\"/>\n";
  out += "        </informationbeforedive>\n        <samples>\n";
  const double t0 = track.size() ? track.t_s.front() : 0.0;
  for (const std::size_t row : thinned_rows(track, settings.every_s)) {
    out += "          <waypoint><divetime>";
    append_fixed(out, track.t_s[row] - t0, 1);
    out += "</divetime><depth>";
    append_fixed(out, depth_of(track, row), 2);
    out += "</depth>";
    if (const double temp = value_or_nan(track.temp_c, row); !std::isnan(temp)) {
      out += "<temperature>";
      append_fixed(out, temp + kKelvinOfCelsius, 2);
      out += "</temperature>";
    }
    if (const double heading = value_or_nan(track.heading_deg, row); !std::isnan(heading)) {
      out += "<heading>";
      append_fixed(out, heading, 1);
      out += "</heading>";
    }
    out += "</waypoint>\n";
  }
  out += "        </samples>\n        <informationafterdive>\n          <greatestdepth>";
  append_fixed(out, max_depth_of(track), 2);
  out += "</greatestdepth>\n          <diveduration>";
  append_fixed(out, duration_of(track), 1);
  out +=
      "</diveduration>\n        </informationafterdive>\n      </dive>\n    </repetitiongroup>\n"
      "  </profiledata>\n</uddf>\n";
  return out;
}

}  // namespace divenav
