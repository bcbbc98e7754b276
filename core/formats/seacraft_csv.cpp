#include "formats/seacraft_csv.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <map>

#include "formats/text_position.hpp"
#include "formats/utc_time.hpp"
#include "io/csv_fields.hpp"
#include "io/input_error.hpp"

namespace divenav {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kSecondsPerMinute = 60.0;
const std::array<const char*, 7> kRequired = {"Date",   "Time",   "Pos3Dx", "Pos3Dy",
                                              "Pos3Dz", "Course", "Speed"};

// "15.1.2025" and "16:16:07" -> Unix seconds of that wall-clock time (taken as UTC).
std::optional<double> wall_clock_s(std::string_view date, std::string_view time) {
  int day = 0, month = 0, year = 0, hour = 0, minute = 0, second = 0;
  char tail = 0;
  const std::string d(date);
  const std::string t(time);
  if (std::sscanf(d.c_str(), "%d.%d.%d%c", &day, &month, &year, &tail) != 3 ||
      std::sscanf(t.c_str(), "%d:%d:%d%c", &hour, &minute, &second, &tail) != 3) {
    return std::nullopt;
  }
  if (month < 1 || month > 12 || day < 1 || day > 31 || hour > 23 || minute > 59 || second > 60) {
    return std::nullopt;
  }
  return static_cast<double>(
             days_from_civil(year, static_cast<unsigned>(month), static_cast<unsigned>(day))) *
             86400.0 +
         hour * 3600.0 + minute * 60.0 + second;
}

class SeacraftParser {
 public:
  SeacraftParser(std::string_view text, std::string source, const SeacraftSettings& settings)
      : cursor_(text), source_(std::move(source)), settings_(settings) {}
  DiveFile run();

 private:
  [[noreturn]] void fail(std::size_t column, const std::string& what) const {
    throw InputError(source_, cursor_.line_number(), column, what);
  }
  void read_header(std::string_view line);
  double number(const char* name) const;
  void read_row();
  void take_out_refix(RoutePoint& point);

  LineCursor cursor_;
  std::string source_;
  SeacraftSettings settings_;
  std::vector<FieldSpan> fields_;
  std::map<std::string, std::size_t> column_;
  DiveRecord dive_;
  double start_s_ = kNaN;
  double correction_north_m_ = 0.0;  // sum of the re-fix jumps taken out so far
  double correction_east_m_ = 0.0;
};

void SeacraftParser::read_header(std::string_view line) {
  split_csv_line(line, fields_);
  for (std::size_t i = 0; i < fields_.size(); ++i) column_[std::string(fields_[i].text)] = i;
  for (const char* name : kRequired) {
    if (!column_.count(name))
      fail(1, std::string("header lacks the column '") + name + "' of a Seacraft export");
  }
}

double SeacraftParser::number(const char* name) const {
  const auto it = column_.find(name);
  if (it == column_.end()) return kNaN;
  const FieldSpan& field = fields_[it->second];
  double value = 0.0;
  if (parse_number(field.text, value) != NumberStatus::ok) {
    fail(field.column,
         std::string("column '") + name + "': " + quote_escaped(field.text) + " is not a number");
  }
  return value;
}

void SeacraftParser::take_out_refix(RoutePoint& point) {
  point.north_m -= correction_north_m_;
  point.east_m -= correction_east_m_;
  if (dive_.route.empty()) return;
  const RoutePoint& last = dive_.route.back();
  const double step_m = std::hypot(point.north_m - last.north_m, point.east_m - last.east_m);
  const double dt_s = point.t_s - last.t_s;
  const bool fast = dt_s <= 0.0 || step_m / dt_s > settings_.refix_min_speed_mps;
  const bool surface =
      point.depth_m < settings_.surface_depth_m || last.depth_m < settings_.surface_depth_m;
  if (step_m <= settings_.refix_min_step_m || !fast || !surface) return;
  const double jump_north_m = point.north_m - last.north_m;
  const double jump_east_m = point.east_m - last.east_m;
  correction_north_m_ += jump_north_m;
  correction_east_m_ += jump_east_m;
  point.north_m = last.north_m;
  point.east_m = last.east_m;
  char value[96];
  std::snprintf(value, sizeof value, "north_m=%.2f east_m=%.2f", jump_north_m, jump_east_m);
  dive_.events.push_back({point.t_s, "gps-refix", value});
  dive_.route_refixes.push_back({point.t_s, jump_north_m, jump_east_m});
}

void SeacraftParser::read_row() {
  if (fields_.size() != column_.size()) {
    fail(1, "expected " + std::to_string(column_.size()) + " fields as in the header, found " +
                std::to_string(fields_.size()) + " (file truncated?)");
  }
  const FieldSpan& date = fields_[column_.at("Date")];
  const auto wall = wall_clock_s(date.text, fields_[column_.at("Time")].text);
  if (!wall) {
    fail(date.column, "Date/Time " + quote_escaped(date.text) + " " +
                          quote_escaped(fields_[column_.at("Time")].text) +
                          " is not d.M.yyyy H:mm:ss");
  }
  if (std::isnan(start_s_)) start_s_ = *wall;
  const double t_s = *wall - start_s_;
  if (t_s < (dive_.samples.empty() ? 0.0 : dive_.samples.back().t_s))
    fail(date.column, "time goes backwards");
  const double course = number("Course");
  RoutePoint point{t_s,
                   number("Pos3Dx"),
                   number("Pos3Dy"),
                   number("Pos3Dz"),
                   course,
                   number("Speed") / kSecondsPerMinute};
  take_out_refix(point);
  dive_.route.push_back(point);
  dive_.samples.push_back({t_s, point.depth_m, number("Temp"), course});
  if (const double distance = number("Distance"); !std::isnan(distance))
    dive_.declared_route_length_m = distance;
}

DiveFile SeacraftParser::run() {
  std::string_view line;
  while (cursor_.next(line)) {
    if (trim_blanks(line).empty()) continue;
    if (column_.empty()) {
      read_header(line);
      continue;
    }
    split_csv_line(line, fields_);
    read_row();
  }
  if (column_.empty()) throw InputError(source_, 1, 1, "empty file: no Seacraft header");
  dive_.computer = "Seacraft ENC";
  if (!std::isnan(start_s_)) {
    dive_.start_utc_s = start_s_;
    dive_.start_is_local = true;
  }
  return one_dive_file("seacraft-csv", source_, std::move(dive_));
}

}  // namespace

bool looks_like_seacraft_csv(std::string_view head) {
  const std::size_t end = head.find('\n');
  const std::string_view first = head.substr(0, end);
  return first.find("Pos3Dx") != std::string_view::npos &&
         first.find("Date") != std::string_view::npos;
}

DiveFile parse_seacraft_csv(std::string_view text, const std::string& source,
                            const SeacraftSettings& settings) {
  return SeacraftParser(text, source, settings).run();
}

}  // namespace divenav
