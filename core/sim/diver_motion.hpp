#pragma once
// A diver's motion, integrated one fine step at a time from a script of segments: heading and
// depth approached with rate limits, speed = stride per kick × cadence while kicking, drag-limited
// glides, hovering rests, and the body oscillation of each fin kick (surge, heave, pitch, roll).
#include <Eigen/Core>
#include <random>

#include "sim/field_conditions.hpp"
#include "sim/kinematic_path.hpp"

namespace divenav {

struct DiveSegment {
  double duration_s = 0.0;
  MotionMode mode = MotionMode::rest;
  double heading_deg = 0.0;        // swim direction to turn to
  double depth_m = 0.0;            // depth to go to
  double cadence_hz = 0.0;         // fin-kick cycles per second (kick segments)
  bool figure_eight = false;       // magnetometer calibration rotation at the surface
  bool still = false;              // device motionless (on the boat, before entry)
  double stride_factor = 1.0;      // this leg's stride over the diver's (drag family)
  double cadence_phase_rad = 0.0;  // phase of the within-leg cadence wander (drag family)
};

struct DiverBody {
  double stride_m = 0.85;            // distance through the water per kick cycle
  double surge_amplitude_m = 0.035;  // along-track body oscillation per kick
  double heave_amplitude_m = 0.03;   // vertical body oscillation per kick
  double pitch_amplitude_deg = 4.0;
  double roll_amplitude_deg = 3.0;
  double yaw_amplitude_deg = 2.0;
  double glide_time_constant_s = 4.0;
  double stop_time_constant_s = 1.2;
  double kick_time_constant_s = 2.5;
  double max_turn_rate_dps = 12.0;
  double max_descent_mps = 0.3;
  double max_ascent_mps = 0.15;  // 9 m/min, the usual recreational limit
};

class DiverMotion {
 public:
  // `field`: mounting, stride change, turning current and the motion family over a dive planned
  // to last `planned_duration_s`.
  DiverMotion(KinematicPath& path, const DiverBody& body, const Eigen::Vector3d& current_enu_mps,
              std::uint64_t seed, const FieldConditions& field = {},
              double planned_duration_s = 0.0);
  // The path's first node, at rest at the start of `first` with the attitude the following
  // steps continue (mounting included): a node composed elsewhere differs from the next one by
  // the mounting rotation, which the central differences read as a gyro spike of up to 200 rad/s.
  void start(const DiveSegment& first);
  void run(const DiveSegment& segment);
  [[nodiscard]] double time_s() const { return t_s_; }
  [[nodiscard]] double depth_m() const { return depth_m_; }
  [[nodiscard]] double heading_deg() const { return heading_deg_; }
  void set_heading_deg(double heading_deg) { heading_deg_ = heading_deg; }

 private:
  void step(const DiveSegment& segment, double segment_time_s);
  [[nodiscard]] Eigen::Vector3d position_enu_m() const;
  void update_heading(const DiveSegment& segment, double dt);
  void update_speed(const DiveSegment& segment, double dt);
  void update_depth(const DiveSegment& segment, double dt);
  void update_kick(const DiveSegment& segment, double segment_time_s, double dt);
  [[nodiscard]] Eigen::Quaterniond attitude(const DiveSegment& segment,
                                            double segment_time_s) const;
  [[nodiscard]] Eigen::Vector3d body_offset_m() const;
  [[nodiscard]] double stride_now_m(const DiveSegment& segment) const;
  [[nodiscard]] double cadence_now_hz(const DiveSegment& segment, double segment_time_s) const;
  [[nodiscard]] Eigen::Vector3d current_now_enu_mps() const;
  void update_drag_speed(const DiveSegment& segment, double segment_time_s, double dt);

  KinematicPath& path_;
  DiverBody body_;
  Eigen::Vector3d current_enu_mps_;
  FieldConditions field_;
  double planned_duration_s_ = 0.0;
  Eigen::Quaterniond device_to_body_ = Eigen::Quaterniond::Identity();
  Eigen::Vector3d drift_enu_m_ = Eigen::Vector3d::Zero();  // carried by the current so far
  std::mt19937_64 random_;
  double t_s_ = 0.0;
  Eigen::Vector2d water_position_en_m_ = Eigen::Vector2d::Zero();
  double heading_deg_ = 0.0;
  double speed_mps_ = 0.0;
  double depth_m_ = 0.0;
  double depth_rate_mps_ = 0.0;
  double trim_pitch_deg_ = 0.0;
  double kick_phase_rad_ = 0.0;
  double kick_envelope_ = 0.0;
  double cadence_hz_ = 0.0;
  double still_blend_ = 1.0;  // 1 = motionless device, fades to 0 after entry
  int kicks_ = 0;
};

}  // namespace divenav
