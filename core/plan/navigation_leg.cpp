#include "plan/navigation_leg.hpp"

#include <cmath>
#include <sstream>
#include <string>

#include "math/rotation.hpp"
#include "plan/plan_error.hpp"

namespace divenav {
namespace {

struct Ferry {
  double angle_rad = 0.0;
  double ground_mps = 0.0;
};

Ferry ferry(double course_deg, double swim_mps, const WaterCurrent& current,
            const std::string& where) {
  const Eigen::Vector2d along = heading_vector(course_deg);
  const Eigen::Vector2d right = heading_vector(course_deg + 90.0);
  const Eigen::Vector2d c = current.velocity_en_mps();
  const double cross = c.dot(right);
  if (!(std::abs(cross) < swim_mps)) {
    std::ostringstream message;
    message << "the current's cross-track part (" << std::abs(cross)
            << " m/s) is not below the swim speed (" << swim_mps << " m/s): course " << course_deg
            << "° cannot be held";
    throw PlanValueError(where, message.str());
  }
  Ferry f;
  f.angle_rad = std::asin(cross / swim_mps);
  f.ground_mps = swim_mps * std::cos(f.angle_rad) + c.dot(along);
  if (!(f.ground_mps > 1e-6)) {
    std::ostringstream message;
    message << "against this current the ground speed on course " << course_deg
            << "° is not positive (" << f.ground_mps << " m/s)";
    throw PlanValueError(where, message.str());
  }
  return f;
}

}  // namespace

Eigen::Vector2d WaterCurrent::velocity_en_mps() const {
  return speed_mps * heading_vector(towards_deg);
}

Eigen::Vector2d heading_vector(double heading_deg) {
  const double h = deg_to_rad(heading_deg);
  return {std::sin(h), std::cos(h)};
}

double wrap_heading_deg(double heading_deg) {
  const double wrapped = std::fmod(heading_deg, 360.0);
  return wrapped < 0.0 ? wrapped + 360.0 : wrapped;
}

LegSolution solve_leg(const NavLeg& leg, double swim_mps, const WaterCurrent& current,
                      double stride_m, const Eigen::Vector2d& start_en_m, const char* where) {
  if (!(swim_mps > 0.0)) throw PlanValueError("/route/swim_mps", "the swim speed must be > 0");
  if (!(stride_m > 0.0)) throw PlanValueError("/route/stride_m", "the stride must be > 0");
  if (!(leg.distance_m > 0.0))
    throw PlanValueError(std::string(where) + "/distance_m", "a leg's distance must be > 0 m");
  const Ferry out = ferry(leg.course_deg, swim_mps, current, std::string(where) + "/course_deg");
  LegSolution s;
  s.course_deg = wrap_heading_deg(leg.course_deg);
  s.distance_m = leg.distance_m;
  s.depth_m = leg.depth_m;
  s.ferry_angle_deg = rad_to_deg(out.angle_rad);
  s.steer_deg = wrap_heading_deg(leg.course_deg - s.ferry_angle_deg);
  s.reciprocal_deg = wrap_heading_deg(s.steer_deg + 180.0);
  s.ground_mps = out.ground_mps;
  s.time_s = leg.distance_m / out.ground_mps;
  s.kicks = swim_mps * s.time_s / stride_m;
  s.start_en_m = start_en_m;
  s.end_en_m = start_en_m + leg.distance_m * heading_vector(leg.course_deg);
  // The way back may be impossible against the current even when the way out is not: then the
  // plain reciprocal is the best the diver can do, and the slate says so by equal headings.
  try {
    const Ferry back = ferry(leg.course_deg + 180.0, swim_mps, current, "");
    s.return_steer_deg = wrap_heading_deg(leg.course_deg + 180.0 - rad_to_deg(back.angle_rad));
  } catch (const PlanValueError&) {
    s.return_steer_deg = s.reciprocal_deg;
  }
  return s;
}

}  // namespace divenav
