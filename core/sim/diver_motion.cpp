#include "sim/diver_motion.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "math/rotation.hpp"

namespace divenav {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kFigureEightPeriod_s = 20.0;
constexpr double kFigureEightRamp_s = 3.0;

double approach(double value, double target, double dt, double time_constant_s) {
  return value + (target - value) * std::min(1.0, dt / time_constant_s);
}

// The device in the diver's body axes (forward +x, left +y, up +z): turned clockwise by the yaw
// (as a heading), nose up by the pitch, right side down by the roll.
Eigen::Quaterniond mounting(const Eigen::Vector3d& ypr_deg) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(-deg_to_rad(ypr_deg.x()), Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(-deg_to_rad(ypr_deg.y()), Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(deg_to_rad(ypr_deg.z()), Eigen::Vector3d::UnitX()));
}

}  // namespace

DiverMotion::DiverMotion(KinematicPath& path, const DiverBody& body,
                         const Eigen::Vector3d& current_enu_mps, std::uint64_t seed,
                         const FieldConditions& field, double planned_duration_s)
    : path_(path),
      body_(body),
      current_enu_mps_(current_enu_mps),
      field_(field),
      planned_duration_s_(planned_duration_s),
      device_to_body_(mounting(field.mount_ypr_deg)),
      random_(seed) {}

// The fraction of the planned dive elapsed: stride and current change linearly over it.
double DiverMotion::stride_now_m(const DiveSegment& segment) const {
  const double progress =
      planned_duration_s_ > 0.0 ? std::min(1.0, t_s_ / planned_duration_s_) : 0.0;
  return body_.stride_m * (1.0 + field_.stride_change_fraction * progress) * segment.stride_factor;
}

double DiverMotion::cadence_now_hz(const DiveSegment& segment, double segment_time_s) const {
  constexpr double kWanderPeriod_s = 45.0;
  return segment.cadence_hz *
         (1.0 + field_.cadence_wander * std::sin(kTwoPi * segment_time_s / kWanderPeriod_s +
                                                 segment.cadence_phase_rad));
}

Eigen::Vector3d DiverMotion::current_now_enu_mps() const {
  const double progress =
      planned_duration_s_ > 0.0 ? std::min(1.0, t_s_ / planned_duration_s_) : 0.0;
  // Headings turn clockwise: a positive turn moves the current's direction from north to east.
  const double turn = -deg_to_rad(field_.current_turn_deg * progress);
  const Eigen::Vector3d& c = current_enu_mps_;
  const Eigen::Vector3d turned(std::cos(turn) * c.x() - std::sin(turn) * c.y(),
                               std::sin(turn) * c.x() + std::cos(turn) * c.y(), c.z());
  return (1.0 + field_.current_growth_fraction * progress) * turned;
}

// Quadratic drag (the drag family): v' = thrust − c·v·|v|, thrust pulsed with each kick and set
// so that the mean speed is about stride × cadence; glides coast hyperbolically,
// v = v₀ / (1 + c v₀ t), far longer than the standard model's exponential; a resting diver also
// brakes (fins spread), a linear term.
void DiverMotion::update_drag_speed(const DiveSegment& segment, double segment_time_s, double dt) {
  constexpr double kDragPerMetre = 0.3;
  constexpr double kRestBrake_per_s = 0.8;
  double thrust = 0.0;
  double brake = 0.0;
  if (segment.mode == MotionMode::kick) {
    const double target = stride_now_m(segment) * cadence_now_hz(segment, segment_time_s);
    thrust = kDragPerMetre * target * target * (1.0 + 0.8 * std::sin(kick_phase_rad_));
  } else if (segment.mode != MotionMode::glide) {
    brake = kRestBrake_per_s * speed_mps_;
  }
  speed_mps_ =
      std::max(0.0, speed_mps_ + (thrust - kDragPerMetre * speed_mps_ * speed_mps_ - brake) * dt);
}

void DiverMotion::run(const DiveSegment& segment) {
  const auto steps = static_cast<std::size_t>(std::round(segment.duration_s / path_.step_s));
  for (std::size_t k = 0; k < steps; ++k) {
    step(segment, static_cast<double>(k) * path_.step_s);
  }
}

void DiverMotion::update_heading(const DiveSegment& segment, double dt) {
  if (segment.still) return;
  const double error_deg = wrap_180(segment.heading_deg - heading_deg_);
  const double rate_dps =
      std::clamp(0.5 * error_deg, -body_.max_turn_rate_dps, body_.max_turn_rate_dps);
  heading_deg_ += rate_dps * dt;
}

void DiverMotion::update_speed(const DiveSegment& segment, double dt) {
  if (segment.mode == MotionMode::kick) {
    speed_mps_ = approach(speed_mps_, stride_now_m(segment) * segment.cadence_hz, dt,
                          body_.kick_time_constant_s);
  } else if (segment.mode == MotionMode::glide) {
    speed_mps_ = approach(speed_mps_, 0.0, dt, body_.glide_time_constant_s);
  } else {
    speed_mps_ = approach(speed_mps_, 0.0, dt, body_.stop_time_constant_s);
  }
}

void DiverMotion::update_depth(const DiveSegment& segment, double dt) {
  const double wanted_rate =
      std::clamp((segment.depth_m - depth_m_) / 8.0, -body_.max_ascent_mps, body_.max_descent_mps);
  depth_rate_mps_ = approach(depth_rate_mps_, wanted_rate, dt, 3.0);
  depth_m_ = std::max(0.0, depth_m_ + depth_rate_mps_ * dt);
  // Nose down while descending, up while ascending, level when hovering.
  const double trim_target_deg =
      std::clamp(-rad_to_deg(std::atan2(depth_rate_mps_, std::max(speed_mps_, 0.3))), -35.0, 35.0);
  trim_pitch_deg_ = approach(trim_pitch_deg_, trim_target_deg, dt, 2.0);
}

void DiverMotion::update_kick(const DiveSegment& segment, double segment_time_s, double dt) {
  const bool kicking = segment.mode == MotionMode::kick;
  if (kicking) cadence_hz_ = cadence_now_hz(segment, segment_time_s);
  kick_envelope_ = approach(kick_envelope_, kicking ? 1.0 : 0.0, dt, 0.6);
  if (kick_envelope_ < 1e-3 && !kicking) return;
  const double before = kick_phase_rad_;
  kick_phase_rad_ += kTwoPi * cadence_hz_ * dt;
  if (kicking && std::floor(kick_phase_rad_ / kTwoPi) > std::floor(before / kTwoPi)) ++kicks_;
}

Eigen::Vector3d DiverMotion::body_offset_m() const {
  const double heading_rad = deg_to_rad(heading_deg_);
  const Eigen::Vector3d forward(std::sin(heading_rad), std::cos(heading_rad), 0.0);
  const double surge = body_.surge_amplitude_m * kick_envelope_ * std::sin(kick_phase_rad_);
  const double heave = body_.heave_amplitude_m * kick_envelope_ * std::sin(kick_phase_rad_ + 0.8);
  // Breathing lifts and lowers a hovering diver; swell moves one at the surface.
  const double awake = 1.0 - still_blend_;
  const double breathing = 0.04 * awake * std::sin(kTwoPi * 0.2 * t_s_);
  const double swell =
      depth_m_ < 1.0 ? 0.05 * awake * (1.0 - depth_m_) * std::sin(kTwoPi * 0.13 * t_s_) : 0.0;
  return surge * forward + Eigen::Vector3d(0.0, 0.0, heave + breathing + swell);
}

Eigen::Quaterniond DiverMotion::attitude(const DiveSegment& segment, double segment_time_s) const {
  const double e = kick_envelope_;
  const double awake = 1.0 - still_blend_;
  double heading = heading_deg_ + body_.yaw_amplitude_deg * e * std::sin(kick_phase_rad_);
  double pitch = trim_pitch_deg_ + body_.pitch_amplitude_deg * e * std::cos(kick_phase_rad_) +
                 1.5 * awake * std::sin(kTwoPi * 0.2 * t_s_ + 1.0);
  double roll = body_.roll_amplitude_deg * e * std::sin(kick_phase_rad_ + 1.0) +
                1.0 * awake * std::sin(kTwoPi * 0.07 * t_s_);
  if (field_.swell_tilt_deg > 0.0 && depth_m_ < 1.0) {
    // Swell rocks a diver floating at the surface (kick-glide family): pitch and roll at the
    // wave frequency, out of phase, fading within the first metre.
    const double rock = field_.swell_tilt_deg * awake * (1.0 - depth_m_);
    pitch += rock * std::sin(kTwoPi * field_.swell_hz * t_s_);
    roll += 0.8 * rock * std::sin(kTwoPi * 1.27 * field_.swell_hz * t_s_ + 0.5);
  }
  if (segment.figure_eight) {
    // The calibration rotation: yaw full turns while pitch and roll trace a figure eight.
    const double ramp = std::clamp(
        std::min(segment_time_s, segment.duration_s - segment_time_s) / kFigureEightRamp_s, 0.0,
        1.0);
    const double s = segment_time_s / kFigureEightPeriod_s;
    heading += 360.0 * s;
    pitch += ramp * 45.0 * std::sin(2.0 * kTwoPi * s);
    roll += ramp * 70.0 * std::sin(kTwoPi * s);
  }
  return attitude_from_heading_pitch_roll(heading, pitch, roll) * device_to_body_;
}

void DiverMotion::step(const DiveSegment& segment, double segment_time_s) {
  const double dt = path_.step_s;
  still_blend_ = segment.still ? 1.0 : approach(still_blend_, 0.0, dt, 2.0);
  update_heading(segment, dt);
  if (field_.motion == MotionFamily::drag) {
    update_drag_speed(segment, segment_time_s, dt);
  } else {
    update_speed(segment, dt);
  }
  update_depth(segment, dt);
  update_kick(segment, segment_time_s, dt);
  const double heading_rad = deg_to_rad(heading_deg_);
  water_position_en_m_ +=
      speed_mps_ * dt * Eigen::Vector2d(std::sin(heading_rad), std::cos(heading_rad));
  drift_enu_m_ += current_now_enu_mps() * dt;
  t_s_ += dt;
  path_.push(position_enu_m(), attitude(segment, segment_time_s), segment.mode, kicks_, speed_mps_);
}

Eigen::Vector3d DiverMotion::position_enu_m() const {
  return Eigen::Vector3d(water_position_en_m_.x(), water_position_en_m_.y(), -depth_m_) +
         drift_enu_m_ + body_offset_m();
}

void DiverMotion::start(const DiveSegment& first) {
  path_.push(position_enu_m(), attitude(first, 0.0), MotionMode::rest, kicks_, speed_mps_);
}

}  // namespace divenav
