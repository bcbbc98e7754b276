// Golden replay: fixed logs (the simulator's and the synthetic gait's, both deterministic in
// their seeds) through `process_log` for each platform, compared row by row with a committed
// track.csv (every kEveryRow-th row, tests/data/golden/). A change of the pipeline's results
// shows here; a deliberate one regenerates the references with
//   DIVENAV_WRITE_GOLDEN=1 ./build/tests/divenav_tests --gtest_filter='GoldenReplay*'
// and says why in its commit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "io/file_text.hpp"
#include "pipeline/process.hpp"
#include "sim/simulator.hpp"
#include "support/simulation_settings.hpp"
#include "support/synthetic_gait.hpp"
#include "track/track_io.hpp"

namespace divenav {
namespace {

constexpr std::size_t kEveryRow = 50;

std::filesystem::path golden_path(const std::string& name) {
  return std::filesystem::path(DIVENAV_TEST_DATA) / "golden" / (name + "_track.csv");
}

Track every_nth_row(const Track& track) {
  Track out;
  out.origin = track.origin;
  for (std::size_t i = 0; i < track.size(); i += kEveryRow) {
    out.t_s.push_back(track.t_s[i]);
    out.position_enu_m.push_back(track.position_enu_m[i]);
    out.depth_m.push_back(track.depth_m[i]);
    out.device_to_enu.push_back(track.device_to_enu[i]);
    out.heading_deg.push_back(track.heading_deg[i]);
    out.heading_sigma_deg.push_back(track.heading_sigma_deg[i]);
    out.mode.push_back(track.mode[i]);
    out.cov_en_m2.push_back(track.cov_en_m2[i]);
    out.speed_mps.push_back(track.speed_mps[i]);
    out.temp_c.push_back(track.temp_c[i]);
  }
  return out;
}

bool same_number(double a, double b, double tolerance) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  return std::fabs(a - b) <= tolerance;
}

// Tolerances: two steps of track.csv's rounding (a value on a rounding boundary may flip by one
// step after a reordered sum), far below any change of method: 2 mm, 0.002°, 2e-5 of a
// covariance, 0.2 mm/s.
bool same_row(const Track& reference, const Track& now, std::size_t i) {
  const double sigma_scale = 1.0 + std::fabs(reference.heading_sigma_deg[i]);
  return same_number(reference.t_s[i], now.t_s[i], 1e-6) &&
         (reference.position_enu_m[i] - now.position_enu_m[i]).norm() < 2e-3 &&
         same_number(reference.depth_m[i], now.depth_m[i], 2e-3) &&
         reference.device_to_enu[i].angularDistance(now.device_to_enu[i]) < 2e-5 &&
         same_number(std::remainder(reference.heading_deg[i] - now.heading_deg[i], 360.0), 0.0,
                     2e-3) &&
         same_number(reference.heading_sigma_deg[i], now.heading_sigma_deg[i],
                     2e-3 * sigma_scale) &&
         reference.mode[i] == now.mode[i] &&
         (reference.cov_en_m2[i] - now.cov_en_m2[i]).norm() <=
             2e-5 * (1e-3 + reference.cov_en_m2[i].norm()) &&
         same_number(reference.speed_mps[i], now.speed_mps[i], 2e-4);
}

void expect_same_track(const Track& reference, const Track& now) {
  ASSERT_EQ(reference.size(), now.size());
  ASSERT_EQ(reference.origin.has_value(), now.origin.has_value());
  int reported = 0;
  for (std::size_t i = 0; i < now.size() && reported < 5; ++i) {
    const bool same = same_row(reference, now, i);
    if (!same) {
      ++reported;
      ADD_FAILURE() << "row " << i * kEveryRow << " (t " << now.t_s[i] << " s) differs:\n"
                    << "east/north/up now " << now.position_enu_m[i].transpose() << " reference "
                    << reference.position_enu_m[i].transpose() << "; heading now "
                    << now.heading_deg[i] << " reference " << reference.heading_deg[i]
                    << "; sigma now " << now.heading_sigma_deg[i] << " reference "
                    << reference.heading_sigma_deg[i] << "; mode now " << to_string(now.mode[i])
                    << " reference " << to_string(reference.mode[i]) << "; cov_ee now "
                    << now.cov_en_m2[i](0, 0) << " reference " << reference.cov_en_m2[i](0, 0);
    }
  }
}

void replay(const std::string& name, const SensorLog& log, const ProcessSettings& settings) {
  const ProcessResult result = process_log(log, settings);
  const Track now = every_nth_row(result.track);
  const std::filesystem::path path = golden_path(name);
  if (std::getenv("DIVENAV_WRITE_GOLDEN")) {
    std::filesystem::create_directories(path.parent_path());
    write_track_csv(path, now);
    GTEST_SKIP() << "reference written to " << path;
  }
  ASSERT_TRUE(std::filesystem::exists(path)) << path << " missing (see this file's header)";
  // Through the CSV both ways, so the comparison sees what track.csv would hold.
  const Track written = parse_track_csv(format_track_csv(now), "now");
  expect_same_track(read_track_csv(path), written);
}

SensorLog simulated_log(const std::string& scenario, const std::string& grade, double duration_s,
                        double rate_hz, std::uint64_t seed) {
  return simulate(test::simulation_settings(scenario, grade, duration_s, rate_hz, seed)).log;
}

TEST(GoldenReplay, DiverDiveWithFixes) {
  const SensorLog log = simulated_log("dive", "phone", 600.0, 25.0, 7);
  ProcessSettings settings;
  settings.declination_deg = SimulationSettings{}.field.declination_deg;
  replay("diver_dive", log, settings);
}

TEST(GoldenReplay, VehicleBoardRide) {
  const SensorLog log = simulated_log("corridor", "mems-good", 0.0, 100.0, 3);
  ProcessSettings settings;
  settings.platform = Platform::vehicle;
  replay("vehicle_corridor", log, settings);
}

TEST(GoldenReplay, FootWalk) {
  test::GaitSettings gait;
  gait.rate_hz = 200.0;
  gait.strides = 12;
  gait.accel_noise_density_mps2_per_sqrt_hz = 0.002;
  gait.gyro_noise_density_radps_per_sqrt_hz = 2e-4;
  gait.gyro_bias_radps = {0.002, -0.001, 0.0015};
  gait.seed = 5;
  ProcessSettings settings;
  settings.platform = Platform::foot;
  replay("foot_walk", test::make_synthetic_gait(gait).log, settings);
}

}  // namespace
}  // namespace divenav
