#include "plan/plan_rehearsal.hpp"

#include <algorithm>
#include <stdexcept>

#include "math/rotation.hpp"
#include "sim/diver_motion.hpp"

namespace divenav {
namespace {

constexpr double kSurfaceStart_s = 90.0;  // 20 s still, 60 s figure-eight, 10 s floating

DiveSegment segment(double duration_s, MotionMode mode, double heading_deg, double depth_m,
                    double cadence_hz = 0.0) {
  DiveSegment s;
  s.duration_s = duration_s;
  s.mode = mode;
  s.heading_deg = heading_deg;
  s.depth_m = depth_m;
  s.cadence_hz = cadence_hz;
  return s;
}

// The dive script: surface calibration, a descent in place, each leg kicked on its steer
// heading for its planned time, a hovering ascent with a stop at 5 m. Returns the turn times.
std::vector<double> script_route(const PlanOutcome& o, double swim_mps,
                                 std::vector<DiveSegment>& script) {
  const double first_heading = o.legs.front().steer_deg;
  script.push_back(segment(20.0, MotionMode::rest, first_heading, 0.0));
  script.back().still = true;
  script.push_back(segment(60.0, MotionMode::unknown, first_heading, 0.0));
  script.back().figure_eight = true;
  script.push_back(segment(10.0, MotionMode::rest, first_heading, 0.0));
  const double first_depth = o.legs.front().depth_m;
  const double descent_s = first_depth / 0.25 + 20.0;
  script.push_back(segment(descent_s, MotionMode::rest, first_heading, first_depth));
  std::vector<double> turn_s;
  double t = kSurfaceStart_s + descent_s;
  for (const auto& leg : o.legs) {
    script.push_back(
        segment(leg.time_s, MotionMode::kick, leg.steer_deg, leg.depth_m, swim_mps / o.stride_m));
    t += leg.time_s;
    turn_s.push_back(t);
  }
  const double last_heading = o.legs.back().steer_deg;
  script.push_back(
      segment(o.legs.back().depth_m / 0.15 + 20.0, MotionMode::rest, last_heading, 5.0));
  script.push_back(segment(60.0, MotionMode::rest, last_heading, 5.0));
  script.push_back(segment(60.0, MotionMode::rest, last_heading, 0.0));
  script.push_back(segment(30.0, MotionMode::rest, last_heading, 0.0));
  return turn_s;
}

Scenario planned_scenario(const DivePlan& plan, const PlanOutcome& o, std::uint64_t seed,
                          std::vector<double>& turn_s, double& bottom_start_s) {
  Scenario scenario;
  scenario.platform = "diver";
  scenario.path.step_s = 0.0025;
  const Eigen::Vector2d current = plan.route->current.velocity_en_mps();
  scenario.current_enu_mps = {current.x(), current.y(), 0.0};
  std::vector<DiveSegment> script;
  turn_s = script_route(o, plan.route->swim_mps, script);
  bottom_start_s = turn_s.front() - o.legs.front().time_s;
  DiverBody body;
  body.stride_m = o.stride_m;
  scenario.stride_m = o.stride_m;
  DiverMotion diver(scenario.path, body, scenario.current_enu_mps, seed ^ 0x5eedULL);
  diver.set_heading_deg(o.legs.front().steer_deg);
  scenario.path.push(Eigen::Vector3d::Zero(),
                     attitude_from_heading_pitch_roll(o.legs.front().steer_deg, 0, 0),
                     MotionMode::rest, 0, 0.0);
  for (const auto& s : script) diver.run(s);
  scenario.fix_times_s = {0.0, scenario.path.duration_s()};
  return scenario;
}

template <typename Times>
std::size_t nearest_index(const Times& t_s, double t) {
  const auto it = std::lower_bound(t_s.begin(), t_s.end(), t);
  if (it == t_s.end()) return t_s.size() - 1;
  return static_cast<std::size_t>(it - t_s.begin());
}

}  // namespace

Rehearsal rehearse_plan(const DivePlan& plan, const PlanOutcome& o,
                        const RehearsalSettings& settings) {
  if (!plan.route || o.legs.empty()) throw std::invalid_argument("rehearsal needs a route");
  SimulationSettings sim;
  sim.scenario.seed = settings.seed;
  sim.grade = settings.grade;
  sim.rate_hz = settings.rate_hz;
  sim.water = plan.deco.water.density_kg_l > 1.01 ? Water::sea : Water::fresh;
  sim.surface_pressure_hpa = plan.deco.water.surface_pressure_bar * 1000.0;
  if (plan.route->origin) {
    sim.site_lat_deg = plan.route->origin->lat_deg;
    sim.site_lon_deg = plan.route->origin->lon_deg;
  }
  std::vector<double> turn_s;
  double bottom_start_s = 0.0;
  Rehearsal r{
      simulate_scenario(sim, planned_scenario(plan, o, settings.seed, turn_s, bottom_start_s)),
      {},
      {}};
  ProcessSettings process;
  process.water = sim.water;
  process.dead_reckoning.stride_m = o.stride_m;
  process.dead_reckoning.stride_sigma_m =
      std::max(0.02 * o.stride_m, o.uncertainty.stride_relative * o.stride_m);
  process.stride_given = true;
  r.reconstruction = process_log(r.simulation.log, process);
  std::vector<double> truth_t;
  for (const auto& s : r.simulation.truth.states) truth_t.push_back(s.t_s);
  const Track& track = r.reconstruction.track;
  const auto true_at = [&](double t) -> Eigen::Vector2d {
    return r.simulation.truth.states[nearest_index(truth_t, t)].position_enu_m.head<2>();
  };
  const auto reconstructed_at = [&](double t) -> Eigen::Vector2d {
    return track.position_enu_m[nearest_index(track.t_s, t)].head<2>();
  };
  // The route starts where the first leg starts: the drift at the surface and on the descent is
  // not part of the plan, so both tracks are compared from that point on.
  const Eigen::Vector2d true_start = true_at(bottom_start_s);
  const Eigen::Vector2d reconstructed_start = reconstructed_at(bottom_start_s);
  for (std::size_t k = 0; k < o.legs.size(); ++k) {
    LegRehearsal leg;
    leg.end_s = turn_s[k];
    leg.planned_en_m = o.legs[k].end_en_m;
    leg.true_en_m = true_at(leg.end_s) - true_start;
    leg.reconstructed_en_m = reconstructed_at(leg.end_s) - reconstructed_start;
    leg.predicted_semi_major_m = o.ellipses[k].ellipse95.semi_major_m;
    leg.truth_inside_predicted =
        inside_ellipse_95(o.ellipses[k].covariance_m2, leg.true_en_m - leg.planned_en_m);
    r.legs.push_back(leg);
  }
  return r;
}

}  // namespace divenav
