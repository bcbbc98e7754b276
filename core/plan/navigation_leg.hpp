#pragma once
// One compass leg of a navigation dive, corrected for a known current the way divers are taught
// (the ferry angle): steer into the current so that its cross-track part is cancelled,
// sin θ = c⊥ / v, and the ground speed is v cos θ + c∥. Headings are degrees clockwise from
// north (the compass convention); positions are east/north metres from the route's origin.
#include <Eigen/Core>

namespace divenav {

struct WaterCurrent {
  double speed_mps = 0.0;
  double towards_deg = 0.0;  // the direction the water flows to (not from)

  [[nodiscard]] Eigen::Vector2d velocity_en_mps() const;
};

struct NavLeg {
  double course_deg = 0.0;  // the ground track wanted
  double distance_m = 0.0;  // along the ground
  double depth_m = 0.0;
};

struct LegSolution {
  double course_deg = 0.0;
  double distance_m = 0.0;
  double depth_m = 0.0;
  double ferry_angle_deg = 0.0;  // steer = course − ferry angle
  double steer_deg = 0.0;        // the heading to hold on the compass, 0..360
  double reciprocal_deg = 0.0;   // steer ± 180: the bezel reciprocal
  // The heading that swims this leg back to its start in the same current (the reciprocal
  // corrected for the current; equals reciprocal_deg when there is no current).
  double return_steer_deg = 0.0;
  double ground_mps = 0.0;
  double time_s = 0.0;
  double kicks = 0.0;  // swim speed × time / stride: the water distance in kicks
  Eigen::Vector2d start_en_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d end_en_m = Eigen::Vector2d::Zero();
};

// Throws PlanValueError (pointer `where`) when the current's cross-track part is at least the
// swim speed or the ground speed is not positive: the course cannot be held.
[[nodiscard]] LegSolution solve_leg(const NavLeg& leg, double swim_mps, const WaterCurrent& current,
                                    double stride_m, const Eigen::Vector2d& start_en_m,
                                    const char* where = "");

// Unit vector (east, north) of a compass heading.
[[nodiscard]] Eigen::Vector2d heading_vector(double heading_deg);
// A heading wrapped into [0, 360).
[[nodiscard]] double wrap_heading_deg(double heading_deg);

}  // namespace divenav
