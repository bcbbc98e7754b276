// divenav calibration-benchmark: the calibration and noise figures of docs/benchmarks-signal.md
// on simulated logs, against the errors the simulator drew (sensors.json's "drawn").
//  --scenario dive:   gyro bias and magnetometer hard/soft iron from the surface phase;
//  --scenario static: Allan-derived white-noise densities against the grade's configured ones.
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <optional>
#include <vector>

#include "calib/device_calibration.hpp"
#include "command_registry.hpp"
#include "seed_range.hpp"
#include "sim/sensor_grade.hpp"
#include "sim/simulator.hpp"

namespace divenav::cli {
namespace {

struct Spread {
  std::vector<double> values;
  void add(double v) { values.push_back(v); }
  [[nodiscard]] std::string text(const char* format) const {
    if (values.empty()) return "-";
    std::vector<double> sorted = values;
    std::sort(sorted.begin(), sorted.end());
    char out[96];
    std::snprintf(out, sizeof out, format, sorted[sorted.size() / 2], sorted.back());
    return out;
  }
};

int dive_benchmark(SimulationSettings settings, const SeedRange& seeds,
                   const MagCalibrationSettings& mag, bool verbose) {
  Spread gyro, hard, soft;
  std::size_t refused = 0;
  std::size_t total = 0;
  for (std::uint64_t seed = seeds.first; seed <= seeds.last; ++seed, ++total) {
    settings.scenario.seed = seed;
    const Simulation sim = simulate(settings);
    CalibrationSettings calibration;
    calibration.mag = mag;
    calibration.mag.field_strength_uT = sim.settings.field.intensity_uT;
    calibration.measure_noise = false;
    const DeviceCalibration c = calibrate_device(sim.log, calibration);
    gyro.add((c.gyro_bias_radps - sim.errors.gyro_bias_radps).cwiseAbs().maxCoeff());
    const double hard_error = (c.mag_hard_iron_uT - sim.errors.mag_hard_iron_uT).norm();
    const double soft_error = (c.mag_soft_iron - sim.errors.mag_soft_iron).cwiseAbs().maxCoeff();
    if (c.estimated.mag_soft_iron) {
      hard.add(hard_error);
      soft.add(soft_error);
    } else {
      ++refused;
    }
    if (verbose) {
      std::printf("seed %llu: %s, hard iron error %.3f uT, soft iron error %.4f, dilution %.1f\n",
                  static_cast<unsigned long long>(seed),
                  c.estimated.mag_soft_iron ? "accepted" : "refused", hard_error, soft_error,
                  c.report.mag.dilution);
    }
  }
  std::printf(
      "| grade | seeds | mag accepted | hard iron error median / max (uT) | "
      "soft iron error median / max | gyro bias error median / max (rad/s) |\n"
      "|---|---|---|---|---|---|\n| %s | %llu-%llu | %zu of %zu | %s | %s | %s |\n",
      settings.grade.c_str(), static_cast<unsigned long long>(seeds.first),
      static_cast<unsigned long long>(seeds.last), total - refused, total,
      hard.text("%.3f / %.3f").c_str(), soft.text("%.4f / %.4f").c_str(),
      gyro.text("%.1e / %.1e").c_str());
  return 0;
}

int static_benchmark(SimulationSettings settings, const SeedRange& seeds) {
  Spread accel, gyro;
  for (std::uint64_t seed = seeds.first; seed <= seeds.last; ++seed) {
    settings.scenario.seed = seed;
    const Simulation sim = simulate(settings);
    const NoiseFigures noise = measure_noise(sim.log);
    for (int axis = 0; axis < 3; ++axis) {
      accel.add(100.0 *
                std::abs(noise.accel.white_density()[axis] / sim.grade.accel.noise_density - 1));
      gyro.add(100.0 *
               std::abs(noise.gyro.white_density()[axis] / sim.grade.gyro.noise_density - 1));
    }
  }
  std::printf(
      "| grade | seeds | accel N relative error median / max | "
      "gyro N relative error median / max |\n|---|---|---|---|\n| %s | %llu-%llu | %s | %s |\n",
      settings.grade.c_str(), static_cast<unsigned long long>(seeds.first),
      static_cast<unsigned long long>(seeds.last), accel.text("%.2f%% / %.2f%%").c_str(),
      gyro.text("%.2f%% / %.2f%%").c_str());
  return 0;
}

struct CalibrationBenchmarkOptions {
  std::string scenario = "dive";
  std::string grade = "mems-good";
  std::string seeds = "101-120";
  std::optional<double> duration_s;
  MagCalibrationSettings mag;
  bool verbose = false;
};

void declare(CLI::App& app, CalibrationBenchmarkOptions& o) {
  app.add_option("--scenario", o.scenario,
                 "dive scores the calibration, static the Allan noise figures")
      ->check(CLI::IsMember({"dive", "static"}));
  app.add_option("--grade", o.grade, "simulated sensor grade")
      ->check(CLI::IsMember(sensor_grade_names()));
  app.add_option("--seeds", o.seeds, "simulation seeds, FIRST-LAST or one seed")
      ->type_name("FIRST-LAST");
  app.add_option("--duration", o.duration_s,
                 "simulated seconds (default: 420 for dive, the scenario's own for static)")
      ->type_name("S");
  app.add_option("--max-hard-sigma", o.mag.max_hard_iron_sigma_uT,
                 "refuse a magnetometer fit whose hard-iron 1-sigma exceeds this, in microtesla")
      ->type_name("UT");
  app.add_option("--max-soft-sigma", o.mag.max_soft_iron_sigma,
                 "refuse a magnetometer fit whose soft-iron 1-sigma exceeds this fraction")
      ->type_name("FRACTION");
  app.add_flag("--verbose", o.verbose, "one line per seed");
}

int run_calibration_benchmark(const CalibrationBenchmarkOptions& o) {
  SimulationSettings settings;
  settings.scenario.name = o.scenario;
  settings.grade = o.grade;
  settings.scenario.duration_s = o.duration_s.value_or(o.scenario == "dive" ? 420.0 : 0.0);
  const SeedRange seeds = parse_seed_range(o.seeds);
  const MagCalibrationSettings& mag = o.mag;
  if (settings.scenario.name == "dive") {
    return dive_benchmark(settings, seeds, mag, o.verbose);
  }
  if (settings.scenario.name == "static") return static_benchmark(settings, seeds);
  throw std::invalid_argument("--scenario must be dive (calibration) or static (noise)");
}

const CommandRegistration kRegistration{
    "calibration-benchmark",
    make_command("score calibration (dive) or noise figures (static) on simulated logs against "
                 "their truth",
                 declare, run_calibration_benchmark)};

}  // namespace
}  // namespace divenav::cli
