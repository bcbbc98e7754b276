#pragma once
// A device log in memory, column by column, in SI-ish units (see docs/formats.md).
// A sensor that did not sample in a row holds NaN there (multi-rate logs).
#include <Eigen/Core>
#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "math/sample_timing.hpp"

namespace divenav {

// A GPS position taken at the surface (`# fix:` line of the native format).
struct SurfaceFix {
  double t_s = 0.0;
  double lat_deg = 0.0;
  double lon_deg = 0.0;
  double sigma_m = 5.0;  // 1-sigma horizontal accuracy
};

struct SensorLog {
  std::string source;  // file name, for messages
  std::string device;
  std::map<std::string, std::string> metadata;  // every other `# key: value` line
  std::vector<SurfaceFix> fixes;
  std::vector<std::string> ignored_columns;  // unknown header names, kept for the record
  std::vector<std::string> warnings;         // "FILE:LINE:COL: text"

  std::vector<double> t_s;
  std::vector<Eigen::Vector3d> accel_mps2;  // specific force, gravity included (+g up at rest)
  std::vector<Eigen::Vector3d> gyro_radps;
  std::vector<Eigen::Vector3d> mag_uT;  // empty vector when the log has no magnetometer
  std::vector<double> pressure_hpa;     // empty when absent
  std::vector<double> depth_m;          // empty when absent
  std::vector<double> temp_c;           // empty when absent

  [[nodiscard]] std::size_t size() const { return t_s.size(); }
  [[nodiscard]] bool has_mag() const { return !mag_uT.empty(); }
  [[nodiscard]] bool has_pressure() const { return !pressure_hpa.empty(); }
  [[nodiscard]] bool has_depth() const { return !depth_m.empty(); }
  [[nodiscard]] bool has_temperature() const { return !temp_c.empty(); }
  [[nodiscard]] double duration_s() const { return t_s.empty() ? 0.0 : t_s.back() - t_s.front(); }
  // Median sample interval of the rows (s); 0 for fewer than two rows.
  [[nodiscard]] double median_interval_s() const;
  [[nodiscard]] std::optional<std::string> meta(const std::string& key) const;
  // What the IMU readings stand for: instantaneous values when the metadata says
  // `sample_timing: instantaneous` (the simulator's), interval means otherwise (the usual IMU).
  [[nodiscard]] SampleTiming sample_timing() const;
};

[[nodiscard]] bool is_missing(double value);
[[nodiscard]] bool is_missing(const Eigen::Vector3d& value);

}  // namespace divenav
