#include "formats/subsurface_xml.hpp"

#include <cmath>
#include <limits>
#include <map>

#include "formats/text_position.hpp"
#include "formats/utc_time.hpp"
#include "formats/xml_document.hpp"
#include "geo/georeference.hpp"
#include "io/csv_fields.hpp"

namespace divenav {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Site {
  std::string name;
  std::optional<LatLon> position;
};

// "48.332115 7.777142" or "48.332115, 7.777142" -> degrees.
std::optional<LatLon> parse_lat_lon(std::string_view text) {
  LatLon position;
  std::string copy(text);
  for (char& c : copy) {
    if (c == ',') c = ' ';
  }
  char tail = 0;
  if (std::sscanf(copy.c_str(), "%lf %lf %c", &position.lat_deg, &position.lon_deg, &tail) != 2) {
    return std::nullopt;
  }
  if (std::abs(position.lat_deg) > 90.0 || std::abs(position.lon_deg) > 180.0) return std::nullopt;
  return position;
}

class SubsurfaceParser {
 public:
  SubsurfaceParser(std::string_view text, const std::string& source) : xml_(text, source) {}
  DiveFile run();

 private:
  std::optional<LatLon> gps_attribute(const pugi::xml_node& node, const char* name) const {
    const pugi::xml_attribute attribute = node.attribute(name);
    if (!attribute) return std::nullopt;
    const auto position = parse_lat_lon(attribute.value());
    if (!position) {
      xml_.fail(node, std::string(name) + "=" + quote_escaped(attribute.value()) +
                          " is not 'LAT LON' in degrees");
    }
    return position;
  }
  double time_attribute(const pugi::xml_node& node) const {
    const pugi::xml_attribute attribute = node.attribute("time");
    if (!attribute) xml_.fail(node, "no time attribute");
    const auto t = parse_subsurface_duration(attribute.value());
    if (!t) xml_.fail(node, "time=" + quote_escaped(attribute.value()) + " is not 'M:SS min'");
    return *t;
  }
  void read_sites(const pugi::xml_node& root);
  DiveRecord read_dive(const pugi::xml_node& dive) const;
  void read_start(const pugi::xml_node& dive, DiveRecord& record) const;
  void read_computer(const pugi::xml_node& computer, DiveRecord& record, bool first) const;

  XmlDocument xml_;
  std::map<std::string, Site> sites_;
};

void SubsurfaceParser::read_sites(const pugi::xml_node& root) {
  for (const pugi::xml_node& site : root.child("divesites").children("site")) {
    sites_[site.attribute("uuid").value()] = {site.attribute("name").value(),
                                              gps_attribute(site, "gps")};
  }
}

void SubsurfaceParser::read_start(const pugi::xml_node& dive, DiveRecord& record) const {
  const std::string date = dive.attribute("date").value();
  if (date.empty()) return;
  const std::string time = dive.attribute("time").value();
  const auto start = parse_iso8601_utc(date + "T" + (time.empty() ? "00:00:00" : time));
  if (!start) {
    xml_.fail(dive, "date=" + quote_escaped(date) + " time=" + quote_escaped(time) +
                        " is not YYYY-MM-DD HH:MM:SS");
  }
  record.start_utc_s = start;
  record.start_is_local = true;  // Subsurface keeps the dive computer's wall clock
}

void SubsurfaceParser::read_computer(const pugi::xml_node& computer, DiveRecord& record,
                                     bool first) const {
  const std::string model = computer.attribute("model").value();
  if (!first) {
    record.other_computers.push_back(model);
  } else {
    record.computer = model;
    if (const pugi::xml_node depth = computer.child("depth")) {
      const double max = xml_.number_with_unit(depth, "max", "m");
      if (!std::isnan(max)) record.declared_max_depth_m = max;
    }
  }
  for (const pugi::xml_node& extra : computer.children("extradata")) {
    const std::string key = extra.attribute("key").value();
    if (key != "GPS1" && key != "GPS2") continue;
    const auto position = gps_attribute(extra, "value");
    record.fixes.push_back({key == "GPS1" ? 0.0 : kNaN, position->lat_deg, position->lon_deg,
                            key == "GPS1" ? FixKind::entry : FixKind::exit});
  }
  if (!first) return;
  for (const pugi::xml_node& event : computer.children("event")) {
    record.events.push_back(
        {time_attribute(event), event.attribute("name").value(), event.attribute("value").value()});
  }
  double temp_c = kNaN;
  double bearing_deg = kNaN;
  for (const pugi::xml_node& sample : computer.children("sample")) {
    const double t_s = time_attribute(sample);
    const double depth_m = xml_.number_with_unit(sample, "depth", "m");
    if (const double t = xml_.number_with_unit(sample, "temp", "C"); !std::isnan(t)) temp_c = t;
    if (const double b = xml_.number_with_unit(sample, "bearing", ""); !std::isnan(b)) {
      bearing_deg = b < 0.0 ? kNaN : b;  // -1: the computer has no bearing here
    }
    record.samples.push_back({t_s, depth_m, temp_c, bearing_deg});
  }
  // An exit fix written without a time belongs at the end of the profile.
  for (DiveFix& fix : record.fixes) {
    if (std::isnan(fix.t_s) && fix.kind == FixKind::exit) fix.t_s = record.duration_s();
  }
}

DiveRecord SubsurfaceParser::read_dive(const pugi::xml_node& dive) const {
  DiveRecord record;
  read_start(dive, record);
  if (const pugi::xml_attribute duration = dive.attribute("duration")) {
    const auto seconds = parse_subsurface_duration(duration.value());
    if (!seconds)
      xml_.fail(dive, "duration=" + quote_escaped(duration.value()) + " is not 'M:SS min'");
    record.declared_duration_s = seconds;
  }
  std::optional<LatLon> site_position;
  if (const pugi::xml_attribute id = dive.attribute("divesiteid")) {
    const auto site = sites_.find(id.value());
    if (site == sites_.end())
      xml_.fail(dive, "divesiteid=" + quote_escaped(id.value()) + " names no <site>");
    record.site = site->second.name;
    site_position = site->second.position;
  }
  if (const pugi::xml_node location = dive.child("location")) {  // version 2
    record.site = location.child_value();
    if (const auto position = gps_attribute(location, "gps")) site_position = position;
  }
  bool first = true;
  for (const pugi::xml_node& computer : dive.children("divecomputer")) {
    read_computer(computer, record, first);
    first = false;
  }
  if (site_position) {
    record.fixes.push_back({kNaN, site_position->lat_deg, site_position->lon_deg, FixKind::site});
  }
  return record;
}

DiveFile SubsurfaceParser::run() {
  pugi::xml_node root = xml_.document().child("divelog");
  if (!root) root = xml_.document().document_element();
  if (std::string(root.name()) != "divelog" && std::string(root.name()) != "dives") {
    xml_.fail(root, "not a Subsurface dive log (the root element is not <divelog>)");
  }
  read_sites(root);
  DiveFile file;
  file.format = "subsurface-xml";
  file.source = xml_.source();
  const pugi::xml_node dives = std::string(root.name()) == "dives" ? root : root.child("dives");
  for (const pugi::xml_node& child : dives.children()) {
    if (std::string(child.name()) == "dive") file.dives.push_back(read_dive(child));
    if (std::string(child.name()) == "trip") {
      for (const pugi::xml_node& dive : child.children("dive"))
        file.dives.push_back(read_dive(dive));
    }
  }
  return file;
}

}  // namespace

std::optional<double> parse_subsurface_duration(std::string_view text) {
  text = trim_blanks(text);
  double scale = 60.0;  // a bare number is minutes in "45 min"
  if (text.size() > 4 && text.substr(text.size() - 4) == " min") {
    text = text.substr(0, text.size() - 4);
  } else if (text.size() > 2 && text.substr(text.size() - 2) == " s") {
    text = text.substr(0, text.size() - 2);
    scale = 1.0;
  }
  double parts[3] = {0, 0, 0};
  int count = 0;
  std::size_t start = 0;
  while (count < 3) {
    const std::size_t colon = text.find(':', start);
    const std::string_view piece = text.substr(
        start, colon == std::string_view::npos ? std::string_view::npos : colon - start);
    if (parse_number(piece, parts[count]) != NumberStatus::ok || parts[count] < 0.0)
      return std::nullopt;
    ++count;
    if (colon == std::string_view::npos) break;
    start = colon + 1;
    if (count == 3) return std::nullopt;
  }
  if (count == 1) return parts[0] * scale;
  if (count == 2) return parts[0] * 60.0 + parts[1];
  return parts[0] * 3600.0 + parts[1] * 60.0 + parts[2];
}

bool looks_like_subsurface_xml(std::string_view head) {
  return xml_root_is(head, "divelog") || xml_root_is(head, "dives");
}

DiveFile parse_subsurface_xml(std::string_view text, const std::string& source) {
  return SubsurfaceParser(text, source).run();
}

}  // namespace divenav
