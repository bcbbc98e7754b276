// A realistic recreational dive (docs/simulator.md): the device still on the boat, a surface
// figure-eight for the magnetometer, descent, swim legs of kicking with glides, hovering rests
// and turns at changing depths, ascent, a safety stop at 5 m, surfacing. GPS fixes at entry and
// exit; an optional constant water current.
#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "math/rotation.hpp"
#include "sim/diver_motion.hpp"
#include "sim/scenario.hpp"

namespace divenav {
namespace {

constexpr double kDefaultDiveDuration_s = 2400.0;
constexpr double kShortestDive_s = 420.0;

struct DivePlanBuilder {
  std::mt19937_64& random;
  std::vector<DiveSegment> segments;
  double heading_deg = 0.0;
  double depth_m = 0.0;

  double uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(random);
  }
  void add(double duration_s, MotionMode mode, double cadence_hz = 0.0) {
    DiveSegment segment;
    segment.duration_s = duration_s;
    segment.mode = mode;
    segment.heading_deg = heading_deg;
    segment.depth_m = depth_m;
    segment.cadence_hz = cadence_hz;
    segments.push_back(segment);
  }
  [[nodiscard]] double total_s() const {
    double total = 0.0;
    for (const auto& segment : segments) total += segment.duration_s;
    return total;
  }
};

// Surface phase: still on the boat, then the calibration figure-eight, then floating.
void add_surface_start(DivePlanBuilder& plan) {
  plan.add(20.0, MotionMode::rest);
  plan.segments.back().still = true;
  plan.add(60.0, MotionMode::unknown);
  plan.segments.back().figure_eight = true;
  plan.add(10.0, MotionMode::rest);
}

// Swim legs until `leg_budget_s` is used: kick, then maybe a glide, sometimes a hovering rest.
void add_swim_legs(DivePlanBuilder& plan, double leg_budget_s) {
  const double start_s = plan.total_s();
  bool first = true;
  while (first || plan.total_s() - start_s < leg_budget_s - 60.0) {
    if (!first)
      plan.heading_deg = wrap_360(plan.heading_deg +
                                  (plan.uniform(0, 1) < 0.5 ? -1 : 1) * plan.uniform(40.0, 160.0));
    plan.depth_m = plan.uniform(8.0, 22.0);
    const double remaining_s = leg_budget_s - (plan.total_s() - start_s);
    const double leg_s = std::max(40.0, std::min(plan.uniform(60.0, 200.0), remaining_s));
    plan.add(leg_s, MotionMode::kick, plan.uniform(0.5, 1.2));
    if (plan.uniform(0, 1) < 0.6) plan.add(plan.uniform(6.0, 15.0), MotionMode::glide);
    if (plan.uniform(0, 1) < 0.4) plan.add(plan.uniform(20.0, 60.0), MotionMode::rest);
    first = false;
  }
}

void add_ascent(DivePlanBuilder& plan, double safety_stop_s) {
  const double deepest_m = plan.depth_m;
  plan.depth_m = 5.0;
  plan.add(std::max(30.0, (deepest_m - 5.0) / 0.15 + 25.0), MotionMode::kick, 0.5);
  plan.add(safety_stop_s, MotionMode::rest);
  plan.depth_m = 0.0;
  plan.add(60.0, MotionMode::kick, 0.5);
  plan.add(30.0, MotionMode::rest);
}

// The drag family's diver: each leg's stride differs (trim, effort) and its cadence wanders. A
// separate random stream, so that the plan itself stays the standard family's.
void vary_legs(std::vector<DiveSegment>& segments, const FieldConditions& field,
               std::uint64_t seed) {
  if (field.leg_stride_spread <= 0.0 && field.cadence_wander <= 0.0) return;
  std::mt19937_64 random(seed ^ 0x1e95ULL);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> phase(0.0, 6.283185307179586);
  for (DiveSegment& segment : segments) {
    if (segment.mode != MotionMode::kick) continue;
    segment.stride_factor = std::clamp(1.0 + field.leg_stride_spread * normal(random), 0.8, 1.2);
    segment.cadence_phase_rad = phase(random);
  }
}

// The kick-glide family's diver swims each leg as bursts of 3-6 kicks, each followed by a glide
// of 2-5 s, in the leg's time; its surface rests last longer. A separate random stream, so the
// plan (headings, depths, leg lengths) stays the standard family's.
void swim_in_bursts(std::vector<DiveSegment>& segments, const FieldConditions& field,
                    std::uint64_t seed) {
  if (!field.burst_technique) return;
  std::mt19937_64 random(seed ^ 0xb125ULL);
  const auto uniform = [&](double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(random);
  };
  std::vector<DiveSegment> out;
  for (std::size_t i = 0; i < segments.size(); ++i) {
    DiveSegment segment = segments[i];
    const bool surface_rest = segment.mode == MotionMode::rest && segment.depth_m == 0.0 &&
                              !segment.still &&
                              (i + 1 == segments.size() || (i > 0 && segments[i - 1].figure_eight));
    if (surface_rest) segment.duration_s += field.extra_surface_rest_s;
    // Swim legs only: the descent, the ascent and the surface swim keep their steady kicking.
    const bool leg = segment.mode == MotionMode::kick && segment.depth_m >= 8.0 && i > 0 &&
                     segments[i - 1].depth_m >= 8.0;
    if (!leg) {
      out.push_back(segment);
      continue;
    }
    double left_s = segment.duration_s;
    while (left_s > 0.0) {
      DiveSegment burst = segment;
      burst.duration_s = std::min(left_s, std::round(uniform(3.0, 6.0)) / segment.cadence_hz);
      out.push_back(burst);
      left_s -= burst.duration_s;
      if (left_s <= 0.0) break;
      DiveSegment glide = segment;
      glide.mode = MotionMode::glide;
      glide.cadence_hz = 0.0;
      glide.duration_s = std::min(left_s, uniform(2.0, 5.0));
      out.push_back(glide);
      left_s -= glide.duration_s;
    }
  }
  segments = std::move(out);
}

}  // namespace

Scenario make_dive_scenario(const ScenarioSettings& settings) {
  const double duration_s =
      settings.duration_s > 0.0 ? settings.duration_s : kDefaultDiveDuration_s;
  if (duration_s < kShortestDive_s) {
    throw std::invalid_argument("a dive needs at least " + std::to_string(kShortestDive_s) +
                                " s (surface calibration, descent, one leg, ascent, stop)");
  }
  std::mt19937_64 random(settings.seed);
  Scenario scenario;
  scenario.platform = "diver";
  scenario.path.step_s = settings.internal_step_s;
  scenario.current_enu_mps = {settings.current_en_mps.x(), settings.current_en_mps.y(), 0.0};

  DivePlanBuilder plan{random, {}, 0.0, 0.0};
  plan.heading_deg = plan.uniform(0.0, 360.0);
  add_surface_start(plan);
  plan.depth_m = plan.uniform(12.0, 18.0);
  plan.add(plan.depth_m / 0.25 + 20.0, MotionMode::kick, 0.6);  // descent along the first heading
  const double safety_stop_s = duration_s >= 1500.0 ? 180.0 : 60.0;
  const double fixed_end_s = 160.0 + safety_stop_s + 22.0 / 0.15;
  add_swim_legs(plan, std::max(60.0, duration_s - plan.total_s() - fixed_end_s));
  add_ascent(plan, safety_stop_s);

  DiverBody body;
  body.stride_m = plan.uniform(0.7, 1.0);
  scenario.stride_m = body.stride_m;
  for (DiveSegment& segment : plan.segments) segment.cadence_hz *= settings.field.cadence_factor;
  vary_legs(plan.segments, settings.field, settings.seed);
  swim_in_bursts(plan.segments, settings.field, settings.seed);
  DiverMotion diver(scenario.path, body, scenario.current_enu_mps, settings.seed ^ 0x5eedULL,
                    settings.field, plan.total_s());
  diver.set_heading_deg(plan.heading_deg);
  diver.start(plan.segments.front());
  for (const DiveSegment& segment : plan.segments) diver.run(segment);
  scenario.fix_times_s = {0.0, scenario.path.duration_s()};
  return scenario;
}

}  // namespace divenav
