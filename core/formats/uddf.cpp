#include "formats/uddf.hpp"

#include <cmath>
#include <limits>
#include <map>

#include "formats/text_position.hpp"
#include "formats/utc_time.hpp"
#include "formats/xml_document.hpp"
#include "geo/georeference.hpp"
#include "io/csv_fields.hpp"
#include "io/input_error.hpp"

namespace divenav {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kKelvinToCelsius = 273.15;

struct Site {
  std::string name;
  std::optional<LatLon> position;
};

// UDDF 3.2 has a position only for dive sites (<geography>): DiveNav's export writes the entry
// and exit points as two more sites linked by the dive, their ids ending in "-entry" and "-exit"
// (docs/formats.md, "Exports"); every other linked site is the dive site.
FixKind site_link_kind(std::string_view ref) {
  const auto ends_with = [&](std::string_view suffix) {
    return ref.size() > suffix.size() && ref.substr(ref.size() - suffix.size()) == suffix;
  };
  if (ends_with("-entry")) return FixKind::entry;
  if (ends_with("-exit")) return FixKind::exit;
  return FixKind::site;
}

class UddfParser {
 public:
  UddfParser(std::string_view text, const std::string& source) : xml_(text, source) {}
  DiveFile run();

 private:
  void read_sites(const pugi::xml_node& root);
  void read_start(const pugi::xml_node& before, DiveRecord& record);
  void read_samples(const pugi::xml_node& samples, DiveRecord& record) const;
  DiveRecord read_dive(const pugi::xml_node& dive);

  XmlDocument xml_;
  std::map<std::string, Site> sites_;
  std::vector<std::string> warnings_;
};

void UddfParser::read_sites(const pugi::xml_node& root) {
  for (const pugi::xml_node& site : root.child("divesite").children("site")) {
    Site entry{site.child_value("name"), std::nullopt};
    const pugi::xml_node geography = site.child("geography");
    const double lat = xml_.child_number(geography, "latitude");
    const double lon = xml_.child_number(geography, "longitude");
    // 0.0/0.0 is how exporters say "no position" (nobody dives at Null Island).
    if (!std::isnan(lat) && !std::isnan(lon) && !(lat == 0.0 && lon == 0.0)) {
      if (std::abs(lat) > 90.0 || std::abs(lon) > 180.0)
        xml_.fail(geography, "latitude/longitude outside the globe");
      entry.position = LatLon{lat, lon};
    }
    sites_[site.attribute("id").value()] = entry;
  }
}

void UddfParser::read_start(const pugi::xml_node& before, DiveRecord& record) {
  const pugi::xml_node datetime = before.child("datetime");
  if (!datetime) return;
  const std::string_view text = trim_blanks(datetime.child_value());
  bool had_zone = false;
  if (const auto t = parse_iso8601_utc(text, &had_zone)) {
    record.start_utc_s = t;
    record.start_is_local = !had_zone;
    return;
  }
  // A malformed zone after a good wall-clock time: keep the wall clock, say so.
  if (const auto t = parse_iso8601_utc(text.substr(0, 19))) {
    record.start_utc_s = t;
    record.start_is_local = true;
    warnings_.push_back(xml_.source() + ": <datetime> " + quote_escaped(text) +
                        ": malformed time-zone offset ignored, read as wall-clock time");
    return;
  }
  xml_.fail(datetime, quote_escaped(text) + " is not an ISO 8601 date and time");
}

void UddfParser::read_samples(const pugi::xml_node& samples, DiveRecord& record) const {
  double temp_c = kNaN;
  for (const pugi::xml_node& waypoint : samples.children("waypoint")) {
    const double t_s = xml_.child_number(waypoint, "divetime");
    const double depth_m = xml_.child_number(waypoint, "depth");
    if (std::isnan(t_s)) xml_.fail(waypoint, "a waypoint without <divetime>");
    if (const double kelvin = xml_.child_number(waypoint, "temperature"); !std::isnan(kelvin)) {
      temp_c = kelvin - kKelvinToCelsius;
    }
    record.samples.push_back({t_s, depth_m, temp_c, kNaN});
    if (const pugi::xml_node heading = waypoint.child("heading")) {  // degrees in UDDF 3.2+
      double value = 0.0;
      if (parse_number(trim_blanks(heading.child_value()), value) == NumberStatus::ok) {
        record.samples.back().bearing_deg = value;
      }
    }
  }
}

DiveRecord UddfParser::read_dive(const pugi::xml_node& dive) {
  DiveRecord record;
  const pugi::xml_node before = dive.child("informationbeforedive");
  read_start(before, record);
  for (const pugi::xml_node& link : before.children("link")) {
    const std::string ref = link.attribute("ref").value();
    const auto site = sites_.find(ref);
    if (site == sites_.end()) continue;  // buddies, equipment
    const FixKind kind = site_link_kind(ref);
    if (kind == FixKind::site) record.site = site->second.name;
    if (site->second.position) {
      record.fixes.push_back({kind == FixKind::site ? kNaN : 0.0, site->second.position->lat_deg,
                              site->second.position->lon_deg, kind});
    }
  }
  const pugi::xml_node after = dive.child("informationafterdive");
  if (const double d = xml_.child_number(after, "greatestdepth"); !std::isnan(d))
    record.declared_max_depth_m = d;
  if (const double d = xml_.child_number(after, "diveduration"); !std::isnan(d))
    record.declared_duration_s = d;
  read_samples(dive.child("samples"), record);
  // The exit is where the diver came up: at the end of the profile.
  for (DiveFix& fix : record.fixes) {
    if (fix.kind == FixKind::exit) fix.t_s = record.duration_s();
  }
  return record;
}

DiveFile UddfParser::run() {
  const pugi::xml_node root = xml_.document().child("uddf");
  if (!root)
    xml_.fail(xml_.document().document_element(), "not UDDF (the root element is not <uddf>)");
  read_sites(root);
  DiveFile file;
  file.format = "uddf";
  file.source = xml_.source();
  for (const pugi::xml_node& group : root.child("profiledata").children("repetitiongroup")) {
    for (const pugi::xml_node& dive : group.children("dive")) {
      DiveRecord record = read_dive(dive);
      // Placeholders such as AP's "previous_dive" carry neither time nor profile.
      if (record.samples.empty() && !record.start_utc_s) continue;
      file.dives.push_back(std::move(record));
    }
  }
  const pugi::xml_node computer =
      root.child("diver").child("owner").child("equipment").child("divecomputer");
  for (DiveRecord& record : file.dives) record.computer = computer.attribute("id").value();
  file.warnings = warnings_;
  return file;
}

}  // namespace

bool looks_like_uddf(std::string_view head) {
  return xml_root_is(head, "uddf");
}

DiveFile parse_uddf(std::string_view text, const std::string& source) {
  return UddfParser(text, source).run();
}

}  // namespace divenav
