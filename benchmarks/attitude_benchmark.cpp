// Speed of each orientation method: nanoseconds per log row for the whole estimate_attitude
// call (setup, magnetometer-lag measurement, filtering; for the smoother also the forward runs
// and the backward pass), on one core. The log is synthetic and deterministic: 100 Hz, 20 s rest,
// 30 min of brisk 3-D motion, 20 s rest, all sensors every row. Figures go to
// docs/benchmarks-attitude.md.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

#include "attitude/attitude_estimation.hpp"
#include "math/rotation.hpp"

namespace {

using divenav::AttitudeMethod;

Eigen::Quaterniond motion(double t) {
  const double e = (t < 20.0 || t > 1820.0) ? 0.0 : 1.0 - std::exp(-(t - 20.0) / 2.0);
  return divenav::attitude_from_heading_pitch_roll(
      40.0 + e * (8.0 * t + 50.0 * std::sin(0.3 * t)),
      e * (30.0 * std::sin(0.5 * t) + 10.0 * std::sin(2.1 * t)),
      e * 25.0 * std::sin(0.7 * t + 1.0));
}

const divenav::SensorLog& benchmark_log() {
  static const divenav::SensorLog log = [] {
    divenav::SensorLog out;
    std::mt19937 random(3);
    std::normal_distribution<double> normal(0.0, 1.0);
    const auto noise = [&](double sigma) -> Eigen::Vector3d {
      const double x = normal(random), y = normal(random), z = normal(random);
      return Eigen::Vector3d(x, y, z) * sigma;
    };
    const Eigen::Vector3d field(0.0, 20.0, -44.0);
    for (int i = 0; i < 184000; ++i) {
      const double t = i * 0.01;
      const Eigen::Quaterniond q = motion(t);
      const Eigen::Vector3d rate =
          divenav::log_rotation(motion(t - 1e-3).conjugate() * motion(t + 1e-3)) / 2e-3;
      out.t_s.push_back(t);
      out.gyro_radps.push_back(rate + Eigen::Vector3d(0.003, -0.002, 0.001) + noise(0.002));
      out.accel_mps2.push_back(q.conjugate() * Eigen::Vector3d(0, 0, 9.81) + noise(0.03));
      out.mag_uT.push_back(q.conjugate() * field + noise(0.4));
    }
    return out;
  }();
  return log;
}

void BM_Attitude(benchmark::State& state, AttitudeMethod method) {
  const divenav::SensorLog& log = benchmark_log();
  for (auto _ : state) {
    const divenav::AttitudeEstimate estimate = divenav::estimate_attitude(log, method);
    benchmark::DoNotOptimize(estimate.device_to_enu.data());
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * log.size()));
  state.counters["time_per_row"] =
      benchmark::Counter(static_cast<double>(state.iterations() * log.size()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.SetLabel(std::to_string(log.size()) + " rows");
}

BENCHMARK_CAPTURE(BM_Attitude, strapdown, AttitudeMethod::strapdown)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Attitude, complementary, AttitudeMethod::complementary)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Attitude, linear_kf, AttitudeMethod::linear_kf)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Attitude, ekf, AttitudeMethod::ekf)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Attitude, smoother, AttitudeMethod::smoother)->Unit(benchmark::kMillisecond);

}  // namespace
