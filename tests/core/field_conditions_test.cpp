// The simulator's model families (issue 15): each field condition does what it says.
#include "sim/field_conditions.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "math/rotation.hpp"
#include "sim/simulator.hpp"

namespace divenav {
namespace {

Simulation run_family(const std::string& family_name, std::uint64_t seed,
                      const std::string& grade = "ideal", double duration_s = 900.0,
                      double rate_hz = 20.0) {
  SimulationSettings settings;
  settings.scenario.seed = seed;
  settings.scenario.duration_s = duration_s;
  apply_model_family(settings.scenario, family_name);
  settings.grade = grade;
  settings.rate_hz = rate_hz;
  return simulate(settings);
}

TEST(FieldConditions, FamiliesDrawTheIssuesRanges) {
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    const FieldConditions c = draw_model_family("field", seed, 2400.0).conditions;
    EXPECT_LE(std::abs(c.mount_ypr_deg.x()), 30.0);
    EXPECT_GE(std::abs(c.mount_ypr_deg.x()), 10.0);
    EXPECT_LE(std::abs(c.mount_ypr_deg.y()), 10.0);
    EXPECT_LE(std::abs(c.mount_ypr_deg.z()), 10.0);
    EXPECT_GE(std::abs(c.stride_change_fraction), 0.06);
    EXPECT_LE(std::abs(c.stride_change_fraction), 0.15);
    ASSERT_EQ(c.anomalies.size(), 1u);
    EXPECT_GE(c.anomalies[0].duration_s, 60.0);
    EXPECT_LE(c.anomalies[0].duration_s, 150.0);
    EXPECT_GE(c.anomalies[0].peak_field_enu_uT.norm(), 8.0);
    EXPECT_LE(c.anomalies[0].peak_field_enu_uT.norm(), 25.0);
    for (const SampleDropout& d : c.dropouts) {
      EXPECT_GE(d.duration_s, 0.3);
      EXPECT_LE(d.duration_s, 2.0);
    }
  }
  EXPECT_EQ(draw_model_family("standard", 1, 0).conditions.mount_ypr_deg, Eigen::Vector3d::Zero());
  EXPECT_THROW((void)draw_model_family("wreck", 1, 0), std::invalid_argument);
}

TEST(FieldConditions, AskewDeviceLooksAwayFromTheSwimDirection) {
  const Simulation sim = run_family("askew", 4);
  const double mount_yaw = sim.settings.scenario.field.mount_ypr_deg.x();
  double sum = 0.0;
  std::size_t n = 0;
  for (const TruthState& s : sim.truth.states) {
    if (s.mode != MotionMode::kick || s.water_speed_mps < 0.3 ||
        std::abs(s.velocity_enu_mps.z()) > 0.02)
      continue;
    const double travel = rad_to_deg(std::atan2(s.velocity_enu_mps.x(), s.velocity_enu_mps.y()));
    sum += wrap_180(heading_deg(s.device_to_enu) - travel);
    ++n;
  }
  ASSERT_GT(n, 500u);
  // The kick's yaw and surge oscillations average out over a leg.
  EXPECT_NEAR(sum / static_cast<double>(n), mount_yaw, 1.0);
}

TEST(FieldConditions, DropoutsLeaveGapsInTheLog) {
  const Simulation sim = run_family("gaps", 2);
  const auto& dropouts = sim.settings.scenario.field.dropouts;
  ASSERT_GE(dropouts.size(), 2u);
  std::size_t gaps = 0;
  for (std::size_t i = 1; i < sim.log.size(); ++i) {
    const double step = sim.log.t_s[i] - sim.log.t_s[i - 1];
    if (step > 0.2) {
      ++gaps;
      EXPECT_TRUE(sim.settings.scenario.field.removes(sim.log.t_s[i - 1] + 0.5 * step));
    }
  }
  // Two dropouts can overlap into one gap.
  EXPECT_GE(gaps, 1u);
  EXPECT_LE(gaps, dropouts.size());
}

TEST(FieldConditions, AnAnomalyAddsItsFieldToTheEarths) {
  const Simulation sim = run_family("anomaly", 3);
  const MagneticAnomaly& anomaly = sim.settings.scenario.field.anomalies.at(0);
  const Eigen::Vector3d earth = field_enu_uT(sim.settings.field);
  for (std::size_t i = 0; i < sim.log.size(); i += 50) {
    const double t = sim.log.t_s[i];
    const Eigen::Vector3d expected = earth + anomaly.field_enu_uT(t);
    EXPECT_NEAR(sim.log.mag_uT[i].norm(), expected.norm(), 1e-6) << "t = " << t;
  }
  const double middle = anomaly.start_s + 0.5 * anomaly.duration_s;
  EXPECT_NEAR((anomaly.field_enu_uT(middle) - anomaly.peak_field_enu_uT).norm(), 0.0, 1e-12);
}

// Glides under quadratic drag coast: after 8 s a glide keeps more of its speed than the
// standard model's exponential decay (τ = 4 s keeps e⁻² = 14 %).
TEST(FieldConditions, DragGlidesCoastLongerThanTheStandardModel) {
  const auto kept_after_8s = [](const Simulation& sim) {
    double worst = 1.0;
    for (std::size_t i = 1; i < sim.truth.states.size(); ++i) {
      const TruthState& s = sim.truth.states[i];
      if (!(s.mode == MotionMode::glide && sim.truth.states[i - 1].mode == MotionMode::kick))
        continue;
      const double start_speed = s.water_speed_mps;
      for (std::size_t j = i;
           j < sim.truth.states.size() && sim.truth.states[j].mode == MotionMode::glide; ++j) {
        if (sim.truth.states[j].t_s - s.t_s >= 8.0) {
          worst = std::min(worst, sim.truth.states[j].water_speed_mps / start_speed);
          break;
        }
      }
    }
    return worst;
  };
  const double standard = kept_after_8s(run_family("standard", 5, "ideal", 2400.0));
  const double drag = kept_after_8s(run_family("drag", 5, "ideal", 2400.0));
  EXPECT_LT(standard, 0.2);
  EXPECT_GT(drag, 0.25);
}

}  // namespace
}  // namespace divenav
