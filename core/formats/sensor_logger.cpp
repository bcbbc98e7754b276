#include "formats/sensor_logger.hpp"

#include <cctype>
#include <cmath>
#include <limits>
#include <map>

#include "formats/bundle_csv.hpp"
#include "formats/imu_streams.hpp"
#include "formats/text_position.hpp"
#include "io/csv_fields.hpp"
#include "io/input_error.hpp"

namespace divenav {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kNanosecond = 1e-9;
constexpr double kDefaultFixSigmaM = 10.0;

std::string lower(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

// Index of the column whose key is `name`, or whose key ends with " name" ("accelerometer z").
int column_named(const std::vector<std::string>& headers, const std::string& name) {
  for (std::size_t i = 0; i < headers.size(); ++i) {
    const std::string key = header_key(headers[i]);
    if (key == name ||
        (key.size() > name.size() && key.substr(key.size() - name.size() - 1) == " " + name)) {
      return static_cast<int>(i);
    }
  }
  return -1;
}

struct Metadata {
  std::map<std::string, std::string> values;
  [[nodiscard]] std::string get(const std::string& key) const {
    const auto it = values.find(lower(key));
    return it == values.end() ? std::string() : it->second;
  }
};

// Metadata.csv: one header row, one value row.
Metadata read_metadata(const FileBundle& bundle) {
  Metadata metadata;
  const auto member = bundle.find("Metadata.csv");
  if (!member) return metadata;
  std::vector<std::string> rows;
  bundle.for_each_line(*member, [&](std::string_view line, std::size_t) {
    if (!trim_blanks(line).empty()) rows.emplace_back(line);
    return rows.size() < 2;
  });
  if (rows.size() < 2) return metadata;
  std::vector<FieldSpan> keys;
  std::vector<FieldSpan> values;
  split_csv_line(rows[0], keys);
  split_csv_line(rows[1], values);
  for (std::size_t i = 0; i < keys.size() && i < values.size(); ++i) {
    metadata.values[lower(std::string(keys[i].text))] = std::string(values[i].text);
  }
  return metadata;
}

class SensorLoggerReader {
 public:
  SensorLoggerReader(const FileBundle& bundle, std::string source)
      : bundle_(bundle), source_(std::move(source)) {}
  DiveFile run();

 private:
  // time (ns) and the three axes of a sensor file; empty when the file is absent.
  VectorStream read_vectors(const char* file, bool required);
  ScalarStream read_pressure();
  std::vector<SurfaceFix> read_locations();
  double seconds_of(double time_ns) const { return (time_ns - t0_ns_) * kNanosecond; }
  void check_increasing(const std::string& member, std::vector<double>& t, std::size_t line,
                        double value) const;

  const FileBundle& bundle_;
  std::string source_;
  double t0_ns_ = kNaN;
};

void SensorLoggerReader::check_increasing(const std::string& member, std::vector<double>& t,
                                          std::size_t line, double value) const {
  if (!t.empty() && value < t.back()) {
    throw InputError(bundle_.display_name(member), line, 1, "time goes backwards");
  }
  t.push_back(value);
}

VectorStream SensorLoggerReader::read_vectors(const char* file, bool required) {
  VectorStream stream;
  const auto member = bundle_.find(file);
  if (!member) {
    if (required)
      throw InputError(source_, 0, 0, std::string("a Sensor Logger recording without ") + file);
    return stream;
  }
  read_bundle_csv(
      bundle_, *member,
      [&](const std::vector<std::string>& headers) {
        std::vector<int> columns = {column_named(headers, "time"), column_named(headers, "x"),
                                    column_named(headers, "y"), column_named(headers, "z")};
        for (const int c : columns) {
          if (c < 0)
            throw InputError(bundle_.display_name(*member), 1, 1,
                             "header needs time, x, y and z columns");
        }
        return columns;
      },
      [&](const std::vector<double>& v, std::size_t line) {
        if (std::isnan(v[0]) || std::isnan(v[1]) || std::isnan(v[2]) || std::isnan(v[3]))
          return true;
        if (std::isnan(t0_ns_)) t0_ns_ = v[0];
        check_increasing(*member, stream.t_s, line, seconds_of(v[0]));
        stream.value.emplace_back(v[1], v[2], v[3]);
        return true;
      });
  return stream;
}

ScalarStream SensorLoggerReader::read_pressure() {
  ScalarStream stream;
  const auto member = bundle_.find("Barometer.csv");
  if (!member) return stream;
  read_bundle_csv(
      bundle_, *member,
      [&](const std::vector<std::string>& headers) {
        const std::vector<int> columns = {column_named(headers, "time"),
                                          column_named(headers, "pressure")};
        if (columns[0] < 0 || columns[1] < 0) {
          throw InputError(bundle_.display_name(*member), 1, 1,
                           "header needs time and pressure columns");
        }
        return columns;
      },
      [&](const std::vector<double>& v, std::size_t line) {
        if (std::isnan(v[0]) || std::isnan(v[1])) return true;
        check_increasing(*member, stream.t_s, line, seconds_of(v[0]));
        stream.value.push_back(v[1]);  // hPa
        return true;
      });
  return stream;
}

std::vector<SurfaceFix> SensorLoggerReader::read_locations() {
  std::vector<SurfaceFix> fixes;
  const auto member = bundle_.find("Location.csv");
  if (!member) return fixes;
  read_bundle_csv(
      bundle_, *member,
      [&](const std::vector<std::string>& headers) {
        const std::vector<int> columns = {
            column_named(headers, "time"), column_named(headers, "latitude"),
            column_named(headers, "longitude"), column_named(headers, "horizontalaccuracy")};
        if (columns[0] < 0 || columns[1] < 0 || columns[2] < 0) {
          throw InputError(bundle_.display_name(*member), 1, 1,
                           "header needs time, latitude and longitude");
        }
        return columns;
      },
      [&](const std::vector<double>& v, std::size_t line) {
        if (std::isnan(v[0]) || std::isnan(v[1]) || std::isnan(v[2])) return true;
        if (std::abs(v[1]) > 90.0 || std::abs(v[2]) > 180.0) {
          throw InputError(bundle_.display_name(*member), line, 1,
                           "latitude/longitude outside the globe");
        }
        const double sigma = v[3] > 0.0 ? v[3] : kDefaultFixSigmaM;
        fixes.push_back({seconds_of(v[0]), v[1], v[2], sigma});
        return true;
      });
  return fixes;
}

double median_norm(const std::vector<Eigen::Vector3d>& values) {
  std::vector<double> norms;
  for (const Eigen::Vector3d& v : values) {
    if (!v.hasNaN()) norms.push_back(v.norm());
  }
  if (norms.empty()) return kNaN;
  std::nth_element(norms.begin(), norms.begin() + static_cast<std::ptrdiff_t>(norms.size() / 2),
                   norms.end());
  return norms[norms.size() / 2];
}

bool looks_like_gravity_magnitude(double median_mps2) {
  return median_mps2 > 5.0 && median_mps2 < 15.0;
}

// Accelerometer (gravity excluded) + gravity, in Android's sign convention, = specific force.
// An accelerometer file that already holds about 1 g (a version or setting writing the raw
// sensor) is taken as it is rather than counting gravity twice.
VectorStream specific_force(const VectorStream& accel, const VectorStream& gravity,
                            bool apple_signs, const std::string& source) {
  VectorStream force = accel;
  const bool includes_gravity = looks_like_gravity_magnitude(median_norm(accel.value));
  if (!gravity.empty() && !includes_gravity) {
    std::size_t cursor = 0;
    for (std::size_t i = 0; i < force.t_s.size(); ++i) {
      const Eigen::Vector3d g = interpolate(gravity, force.t_s[i], 1.0, cursor);
      force.value[i] =
          g.hasNaN() ? Eigen::Vector3d::Constant(kNaN) : Eigen::Vector3d(force.value[i] + g);
    }
  }
  if (apple_signs) {
    for (Eigen::Vector3d& f : force.value) f = -f;
  }
  const double median = median_norm(force.value);
  if (!std::isnan(median) && !looks_like_gravity_magnitude(median)) {
    throw InputError(
        source, 0, 0,
        "the rebuilt specific force has median magnitude " + std::to_string(median) +
            " m/s² (expected about 9.8): " +
            (gravity.empty() ? "Gravity.csv is missing and Accelerometer.csv excludes gravity"
                             : "units or sign conventions differ from Sensor Logger's"));
  }
  // Drop the rows gravity did not cover.
  VectorStream kept;
  for (std::size_t i = 0; i < force.t_s.size(); ++i) {
    if (force.value[i].hasNaN()) continue;
    kept.t_s.push_back(force.t_s[i]);
    kept.value.push_back(force.value[i]);
  }
  return kept;
}

DiveFile SensorLoggerReader::run() {
  const Metadata metadata = read_metadata(bundle_);
  const std::string platform = lower(metadata.get("platform"));
  const std::string standardised = lower(metadata.get("standardisation"));
  const bool apple_signs = platform == "ios" && standardised != "true" && standardised != "1";
  const VectorStream accel = read_vectors("Accelerometer.csv", true);
  const VectorStream gravity = read_vectors("Gravity.csv", false);
  ImuStreams streams;
  streams.specific_force_mps2 = specific_force(accel, gravity, apple_signs, source_);
  streams.gyro_radps = read_vectors("Gyroscope.csv", true);
  streams.mag_uT = read_vectors("Magnetometer.csv", false);
  streams.pressure_hpa = read_pressure();
  streams.fixes = read_locations();
  SensorLog log = assemble_sensor_log(streams, source_);
  log.device =
      "Sensor Logger" + (platform.empty() ? std::string() : " (" + metadata.get("platform") + ")");
  for (const char* key : {"appVersion", "sampleRateMs", "standardisation", "device name"}) {
    const std::string value = metadata.get(key);
    std::string name = key;
    for (char& c : name) {
      if (c == ' ') c = '_';
    }
    if (!value.empty()) log.metadata["sensorlogger_" + name] = value;
  }
  std::optional<double> start_utc_s;
  if (!std::isnan(t0_ns_)) start_utc_s = t0_ns_ * kNanosecond;
  return imu_recording_file("sensor-logger", std::move(log), start_utc_s);
}

}  // namespace

bool looks_like_sensor_logger(const FileBundle& bundle) {
  return bundle.find("Accelerometer.csv") &&
         (bundle.find("Metadata.csv") || bundle.find("Gravity.csv"));
}

DiveFile read_sensor_logger(const FileBundle& bundle, const std::string& source) {
  return SensorLoggerReader(bundle, source).run();
}

}  // namespace divenav
