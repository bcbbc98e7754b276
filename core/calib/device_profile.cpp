#include "calib/device_profile.hpp"

#include <Eigen/LU>
#include <cmath>

#include "formats/json_text.hpp"
#include "io/file_text.hpp"
#include "io/input_error.hpp"
#include "signal/noise_report.hpp"

namespace divenav {
namespace {

constexpr int kProfileVersion = 1;

nlohmann::json vector_json(const Eigen::Vector3d& v) {
  return {v.x(), v.y(), v.z()};
}

nlohmann::json matrix_json(const Eigen::Matrix3d& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (int i = 0; i < 3; ++i) rows.push_back({m(i, 0), m(i, 1), m(i, 2)});
  return rows;
}

nlohmann::json estimated_json(const CalibrationEstimated& e) {
  return {{"gyro_bias", e.gyro_bias},         {"accel_bias", e.accel_bias},
          {"accel_scale", e.accel_scale},     {"mag_hard_iron", e.mag_hard_iron},
          {"mag_soft_iron", e.mag_soft_iron}, {"noise", e.noise}};
}

nlohmann::json report_json(const CalibrationReport& r) {
  return {{"mag_window_begin_s", r.mag_window_begin_s},
          {"mag_window_end_s", r.mag_window_end_s},
          {"rest_segments", r.rest_segments},
          {"rest_s", r.rest_s},
          {"gyro_bias_sigma_radps", vector_json(r.gyro_bias_sigma_radps)},
          {"gyro_segment_spread_radps", vector_json(r.gyro_segment_spread_radps)},
          {"accel_orientations", r.accel_orientations},
          {"accel_residual_mps2", r.accel_residual_mps2},
          {"mag",
           {{"points", r.mag.points},
            {"used", r.mag.used},
            {"outliers", r.mag.outliers},
            {"residual_rms_uT", r.mag.residual_rms_uT},
            {"coverage", r.mag.coverage},
            {"spread", r.mag.spread},
            {"field_strength_uT", r.mag.field_strength_uT},
            {"raw_radius_uT", r.mag.raw_radius_uT},
            {"axis_ratio", r.mag.axis_ratio},
            {"hard_iron_sigma_uT", r.mag.hard_iron_sigma_uT},
            {"soft_iron_sigma", r.mag.soft_iron_sigma},
            {"dilution", r.mag.dilution}}},
          {"notes", r.notes}};
}

// Reading with messages that name the key and what was expected.
class ProfileReader {
 public:
  ProfileReader(const nlohmann::json& json, std::string source)
      : json_(json), source_(std::move(source)) {}

  [[nodiscard]] const nlohmann::json& at(const nlohmann::json& object, const char* key) const {
    if (!object.is_object() || !object.contains(key))
      fail(std::string("missing key '") + key + "'");
    return object.at(key);
  }
  [[nodiscard]] double number(const nlohmann::json& value, const std::string& what) const {
    if (!value.is_number() || !std::isfinite(value.get<double>())) {
      fail("'" + what + "' must be a finite number");
    }
    return value.get<double>();
  }
  [[nodiscard]] Eigen::Vector3d vector(const nlohmann::json& object, const char* key) const {
    const nlohmann::json& value = at(object, key);
    if (!value.is_array() || value.size() != 3)
      fail(std::string("'") + key + "' must hold 3 numbers");
    return {number(value[0], key), number(value[1], key), number(value[2], key)};
  }
  [[nodiscard]] Eigen::Matrix3d matrix(const nlohmann::json& object, const char* key) const {
    const nlohmann::json& value = at(object, key);
    if (!value.is_array() || value.size() != 3) fail(std::string("'") + key + "' must be 3 rows");
    Eigen::Matrix3d m;
    for (int i = 0; i < 3; ++i) {
      const nlohmann::json& row = value[static_cast<std::size_t>(i)];
      if (!row.is_array() || row.size() != 3)
        fail(std::string("'") + key + "' rows hold 3 numbers");
      for (int j = 0; j < 3; ++j) m(i, j) = number(row[static_cast<std::size_t>(j)], key);
    }
    return m;
  }
  [[nodiscard]] bool flag(const nlohmann::json& object, const char* key) const {
    const nlohmann::json& value = at(object, key);
    if (!value.is_boolean()) fail(std::string("'") + key + "' must be true or false");
    return value.get<bool>();
  }
  [[nodiscard]] std::string text(const nlohmann::json& object, const char* key) const {
    const nlohmann::json& value = at(object, key);
    if (!value.is_string()) fail(std::string("'") + key + "' must be a string");
    return value.get<std::string>();
  }
  [[noreturn]] void fail(const std::string& message) const {
    throw InputError(source_, 0, 0, "device profile: " + message);
  }
  [[nodiscard]] const nlohmann::json& root() const { return json_; }

 private:
  const nlohmann::json& json_;
  std::string source_;
};

CalibrationEstimated read_estimated(const ProfileReader& r) {
  const nlohmann::json& e = r.at(r.root(), "estimated");
  CalibrationEstimated out;
  out.gyro_bias = r.flag(e, "gyro_bias");
  out.accel_bias = r.flag(e, "accel_bias");
  out.accel_scale = r.flag(e, "accel_scale");
  out.mag_hard_iron = r.flag(e, "mag_hard_iron");
  out.mag_soft_iron = r.flag(e, "mag_soft_iron");
  out.noise = r.flag(e, "noise");
  return out;
}

// The report is informative; a profile without one (hand-written) is still valid.
CalibrationReport read_report(const nlohmann::json& json) {
  CalibrationReport out;
  if (!json.contains("report")) return out;
  const nlohmann::json& r = json.at("report");
  out.mag_window_begin_s = r.value("mag_window_begin_s", 0.0);
  out.mag_window_end_s = r.value("mag_window_end_s", 0.0);
  out.rest_segments = r.value("rest_segments", std::size_t{0});
  out.rest_s = r.value("rest_s", 0.0);
  out.accel_orientations = r.value("accel_orientations", std::size_t{0});
  out.accel_residual_mps2 = r.value("accel_residual_mps2", 0.0);
  if (r.contains("mag")) {
    const nlohmann::json& m = r.at("mag");
    out.mag.points = m.value("points", std::size_t{0});
    out.mag.used = m.value("used", std::size_t{0});
    out.mag.outliers = m.value("outliers", std::size_t{0});
    out.mag.residual_rms_uT = m.value("residual_rms_uT", 0.0);
    out.mag.coverage = m.value("coverage", 0.0);
    out.mag.spread = m.value("spread", 0.0);
    out.mag.field_strength_uT = m.value("field_strength_uT", 0.0);
    out.mag.raw_radius_uT = m.value("raw_radius_uT", 0.0);
    out.mag.axis_ratio = m.value("axis_ratio", 1.0);
    out.mag.hard_iron_sigma_uT = m.value("hard_iron_sigma_uT", 0.0);
    out.mag.soft_iron_sigma = m.value("soft_iron_sigma", 0.0);
    out.mag.dilution = m.value("dilution", 0.0);
  }
  out.notes = r.value("notes", std::vector<std::string>{});
  return out;
}

}  // namespace

nlohmann::json device_profile_json(const DeviceCalibration& c) {
  nlohmann::json json = {{"divenav_device_profile", kProfileVersion},
                         {"device", c.device},
                         {"source", c.source},
                         {"gyro_bias_radps", vector_json(c.gyro_bias_radps)},
                         {"accel_bias_mps2", vector_json(c.accel_bias_mps2)},
                         {"accel_scale", vector_json(c.accel_scale)},
                         {"mag_hard_iron_uT", vector_json(c.mag_hard_iron_uT)},
                         {"mag_soft_iron", matrix_json(c.mag_soft_iron)},
                         {"estimated", estimated_json(c.estimated)},
                         {"report", report_json(c.report)}};
  if (c.noise) json["noise"] = noise_to_json(*c.noise);
  return json;
}

DeviceCalibration device_profile_from_json(const nlohmann::json& json, const std::string& source) {
  const ProfileReader r(json, source);
  if (!json.is_object()) r.fail("expected a JSON object");
  const nlohmann::json& version = r.at(json, "divenav_device_profile");
  if (version != kProfileVersion) {
    r.fail("unsupported version " + version.dump() + " (this program reads version 1)");
  }
  DeviceCalibration c;
  c.device = r.text(json, "device");
  c.source = r.text(json, "source");
  c.gyro_bias_radps = r.vector(json, "gyro_bias_radps");
  c.accel_bias_mps2 = r.vector(json, "accel_bias_mps2");
  c.accel_scale = r.vector(json, "accel_scale");
  if ((c.accel_scale.array() <= 0.0).any()) r.fail("'accel_scale' must be positive");
  c.mag_hard_iron_uT = r.vector(json, "mag_hard_iron_uT");
  c.mag_soft_iron = r.matrix(json, "mag_soft_iron");
  if (!c.mag_soft_iron.isApprox(c.mag_soft_iron.transpose(), 1e-9) ||
      !(c.mag_soft_iron.determinant() > 0.0)) {
    r.fail("'mag_soft_iron' must be symmetric with a positive determinant");
  }
  c.estimated = read_estimated(r);
  c.report = read_report(json);
  if (json.contains("noise")) {
    try {
      c.noise = noise_from_json(json.at("noise"));
    } catch (const nlohmann::json::exception& error) {
      r.fail(std::string("'noise': ") + error.what());
    }
  }
  return c;
}

void save_device_profile(const std::filesystem::path& path, const DeviceCalibration& calibration) {
  write_file_text(path, device_profile_json(calibration).dump(2) + "\n");
}

DeviceCalibration load_device_profile(const std::filesystem::path& path) {
  const std::string text = read_file_text(path);
  const nlohmann::json json = parse_json_text(text, path.string(), "device profile");
  return device_profile_from_json(json, path.string());
}

}  // namespace divenav
