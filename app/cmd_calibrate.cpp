// divenav calibrate LOG [--out PROFILE.json]: estimates the device's sensor errors from a log
// (gyro bias at rest, accelerometer from rest orientations, magnetometer from the surface
// figure-eight, noise from a static stretch) and saves them as a reusable device profile.
#include <fmt/format.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <optional>
#include <string>

#include "calib/device_calibration.hpp"
#include "calib/device_profile.hpp"
#include "command_registry.hpp"
#include "io/log_reader.hpp"
#include "signal/noise_report.hpp"

namespace divenav::cli {
namespace {

struct CalibrateOptions {
  std::filesystem::path log;
  std::optional<std::string> out;
  std::optional<std::string> profile;
  double field_uT = 0.0;
  double from_s = -std::numeric_limits<double>::infinity();
  double to_s = std::numeric_limits<double>::infinity();
  double min_static_s = NoiseSettings{}.min_static_s;
};

void declare(CLI::App& app, CalibrateOptions& o) {
  app.add_option("LOG", o.log, "the sensor log")->required()->type_name("FILE");
  app.add_option("--out", o.out, "save the device profile here")->type_name("PROFILE.json");
  app.add_option("--profile", o.profile,
                 "fill what this log cannot give from an earlier profile of the device")
      ->type_name("OLD.json");
  app.add_option(
         "--field-uT", o.field_uT,
         "local geomagnetic intensity in microtesla (e.g. from WMM) to scale the soft iron; "
         "0 = unknown")
      ->type_name("UT");
  app.add_option("--from", o.from_s,
                 "start of the magnetometer calibration motion in seconds (default: before the "
                 "descent)")
      ->type_name("S")
      ->default_str("");
  app.add_option("--to", o.to_s, "end of the magnetometer calibration motion in seconds")
      ->type_name("S")
      ->default_str("");
  app.add_option("--min-static", o.min_static_s,
                 "shortest static stretch for the noise figures, in seconds")
      ->type_name("S");
}

std::string vector_text(const Eigen::Vector3d& v, const char* format) {
  char text[128];
  std::snprintf(text, sizeof text, format, v.x(), v.y(), v.z());
  return text;
}

void print_report(const DeviceCalibration& c) {
  const CalibrationReport& r = c.report;
  std::cout << "device: " << (c.device.empty() ? "(unnamed)" : c.device) << "\n"
            << fmt::format("rest segments: {} ({:.1f} s)\n", r.rest_segments, r.rest_s);
  if (c.estimated.gyro_bias) {
    std::cout << "gyro bias: " << vector_text(c.gyro_bias_radps, "%.6f %.6f %.6f")
              << " rad/s (1-sigma " << vector_text(r.gyro_bias_sigma_radps, "%.1e %.1e %.1e")
              << ")\n";
  }
  if (c.estimated.accel_bias) {
    std::cout << "accel bias: " << vector_text(c.accel_bias_mps2, "%.4f %.4f %.4f") << " m/s^2"
              << (c.estimated.accel_scale
                      ? ", scale " + vector_text(c.accel_scale, "%.5f %.5f %.5f")
                      : std::string())
              << " from " << r.accel_orientations << " orientations\n";
  }
  if (c.estimated.mag_hard_iron) {
    std::printf(
        "mag (window %.1f-%.1f s): hard iron %s uT (1-sigma %.2f), soft iron %s; residual %.3f uT,"
        " coverage %.0f%%, spread %.2f, dilution %.1f, field %.2f uT (raw %.2f)\n",
        r.mag_window_begin_s, r.mag_window_end_s,
        vector_text(c.mag_hard_iron_uT, "%.2f %.2f %.2f").c_str(), r.mag.hard_iron_sigma_uT,
        c.estimated.mag_soft_iron ? "estimated" : "not estimated", r.mag.residual_rms_uT,
        100.0 * r.mag.coverage, r.mag.spread, r.mag.dilution, r.mag.field_strength_uT,
        r.mag.raw_radius_uT);
  }
  if (c.noise) std::cout << format_noise_table(*c.noise);
  for (const std::string& note : r.notes) std::cout << "note: " << note << "\n";
}

int run_calibrate(const CalibrateOptions& o) {
  const SensorLog log = read_sensor_log(o.log);
  CalibrationSettings settings;
  settings.mag.field_strength_uT = o.field_uT;
  settings.mag.t_begin_s = o.from_s;
  settings.mag.t_end_s = o.to_s;
  settings.noise.min_static_s = o.min_static_s;
  DeviceCalibration calibration = calibrate_device(log, settings);
  if (const auto& profile = o.profile) {
    calibration = merge_calibrations(calibration, load_device_profile(*profile));
    std::cout << "gaps filled from " << *profile << "\n";
  }
  print_report(calibration);
  if (const auto& out = o.out) {
    save_device_profile(*out, calibration);
    std::cout << "wrote " << *out << "\n";
  }
  return 0;
}

const CommandRegistration kRegistration{
    "calibrate",
    make_command("estimate gyro/accel/mag errors and noise of a device from a log; save a device "
                 "profile",
                 declare, run_calibrate)};

}  // namespace
}  // namespace divenav::cli
