#include "sim/simulator.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "geo/earth_model.hpp"
#include "io/log_reader.hpp"
#include "io/log_writer.hpp"
#include "math/rotation.hpp"
#include "sim/scenario.hpp"
#include "support/simulation_settings.hpp"

namespace divenav {
namespace {

Simulation run(const std::string& scenario, const std::string& grade, double duration_s = 0.0,
               double rate_hz = 100.0, std::uint64_t seed = 1) {
  return simulate(test::simulation_settings(scenario, grade, duration_s, rate_hz, seed));
}

TEST(Simulator, IdealStaticDeviceFeelsExactlyGravityAndEarthField) {
  const Simulation sim = run("static", "ideal", 20.0);
  const double g = normal_gravity_mps2(sim.settings.site_lat_deg);
  EXPECT_NEAR(g, 9.8127, 1e-3);  // WGS84 normal gravity at 52.6° N
  const Eigen::Vector3d field = field_enu_uT(sim.settings.field);
  for (std::size_t i = 0; i < sim.log.size(); i += 97) {
    EXPECT_NEAR(sim.log.accel_mps2[i].z(), g, 1e-9);
    EXPECT_NEAR(sim.log.accel_mps2[i].head<2>().norm(), 0.0, 1e-9);
    EXPECT_NEAR(sim.log.gyro_radps[i].norm(), 0.0, 1e-12);
    EXPECT_NEAR(sim.log.mag_uT[i].norm(), field.norm(), 1e-6);
  }
}

TEST(Simulator, IdealCircleMatchesTheSeedsSpecificForce) {
  // Seed §4.1: body acceleration a = (-1, 0, 0), ω = (0, 0, 1); plus gravity on the up axis.
  const Simulation sim = run("circle", "ideal");
  const double g = sim.gravity_mps2;
  for (std::size_t i = 10; i + 10 < sim.log.size(); i += 37) {
    EXPECT_NEAR(sim.log.accel_mps2[i].x(), -1.0, 1e-4);
    EXPECT_NEAR(sim.log.accel_mps2[i].y(), 0.0, 1e-4);
    EXPECT_NEAR(sim.log.accel_mps2[i].z(), g, 1e-4);
    EXPECT_NEAR(sim.log.gyro_radps[i].z(), 1.0, 1e-5);
    const TruthState& s = sim.truth.states[i];
    EXPECT_NEAR(s.position_enu_m.x(), std::cos(s.t_s), 1e-9);
    EXPECT_NEAR(s.velocity_enu_mps.y(), std::cos(s.t_s), 1e-4);
  }
}

TEST(Simulator, IsReproducibleFromTheSeed) {
  const Simulation a = run("dive", "phone", 600.0, 20.0, 7);
  const Simulation b = run("dive", "phone", 600.0, 20.0, 7);
  const Simulation c = run("dive", "phone", 600.0, 20.0, 8);
  ASSERT_EQ(a.log.size(), b.log.size());
  EXPECT_EQ(a.log.accel_mps2[1234], b.log.accel_mps2[1234]);
  EXPECT_EQ(a.log.fixes[1].lat_deg, b.log.fixes[1].lat_deg);
  EXPECT_NE(a.log.accel_mps2[1234], c.log.accel_mps2[1234]);
}

TEST(Simulator, DiveHasEveryPhaseTheIssueAsksFor) {
  const Simulation sim = run("dive", "mems-good", 2400.0, 20.0, 3);
  double max_depth = 0.0;
  double stop_time_at_5m = 0.0;
  int modes[4] = {0, 0, 0, 0};
  for (std::size_t i = 1; i < sim.truth.states.size(); ++i) {
    const TruthState& s = sim.truth.states[i];
    const double depth = -s.position_enu_m.z();
    max_depth = std::max(max_depth, depth);
    if (std::abs(depth - 5.0) < 0.3 && s.mode == MotionMode::rest)
      stop_time_at_5m += s.t_s - sim.truth.states[i - 1].t_s;
    ++modes[static_cast<int>(s.mode)];
  }
  EXPECT_GT(max_depth, 8.0);
  EXPECT_LT(max_depth, 30.0);
  EXPECT_GT(stop_time_at_5m, 170.0);  // the 3-minute safety stop
  for (int m = 0; m < 4; ++m) EXPECT_GT(modes[m], 100) << "mode " << m;
  EXPECT_EQ(sim.log.fixes.size(), 2u);
  EXPECT_NEAR(-sim.truth.states.back().position_enu_m.z(), 0.0, 0.2);  // surfaced
  const int kicks = sim.truth.states.back().kick_count;
  EXPECT_GT(kicks, 500);
  // Cadence 0.5–1.2 Hz: kicks per kicking second stay in that band.
  double kicking_s = 0.0;
  for (std::size_t i = 1; i < sim.truth.states.size(); ++i) {
    if (sim.truth.states[i].mode == MotionMode::kick)
      kicking_s += sim.truth.states[i].t_s - sim.truth.states[i - 1].t_s;
  }
  EXPECT_GT(kicks / kicking_s, 0.5);
  EXPECT_LT(kicks / kicking_s, 1.2);
}

TEST(Simulator, PressureFollowsDepthAtTheSlowerRate) {
  const Simulation sim = run("dive", "ideal", 600.0, 50.0, 2);
  std::size_t samples = 0;
  for (std::size_t i = 0; i < sim.log.size(); ++i) {
    if (std::isnan(sim.log.pressure_hpa[i])) continue;
    ++samples;
    const double depth = -sim.truth.states[i].position_enu_m.z();
    const double expected = 1013.25 + 1025.0 * sim.gravity_mps2 * depth / 100.0;
    EXPECT_NEAR(sim.log.pressure_hpa[i], expected, 1e-9);
  }
  EXPECT_NEAR(static_cast<double>(samples) / static_cast<double>(sim.log.size()), 0.2,
              0.01);  // 10 of 50 Hz
}

TEST(Simulator, SensorErrorsFollowTheGrade) {
  const Simulation sim = run("static", "phone", 100.0);
  const SensorGrade grade = sensor_grade("phone");
  // White noise σ per sample = density · √rate, around the drawn bias.
  double sum = 0.0;
  double sum_sq = 0.0;
  for (std::size_t i = 0; i < sim.log.size(); ++i) {
    sum += sim.log.gyro_radps[i].x();
    sum_sq += sim.log.gyro_radps[i].x() * sim.log.gyro_radps[i].x();
  }
  const double n = static_cast<double>(sim.log.size());
  const double sigma = std::sqrt(sum_sq / n - (sum / n) * (sum / n));
  EXPECT_NEAR(sigma, grade.gyro.noise_density * 10.0, 0.1 * grade.gyro.noise_density * 10.0);
  EXPECT_NEAR(sum / n, sim.errors.gyro_bias_radps.x(), 3e-4);
}

// Every family's dive, written as a log file and read back, passes the reader's checks: the
// first row of a mounted device once held a gyro reading of up to 200 rad/s (node 0 of the path
// lacked the mounting), so `divenav process` refused every simulated log of the askew and field
// families. The first row's rate must also be like the second's.
TEST(Simulator, EveryFamilysLogReadsBackAndStartsWithoutASpike) {
  for (const std::string& family : model_family_names()) {
    SimulationSettings settings = test::simulation_settings("dive", "ideal", 420.0, 20.0, 5);
    apply_model_family(settings.scenario, family);
    const Simulation sim = simulate(settings);
    ASSERT_GT(sim.log.size(), 2u);
    EXPECT_LT((sim.log.gyro_radps[0] - sim.log.gyro_radps[1]).norm(), 0.5) << family;
    EXPECT_NO_THROW((void)parse_sensor_log(format_sensor_log(sim.log), family)) << family;
  }
}

TEST(Simulator, RejectsUnknownNames) {
  EXPECT_THROW((void)run("moonwalk", "ideal"), std::invalid_argument);
  EXPECT_THROW((void)run("dive", "military"), std::invalid_argument);
  EXPECT_THROW((void)run("dive", "ideal", 100.0), std::invalid_argument);
}

}  // namespace
}  // namespace divenav
