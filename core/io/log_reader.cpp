#include "io/log_reader.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>

#include "geo/earth_model.hpp"
#include "io/csv_fields.hpp"
#include "io/file_text.hpp"
#include "io/input_error.hpp"
#include "io/log_columns.hpp"
#include "io/sensor_range.hpp"

namespace divenav {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::size_t kMaxWarningsPerKind = 5;
constexpr std::size_t kChannelCount = 7;

struct HeaderColumn {
  std::string name;
  std::optional<ColumnMeaning> meaning;
};

// Which (channel, axis) pairs the header has.
using ChannelPresence = std::array<std::array<bool, 3>, kChannelCount>;

// One parse in progress; the members are the state the row loop needs.
class LogParser {
 public:
  LogParser(std::string_view text, std::string source) : cursor_(text) {
    log_.source = std::move(source);
  }
  SensorLog run();

 private:
  void read_comment(std::string_view line);
  void read_fix(std::string_view value, std::size_t value_column);
  void read_header(std::string_view line);
  void require_columns(std::string_view line) const;
  void reserve_rows();
  void read_row(std::string_view line);
  void store_triple(std::vector<Eigen::Vector3d>& target, const std::array<double, 3>& value,
                    const std::array<std::size_t, 3>& columns, Channel channel);
  void check_time(double t_s, std::size_t column);
  void check_units() const;
  void warn_about_gaps();
  [[nodiscard]] bool has(Channel channel, int axis = 0) const {
    return presence_[static_cast<std::size_t>(channel)][static_cast<std::size_t>(axis)];
  }
  [[noreturn]] void fail(std::size_t column, const std::string& text) const {
    throw InputError(log_.source, cursor_.line_number(), column, text);
  }

  LineCursor cursor_;
  SensorLog log_;
  std::vector<HeaderColumn> header_;
  ChannelPresence presence_{};
  std::vector<FieldSpan> fields_;
  bool header_seen_ = false;
  std::size_t header_line_ = 0;
  std::size_t repeated_times_ = 0;
  std::vector<std::size_t> row_lines_;  // source line of each row, for gap warnings
};

void LogParser::read_fix(std::string_view value, std::size_t value_column) {
  SurfaceFix fix;
  bool has_lat = false;
  bool has_lon = false;
  std::size_t position = 0;
  while (position < value.size()) {
    if (value[position] == ' ') {
      ++position;
      continue;
    }
    std::size_t end = value.find(' ', position);
    if (end == std::string_view::npos) end = value.size();
    const std::string_view token = value.substr(position, end - position);
    const std::size_t column = value_column + position;
    const std::size_t equals = token.find('=');
    if (equals == std::string_view::npos) {
      fail(column, "fix: expected key=value, found '" + escape_input(token) + "'");
    }
    const std::string key(token.substr(0, equals));
    double number = 0.0;
    if (parse_number(token.substr(equals + 1), number) != NumberStatus::ok) {
      fail(column + equals + 1, "fix: '" + escape_input(key) + "' needs a finite number");
    }
    if (key == "t") {
      fix.t_s = number;
    } else if (key == "lat") {
      fix.lat_deg = number;
      has_lat = true;
    } else if (key == "lon") {
      fix.lon_deg = number;
      has_lon = true;
    } else if (key == "sigma_m") {
      fix.sigma_m = number;
    } else {
      fail(column, "fix: unknown key '" + escape_input(key) + "' (expected t, lat, lon, sigma_m)");
    }
    position = end;
  }
  if (!has_lat || !has_lon) fail(value_column, "fix: needs both lat= and lon=");
  if (std::abs(fix.lat_deg) > 90.0) fail(value_column, "fix: latitude outside [-90, 90]");
  if (std::abs(fix.lon_deg) > 180.0) fail(value_column, "fix: longitude outside [-180, 180]");
  if (!(fix.sigma_m > 0.0)) fail(value_column, "fix: sigma_m must be positive");
  log_.fixes.push_back(fix);
}

void LogParser::read_comment(std::string_view line) {
  const std::size_t colon = line.find(':');
  if (colon == std::string_view::npos) return;  // a plain comment
  const std::string key(trim_blanks(line.substr(1, colon - 1)));
  std::size_t value_start = colon + 1;
  while (value_start < line.size() && line[value_start] == ' ') ++value_start;
  const std::string_view value = trim_blanks(line.substr(value_start));
  const std::size_t value_column = value_start + 1;
  if (key == "divenav-log") {
    if (value != "1") {
      fail(value_column, "unsupported divenav-log version '" + escape_input(value) +
                             "' (this program reads version 1)");
    }
  } else if (key == "device") {
    log_.device = std::string(value);
  } else if (key == "fix") {
    read_fix(value, value_column);
  } else if (!key.empty() && key.find(' ') == std::string::npos) {
    log_.metadata[key] = std::string(value);
  }
}

void LogParser::require_columns(std::string_view line) const {
  const auto require = [&](Channel channel, int axes, const char* expected) {
    for (int axis = 0; axis < axes; ++axis) {
      if (!has(channel, axis)) {
        fail(1, std::string("header lacks a required column: ") + expected + " (header is '" +
                    escape_input(line) + "')");
      }
    }
  };
  require(Channel::time, 1, "t (or 'Time (s)')");
  require(Channel::accel, 3, "ax, ay, az (or 'Accelerometer X (g)', ...)");
  require(Channel::gyro, 3, "gx, gy, gz (or 'Gyroscope X (deg/s)', ...)");
  const int mag_axes = has(Channel::mag, 0) + has(Channel::mag, 1) + has(Channel::mag, 2);
  if (mag_axes != 0 && mag_axes != 3) {
    fail(1, "header has only some magnetometer axes; need mx, my and mz");
  }
}

// One count of the lines left (a fast pass over the text) reserves the columns exactly: an
// estimate from the first row's length regrew them when later rows were longer, or
// over-reserved them when shorter (multi-rate logs leave cells empty).
void LogParser::reserve_rows() {
  const std::size_t rows = cursor_.remaining_lines() + 1;  // this row and the ones after it
  log_.t_s.reserve(rows);
  log_.accel_mps2.reserve(rows);
  log_.gyro_radps.reserve(rows);
  row_lines_.reserve(rows);
  if (has(Channel::mag)) log_.mag_uT.reserve(rows);
  if (has(Channel::pressure)) log_.pressure_hpa.reserve(rows);
  if (has(Channel::depth)) log_.depth_m.reserve(rows);
  if (has(Channel::temperature)) log_.temp_c.reserve(rows);
}

void LogParser::read_header(std::string_view line) {
  if (looks_binary(line)) {
    fail(1, "this is a binary file, not a text sensor log (it starts '" + escape_input(line, 24) +
                "'); DiveNav reads CSV logs, see docs/formats.md");
  }
  split_csv_line(line, fields_);
  for (const FieldSpan& field : fields_) {
    HeaderColumn column{std::string(field.text), std::nullopt};
    try {
      column.meaning = interpret_column(field.text);
    } catch (const std::invalid_argument& error) {
      fail(field.column, error.what());
    }
    if (column.meaning) {
      auto& seen = presence_[static_cast<std::size_t>(column.meaning->channel)]
                            [static_cast<std::size_t>(column.meaning->axis)];
      if (seen) fail(field.column, "column '" + escape_input(column.name) + "' repeats a quantity");
      seen = true;
    } else {
      log_.ignored_columns.push_back(column.name);
    }
    header_.push_back(std::move(column));
  }
  require_columns(line);
  header_seen_ = true;
  header_line_ = cursor_.line_number();
}

void LogParser::check_time(double t_s, std::size_t column) {
  if (log_.t_s.empty()) return;
  const double previous = log_.t_s.back();
  if (t_s < previous) {
    fail(column, "time goes backwards: t=" + std::to_string(t_s) + " s after t=" +
                     std::to_string(previous) + " s");
  }
  if (t_s == previous) {
    ++repeated_times_;
    if (repeated_times_ <= kMaxWarningsPerKind) {
      log_.warnings.push_back(format_location(log_.source, cursor_.line_number(), column,
                                              "timestamp repeats the previous row's"));
    }
  }
}

void LogParser::store_triple(std::vector<Eigen::Vector3d>& target,
                             const std::array<double, 3>& value,
                             const std::array<std::size_t, 3>& columns, Channel channel) {
  const int present = !std::isnan(value[0]) + !std::isnan(value[1]) + !std::isnan(value[2]);
  if (present != 0 && present != 3) {
    const std::size_t axis = std::isnan(value[0]) ? 0 : (std::isnan(value[1]) ? 1 : 2);
    fail(columns[axis], "incomplete " + channel_name(channel) + " sample: an axis is empty");
  }
  target.emplace_back(value[0], value[1], value[2]);
}

void LogParser::read_row(std::string_view line) {
  if (log_.t_s.empty()) reserve_rows();
  split_csv_line(line, fields_);
  if (fields_.size() != header_.size()) {
    const std::size_t column = line.size() + 1;
    fail(column, "expected " + std::to_string(header_.size()) + " fields as in the header (line " +
                     std::to_string(header_line_) + "), found " + std::to_string(fields_.size()) +
                     (cursor_.last_line_unterminated() ? " (file truncated?)" : ""));
  }
  std::array<std::array<double, 3>, kChannelCount> values;
  std::array<std::array<std::size_t, 3>, kChannelCount> columns{};
  for (auto& row : values) row.fill(kNaN);
  for (std::size_t i = 0; i < fields_.size(); ++i) {
    const auto& meaning = header_[i].meaning;
    if (!meaning) continue;
    double number = 0.0;
    const NumberStatus status = parse_number(fields_[i].text, number);
    if (status == NumberStatus::invalid) {
      fail(fields_[i].column, "column '" + escape_input(header_[i].name) + "': '" +
                                  escape_input(fields_[i].text) + "' is not a number");
    }
    if (status == NumberStatus::not_finite) {
      fail(fields_[i].column, "column '" + escape_input(header_[i].name) + "': '" +
                                  escape_input(fields_[i].text) + "' is not a finite number");
    }
    const auto channel = static_cast<std::size_t>(meaning->channel);
    const auto axis = static_cast<std::size_t>(meaning->axis);
    columns[channel][axis] = fields_[i].column;
    if (status != NumberStatus::ok) continue;
    const double value = meaning->scale * number + meaning->offset;
    const std::string impossible = out_of_range_reason(meaning->channel, value);
    if (!impossible.empty()) fail(fields_[i].column, "column '" + escape_input(header_[i].name) + "': " + impossible);
    values[channel][axis] = value;
  }
  const auto at = [](Channel c) { return static_cast<std::size_t>(c); };
  const double t_s = values[at(Channel::time)][0];
  if (std::isnan(t_s)) fail(columns[at(Channel::time)][0], "the time cell is empty");
  check_time(t_s, columns[at(Channel::time)][0]);
  store_triple(log_.accel_mps2, values[at(Channel::accel)], columns[at(Channel::accel)],
               Channel::accel);
  store_triple(log_.gyro_radps, values[at(Channel::gyro)], columns[at(Channel::gyro)],
               Channel::gyro);
  if (has(Channel::mag)) {
    store_triple(log_.mag_uT, values[at(Channel::mag)], columns[at(Channel::mag)], Channel::mag);
  }
  if (has(Channel::pressure)) log_.pressure_hpa.push_back(values[at(Channel::pressure)][0]);
  if (has(Channel::depth)) log_.depth_m.push_back(values[at(Channel::depth)][0]);
  if (has(Channel::temperature)) log_.temp_c.push_back(values[at(Channel::temperature)][0]);
  log_.t_s.push_back(t_s);
  row_lines_.push_back(cursor_.line_number());
}

// Median of |v| over the present samples of a vector channel; NaN when none.
double median_norm(const std::vector<Eigen::Vector3d>& samples) {
  std::vector<double> norms;
  norms.reserve(samples.size());
  for (const auto& sample : samples) {
    if (!sample.hasNaN()) norms.push_back(sample.norm());
  }
  if (norms.empty()) return kNaN;
  auto middle = norms.begin() + static_cast<std::ptrdiff_t>(norms.size() / 2);
  std::nth_element(norms.begin(), middle, norms.end());
  return *middle;
}

double median_present(std::vector<double> samples) {
  std::erase_if(samples, [](double v) { return std::isnan(v); });
  if (samples.empty()) return kNaN;
  auto middle = samples.begin() + static_cast<std::ptrdiff_t>(samples.size() / 2);
  std::nth_element(samples.begin(), middle, samples.end());
  return *middle;
}

// Catches the commonest unit mistakes (g written as m/s², Pa or bar written as hPa) before they
// turn into a silently wrong track.
void LogParser::check_units() const {
  const double accel = median_norm(log_.accel_mps2);
  if (accel > 0.5 && accel < 2.0) {
    throw InputError(log_.source, header_line_, 0,
                     "accelerometer magnitude has median " + std::to_string(accel) +
                         ", which looks like g, not m/s²: label the columns in g (e.g. "
                         "'Accelerometer X (g)') or convert them");
  }
  if (accel > 40.0 && accel < 200.0) {
    throw InputError(log_.source, header_line_, 0,
                     "accelerometer magnitude has median " + std::to_string(accel) +
                         " m/s² (about " + std::to_string(accel / kStandardGravity_mps2) +
                         " g): the unit label is probably wrong");
  }
  if (!log_.pressure_hpa.empty()) {
    const double pressure = median_present(log_.pressure_hpa);
    if (pressure < 300.0 || pressure > 60000.0) {
      throw InputError(log_.source, header_line_, 0,
                       "pressure has median " + std::to_string(pressure) +
                           " hPa, outside anything a diver meets (300-60000 hPa): wrong unit?");
    }
  }
}

// A gap is an interval over five times the median: samples were lost or the logger paused.
void LogParser::warn_about_gaps() {
  const double median_s = log_.median_interval_s();
  if (!(median_s > 0.0)) return;
  std::size_t gaps = 0;
  for (std::size_t i = 1; i < log_.t_s.size(); ++i) {
    const double interval_s = log_.t_s[i] - log_.t_s[i - 1];
    if (interval_s <= 5.0 * median_s) continue;
    if (++gaps <= kMaxWarningsPerKind) {
      log_.warnings.push_back(format_location(
          log_.source, row_lines_[i], 0,
          "gap of " + std::to_string(interval_s) + " s in the samples (median interval " +
              std::to_string(median_s) + " s)"));
    }
  }
  if (gaps > kMaxWarningsPerKind) {
    log_.warnings.push_back(format_location(log_.source, 0, 0,
                                            std::to_string(gaps) + " gaps in the samples in all"));
  }
}

SensorLog LogParser::run() {
  std::string_view line;
  while (cursor_.next(line)) {
    const std::string_view content = trim_blanks(line);
    if (content.empty()) continue;
    if (content.front() == '#') {
      read_comment(line);
    } else if (!header_seen_) {
      read_header(line);
    } else {
      read_row(line);
    }
  }
  if (!header_seen_) throw InputError(log_.source, 0, 0, "no header line: this is not a sensor log");
  if (log_.t_s.size() < 2) {
    throw InputError(log_.source, cursor_.line_number(), 0,
                     "fewer than two data rows: nothing to process");
  }
  if (repeated_times_ > kMaxWarningsPerKind) {
    log_.warnings.push_back(format_location(
        log_.source, 0, 0, std::to_string(repeated_times_) + " rows repeat the previous timestamp"));
  }
  warn_about_gaps();
  check_units();
  return std::move(log_);
}

}  // namespace

SensorLog parse_sensor_log(std::string_view text, const std::string& source_name) {
  return LogParser(text, source_name).run();
}

SensorLog read_sensor_log(const std::filesystem::path& path) {
  const std::string text = read_file_text(path);
  return parse_sensor_log(text, path.string());
}

}  // namespace divenav
