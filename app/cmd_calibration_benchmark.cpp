// divenav calibration-benchmark: the calibration and noise figures of docs/benchmarks-signal.md
// on simulated logs, against the errors the simulator drew (sensors.json's "drawn").
//  --scenario dive:   gyro bias and magnetometer hard/soft iron from the surface phase;
//  --scenario static: Allan-derived white-noise densities against the grade's configured ones.
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <vector>

#include "arguments.hpp"
#include "calib/device_calibration.hpp"
#include "command_registry.hpp"
#include "seed_range.hpp"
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

int run_calibration_benchmark(const std::vector<std::string>& words) {
  const Arguments args(
      words, {"scenario", "grade", "seeds", "duration", "max-hard-sigma", "max-soft-sigma"},
      {"verbose"});
  if (!args.positional().empty()) {
    throw std::invalid_argument("unexpected argument '" + args.positional()[0] + "'");
  }
  SimulationSettings settings;
  settings.scenario.name = args.value_or("scenario", "dive");
  settings.grade = args.value_or("grade", "mems-good");
  settings.scenario.duration_s =
      args.number_or("duration", settings.scenario.name == "dive" ? 420.0 : 0.0);
  const SeedRange seeds = parse_seed_range(args.value_or("seeds", "101-120"));
  MagCalibrationSettings mag;
  mag.max_hard_iron_sigma_uT = args.number_or("max-hard-sigma", mag.max_hard_iron_sigma_uT);
  mag.max_soft_iron_sigma = args.number_or("max-soft-sigma", mag.max_soft_iron_sigma);
  if (settings.scenario.name == "dive") {
    return dive_benchmark(settings, seeds, mag, args.flag("verbose"));
  }
  if (settings.scenario.name == "static") return static_benchmark(settings, seeds);
  throw std::invalid_argument("--scenario must be dive (calibration) or static (noise)");
}

const CommandRegistration kRegistration{
    "calibration-benchmark",
    {"score calibration (dive) or noise figures (static) on simulated logs against their truth",
     "divenav calibration-benchmark [--scenario dive|static] [--grade phone|mems-good] "
     "[--seeds FIRST-LAST] [--duration S] [--max-hard-sigma UT] [--max-soft-sigma FRACTION] "
     "[--verbose]",
     run_calibration_benchmark}};

}  // namespace
}  // namespace divenav::cli
