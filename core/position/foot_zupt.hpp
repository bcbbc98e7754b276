#pragma once
// Foot-mounted pedestrian dead reckoning (`divenav process --platform foot`): strapdown
// navigation in a zero-velocity-update error-state Kalman filter (position/zupt_kalman_filter.hpp)
// with the stance phases of position/stance_detector.hpp. The sensor's white noise is measured
// on the log's first rest and the swing's extra noise on the walk's own ZUPT residuals (a first
// pass), so the per-row east/north covariance grows between ZUPTs from what this sensor on this
// foot actually does. Without a magnetometer heading is unobservable: the start heading defines
// the frame (or is given, with its σ, by the caller).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <vector>

#include "io/sensor_log.hpp"
#include "position/stance_detector.hpp"
#include "position/zupt_kalman_filter.hpp"

namespace divenav {

struct FootSettings {
  StanceSettings stance;
  // Used as given when `measure_noise` is false; otherwise the white-noise densities are
  // replaced by those measured on the first rest (the bias walks are always taken from here).
  ZuptFilterNoise noise;
  bool measure_noise = true;
  double min_rest_for_measurement_s = 1.0;            // a shorter first stance keeps the defaults
  double latitude_deg = 45.0;                         // for normal gravity
  SampleTiming timing = SampleTiming::interval_mean;  // what a reading stands for
  double initial_heading_deg = 0.0;                   // heading of the device +x axis at the start
  double initial_heading_sigma_deg = 0.0;             // 0: the start heading defines the frame
  // ZUPT 1σ per axis = hypot(floor, lever · |ω|): a foot rolling over its contact point at rate
  // ω moves the sensor, a lever arm away, at about |ω| · lever.
  double zupt_sigma_floor_mps = 0.005;
  double contact_lever_arm_m = 0.1;
  double initial_accel_bias_sigma_mps2 = 0.05;   // turn-on bias of a MEMS accelerometer, 1σ
  double initial_gyro_bias_sigma_radps = 0.002;  // used when the log starts without a long rest
  // The swing's extra acceleration noise (position/zupt_kalman_filter.hpp), world frame,
  // measured from the walk's own ZUPT residuals when `measure_swing_noise` and enough swings
  // (horizontal and vertical apart); else this prior density (m s⁻² Hz⁻½) on every axis.
  double swing_noise_density_mps2_per_sqrt_hz = 0.1;
  bool measure_swing_noise = true;
  std::size_t min_swings_for_measurement = 4;
  // Level floor: heading is not the only thing a ZUPT cannot see — an acceleration error that
  // averages out over a swing leaves no velocity error at heel strike but moves the foot, and
  // the height drifts by about a centimetre a step on real walks. On a floor every stance is at
  // the floor's height, so the middle of each stance is a height measurement (1σ
  // `floor_step_sigma_m`: floor unevenness and sole compression, independent stance to stance).
  // A change beyond `stair_rise_threshold_m` (about half a stair's 15–20 cm rise) is a new level
  // and starts a new floor instead (stairs, a kerb).
  bool level_floor = true;
  double floor_step_sigma_m = 0.01;
  double stair_rise_threshold_m = 0.08;
};

// The white noise measured on the first rest (or the defaults used, when none was long enough).
struct FootNoiseMeasurement {
  bool measured = false;
  double rest_s = 0.0;
  double accel_noise_density_mps2_per_sqrt_hz = 0.0;
  double gyro_noise_density_radps_per_sqrt_hz = 0.0;
};

struct FootTrack {
  std::vector<double> t_s;
  // Per row; rows before the first stance (no alignment yet) hold NaN.
  std::vector<Eigen::Vector3d> position_m;  // ENU, start of the first stance at the origin
  std::vector<Eigen::Vector3d> velocity_mps;
  std::vector<Eigen::Quaterniond> device_to_enu;
  std::vector<bool> stance;
  std::vector<Eigen::Matrix2d> covariance_en_m2;  // east/north position covariance
  std::size_t first_row = 0;                      // first row with an estimate
  std::size_t stance_phases = 0;
  FootNoiseMeasurement noise;
  Eigen::Vector3d final_gyro_bias_radps = Eigen::Vector3d::Zero();
  Eigen::Vector3d final_accel_bias_mps2 = Eigen::Vector3d::Zero();
  // Swing noise density used (E, N, U; m s⁻² Hz⁻½) and the swings it was measured on.
  Eigen::Vector3d swing_noise_density_mps2_per_sqrt_hz = Eigen::Vector3d::Zero();
  std::size_t swings = 0;
  bool swing_noise_measured = false;
  std::size_t floor_updates = 0;  // stances whose height was held to the floor's
  std::size_t floor_levels = 1;   // floors met (a change of level starts a new one)

  [[nodiscard]] std::size_t size() const { return t_s.size(); }
  // Sum of horizontal distances between successive rows (m).
  [[nodiscard]] double horizontal_path_length_m() const;
  // |last position − first position| in 3-D and in the horizontal (m): loop-closure error.
  [[nodiscard]] double final_displacement_m() const;
  [[nodiscard]] double final_horizontal_displacement_m() const;
};

// Throws InputError (naming the log) when the log has no gyro or accelerometer samples, time
// goes backwards, or no stance phase is found (not a foot-mounted recording).
[[nodiscard]] FootTrack reconstruct_foot_track(const SensorLog& log,
                                               const FootSettings& settings = {});

}  // namespace divenav
