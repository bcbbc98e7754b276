#include "formats/phyphox.hpp"

#include <cmath>
#include <limits>

#include "formats/bundle_csv.hpp"
#include "formats/imu_streams.hpp"
#include "io/csv_fields.hpp"
#include "io/input_error.hpp"

namespace divenav {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kDefaultFixSigmaM = 10.0;

bool starts_with(const std::string& text, const std::string& prefix) {
  return text.compare(0, prefix.size(), prefix) == 0;
}

// Columns of one quantity: "acceleration x", "acceleration y", "acceleration z".
std::vector<int> axes_of(const std::vector<std::string>& headers, const std::string& quantity) {
  std::vector<int> columns(3, -1);
  for (std::size_t i = 0; i < headers.size(); ++i) {
    const std::string key = header_key(headers[i]);
    for (int axis = 0; axis < 3; ++axis) {
      if (key == quantity + " " + std::string(1, static_cast<char>('x' + axis)))
        columns[static_cast<std::size_t>(axis)] = static_cast<int>(i);
    }
  }
  return columns;
}

int column_of(const std::vector<std::string>& headers, const std::string& key_prefix) {
  for (std::size_t i = 0; i < headers.size(); ++i) {
    if (starts_with(header_key(headers[i]), key_prefix)) return static_cast<int>(i);
  }
  return -1;
}

struct Sheet {  // what one CSV holds, by column
  int time = -1;
  std::vector<int> accel, gyro, mag;
  int pressure = -1, lat = -1, lon = -1, accuracy = -1;
};

Sheet sheet_of(const std::vector<std::string>& headers) {
  Sheet sheet;
  sheet.time = column_of(headers, "time");
  sheet.accel = axes_of(headers, "acceleration");
  sheet.gyro = axes_of(headers, "gyroscope");
  sheet.mag = axes_of(headers, "magnetic field");
  sheet.pressure = column_of(headers, "pressure");
  sheet.lat = column_of(headers, "latitude");
  sheet.lon = column_of(headers, "longitude");
  sheet.accuracy = column_of(headers, "horizontal accuracy");
  return sheet;
}

bool complete(const std::vector<int>& axes) {
  return axes[0] >= 0 && axes[1] >= 0 && axes[2] >= 0;
}

void add_vector(VectorStream& stream, const std::vector<double>& v, std::size_t at) {
  const Eigen::Vector3d value(v[at], v[at + 1], v[at + 2]);
  if (std::isnan(v[0]) || value.hasNaN()) return;  // a NaN cell: the sensor skipped this row
  if (!stream.t_s.empty() && v[0] < stream.t_s.back()) return;
  stream.t_s.push_back(v[0]);
  stream.value.push_back(value);
}

void read_sheet(const FileBundle& bundle, const std::string& member, ImuStreams& streams) {
  Sheet sheet;
  read_bundle_csv(
      bundle, member,
      [&](const std::vector<std::string>& headers) {
        sheet = sheet_of(headers);
        if (sheet.time < 0)
          throw InputError(bundle.display_name(member), 1, 1, "header has no 'Time (s)' column");
        std::vector<int> columns = {sheet.time};
        for (const auto* axes : {&sheet.accel, &sheet.gyro, &sheet.mag})
          columns.insert(columns.end(), axes->begin(), axes->end());
        columns.insert(columns.end(), {sheet.pressure, sheet.lat, sheet.lon, sheet.accuracy});
        return columns;
      },
      [&](const std::vector<double>& v, std::size_t) {
        if (complete(sheet.accel)) add_vector(streams.specific_force_mps2, v, 1);
        if (complete(sheet.gyro)) add_vector(streams.gyro_radps, v, 4);
        if (complete(sheet.mag)) add_vector(streams.mag_uT, v, 7);
        if (sheet.pressure >= 0 && !std::isnan(v[0]) && !std::isnan(v[10])) {
          streams.pressure_hpa.t_s.push_back(v[0]);
          streams.pressure_hpa.value.push_back(v[10]);
        }
        if (sheet.lat >= 0 && sheet.lon >= 0 && !std::isnan(v[0]) && !std::isnan(v[11]) &&
            !std::isnan(v[12])) {
          streams.fixes.push_back({v[0], v[11], v[12], v[13] > 0.0 ? v[13] : kDefaultFixSigmaM});
        }
        return true;
      });
}

// meta/time.csv: the START row's "system time" (Unix s) is the experiment's time zero.
std::optional<double> start_time(const FileBundle& bundle) {
  const auto member = bundle.find("time.csv");
  if (!member) return std::nullopt;
  std::optional<double> start;
  read_bundle_csv(
      bundle, *member,
      [&](const std::vector<std::string>& headers) {
        return std::vector<int>{column_of(headers, "experiment time"),
                                column_of(headers, "system time")};
      },
      [&](const std::vector<double>& v, std::size_t) {
        // The first row is START in phyphox's own order (the event column is text, not read).
        if (!start && !std::isnan(v[1])) start = v[1] - (std::isnan(v[0]) ? 0.0 : v[0]);
        return false;
      });
  return start;
}

}  // namespace

bool looks_like_phyphox(const FileBundle& bundle) {
  return bundle.find("Raw Data.csv") || (bundle.find("time.csv") && bundle.find("device.csv"));
}

DiveFile read_phyphox(const FileBundle& bundle, const std::string& source) {
  ImuStreams streams;
  for (const std::string& member : bundle.members()) {
    const std::size_t slash = member.rfind('/');
    const std::string folder = slash == std::string::npos ? "" : member.substr(0, slash);
    const bool meta =
        folder == "meta" || (folder.size() > 5 && folder.substr(folder.size() - 5) == "/meta");
    if (meta || member.size() < 4 || member.substr(member.size() - 4) != ".csv") continue;
    read_sheet(bundle, member, streams);
  }
  SensorLog log = assemble_sensor_log(streams, source);
  log.device = "phyphox";
  return imu_recording_file("phyphox", std::move(log), start_time(bundle));
}

}  // namespace divenav
