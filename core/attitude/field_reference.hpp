#pragma once
// The reference the disturbance tests compare against, learned where the device lies still at
// the start (the first rest segment): the specific force's magnitude (gravity as this
// accelerometer reads it, scale error included), the geomagnetic field strength and its dip.
// A sample whose field strength or dip is far from these sees a magnetic disturbance (iron, a
// magnet, a motor: seed §5.1's caveat); an accelerometer sample far from gravity's magnitude
// sees the diver's own acceleration and says little about "up".
#include <Eigen/Core>
#include <optional>

#include "attitude/rest_segment.hpp"
#include "geo/earth_model.hpp"
#include "io/sensor_log.hpp"

namespace divenav {

struct FieldReference {
  Eigen::Vector3d accel_body_mps2 = Eigen::Vector3d::Zero();  // mean specific force over the rest
  Eigen::Vector3d mag_body_uT = Eigen::Vector3d::Zero();  // mean field (NaN without magnetometer)
  double gravity_mps2 = kStandardGravity_mps2;            // replaced by the rest's measured |a|
  double field_uT = 0.0;  // 0 when the log has no magnetometer
  double dip_deg = 0.0;   // positive when the field points below the horizon (northern hemisphere)
  [[nodiscard]] bool has_field() const { return field_uT > 0.0; }
  // Horizontal part of the field (µT), at least 1 µT so that noise ratios stay finite.
  [[nodiscard]] double horizontal_field_uT() const;
};

// Means over the rows [rest.begin, rest.end) with present samples. nullopt when the segment has
// no accelerometer sample.
[[nodiscard]] std::optional<FieldReference> field_reference(const SensorLog& log,
                                                            const RestRows& rest);

// The whole log's own field: the median strength and dip over the rows where the specific force
// is within `gravity_tolerance_mps2` of `gravity_mps2` (the dip is then measured against "up"
// as the accelerometer sees it). A start on a steel boat or beside the car shows up against
// it. nullopt without a magnetometer or with fewer than 100 such rows.
struct RobustField {
  double field_uT = 0.0;
  double dip_deg = 0.0;
  std::size_t rows = 0;
};
[[nodiscard]] std::optional<RobustField> robust_field(const SensorLog& log, double gravity_mps2,
                                                      double gravity_tolerance_mps2 = 0.3);

struct DisturbanceGateSettings {
  double field_tolerance = 0.15;      // relative |m| deviation beyond which the field is disturbed
  double dip_tolerance_deg = 5.0;     // dip deviation beyond which the field is disturbed
  double accel_tolerance_mps2 = 1.5;  // | |a| − g | beyond which "up" is not measured
};

// The disturbance test with its bounds worked out once: no trigonometry per sample (the filters
// run it on every magnetometer row).
class FieldTest {
 public:
  FieldTest(const FieldReference& reference, const DisturbanceGateSettings& settings);
  // True when the field's strength and its dip against the unit vector `up_body` are both within
  // tolerance of the reference; false without a reference field.
  [[nodiscard]] bool undisturbed(const Eigen::Vector3d& mag_body,
                                 const Eigen::Vector3d& up_body) const;

 private:
  bool has_field_ = false;
  double min_norm2_ = 0.0, max_norm2_ = 0.0;  // bounds on |m|²
  double min_sin_ = 0.0, max_sin_ = 0.0;      // bounds on sin(dip)
};

// Dip of `mag_body` below the plane normal to `up_body` (degrees).
[[nodiscard]] double dip_deg(const Eigen::Vector3d& mag_body, const Eigen::Vector3d& up_body);

// True when the field's strength and its dip (measured against the estimated `up_body`) are both
// within tolerance of the reference.
[[nodiscard]] bool field_undisturbed(const Eigen::Vector3d& mag_body,
                                     const Eigen::Vector3d& up_body,
                                     const FieldReference& reference,
                                     const DisturbanceGateSettings& settings);

[[nodiscard]] bool accel_near_gravity(const Eigen::Vector3d& accel_body,
                                      const FieldReference& reference,
                                      const DisturbanceGateSettings& settings);

}  // namespace divenav
