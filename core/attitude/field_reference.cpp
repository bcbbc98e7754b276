#include "attitude/field_reference.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "math/rotation.hpp"

namespace divenav {
namespace {

// Mean of the present samples of [begin, end); nullopt when none.
std::optional<Eigen::Vector3d> mean_present(const std::vector<Eigen::Vector3d>& samples,
                                            const RestRows& rest) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  std::size_t count = 0;
  for (std::size_t i = rest.begin; i < rest.end && i < samples.size(); ++i) {
    if (samples[i].hasNaN()) continue;
    sum += samples[i];
    ++count;
  }
  if (count == 0) return std::nullopt;
  return sum / static_cast<double>(count);
}

}  // namespace

double FieldReference::horizontal_field_uT() const {
  return std::max(1.0, field_uT * std::cos(deg_to_rad(dip_deg)));
}

double dip_deg(const Eigen::Vector3d& mag_body, const Eigen::Vector3d& up_body) {
  const double sine = -mag_body.dot(up_body) / (mag_body.norm() * up_body.norm());
  return rad_to_deg(std::asin(std::clamp(sine, -1.0, 1.0)));
}

std::optional<FieldReference> field_reference(const SensorLog& log, const RestRows& rest) {
  const auto accel = mean_present(log.accel_mps2, rest);
  if (!accel) return std::nullopt;
  FieldReference reference;
  reference.accel_body_mps2 = *accel;
  reference.gravity_mps2 = accel->norm();
  reference.mag_body_uT.setConstant(std::numeric_limits<double>::quiet_NaN());
  if (log.has_mag()) {
    if (const auto mag = mean_present(log.mag_uT, rest); mag && mag->norm() > 0.0) {
      reference.mag_body_uT = *mag;
      reference.field_uT = mag->norm();
      reference.dip_deg = dip_deg(*mag, *accel);
    }
  }
  return reference;
}

std::optional<RobustField> robust_field(const SensorLog& log, double gravity_mps2,
                                        double gravity_tolerance_mps2) {
  if (!log.has_mag()) return std::nullopt;
  constexpr std::size_t kMostSamples = 200000;
  const std::size_t every = std::max<std::size_t>(1, log.size() / kMostSamples);
  std::vector<double> strengths;
  std::vector<double> dips;
  for (std::size_t i = 0; i < log.size(); i += every) {
    const Eigen::Vector3d& a = log.accel_mps2[i];
    const Eigen::Vector3d& m = log.mag_uT[i];
    if (a.hasNaN() || m.hasNaN() || std::abs(a.norm() - gravity_mps2) > gravity_tolerance_mps2)
      continue;
    const double strength = m.norm();
    if (!(strength > 0.0)) continue;
    strengths.push_back(strength);
    dips.push_back(dip_deg(m, a));
  }
  if (strengths.size() < 100) return std::nullopt;
  const auto median = [](std::vector<double>& v) {
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
  RobustField out;
  out.rows = strengths.size();
  out.field_uT = median(strengths);
  out.dip_deg = median(dips);
  return out;
}

FieldTest::FieldTest(const FieldReference& reference, const DisturbanceGateSettings& settings)
    : has_field_(reference.has_field()) {
  const double low = std::max(0.0, 1.0 - settings.field_tolerance) * reference.field_uT;
  const double high = (1.0 + settings.field_tolerance) * reference.field_uT;
  min_norm2_ = low * low;
  max_norm2_ = high * high;
  // sin is increasing on [−90°, 90°]: a dip interval maps to a sine interval.
  const double lowest = std::max(-90.0, reference.dip_deg - settings.dip_tolerance_deg);
  const double highest = std::min(90.0, reference.dip_deg + settings.dip_tolerance_deg);
  min_sin_ = std::sin(deg_to_rad(lowest));
  max_sin_ = std::sin(deg_to_rad(highest));
}

bool FieldTest::undisturbed(const Eigen::Vector3d& mag_body, const Eigen::Vector3d& up_body) const {
  if (!has_field_) return false;
  const double norm2 = mag_body.squaredNorm();
  if (norm2 < min_norm2_ || norm2 > max_norm2_) return false;
  const double sine = -mag_body.dot(up_body) / std::sqrt(norm2);
  return sine >= min_sin_ && sine <= max_sin_;
}

bool field_undisturbed(const Eigen::Vector3d& mag_body, const Eigen::Vector3d& up_body,
                       const FieldReference& reference, const DisturbanceGateSettings& settings) {
  return FieldTest(reference, settings).undisturbed(mag_body, up_body.normalized());
}

bool accel_near_gravity(const Eigen::Vector3d& accel_body, const FieldReference& reference,
                        const DisturbanceGateSettings& settings) {
  return std::abs(accel_body.norm() - reference.gravity_mps2) <= settings.accel_tolerance_mps2;
}

}  // namespace divenav
