#include "attitude/rest_segment.hpp"

#include <cmath>

#include "geo/earth_model.hpp"

namespace divenav {
namespace {

// Running sums of one window's present samples.
struct WindowStats {
  Eigen::Vector3d gyro_sum = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyro_square_sum = Eigen::Vector3d::Zero();
  double accel_sum = 0.0;
  double accel_square_sum = 0.0;
  std::size_t gyro_count = 0;
  std::size_t accel_count = 0;

  void add(const Eigen::Vector3d& gyro, const Eigen::Vector3d& accel) {
    if (!gyro.hasNaN()) {
      gyro_sum += gyro;
      gyro_square_sum += gyro.cwiseAbs2();
      ++gyro_count;
    }
    if (!accel.hasNaN()) {
      const double norm = accel.norm();
      accel_sum += norm;
      accel_square_sum += norm * norm;
      ++accel_count;
    }
  }

  [[nodiscard]] bool still(const RestDetectionSettings& s) const {
    if (gyro_count < 3 || accel_count < 3) return false;
    const Eigen::Vector3d gyro_mean = gyro_sum / static_cast<double>(gyro_count);
    const Eigen::Vector3d gyro_var =
        gyro_square_sum / static_cast<double>(gyro_count) - gyro_mean.cwiseAbs2();
    const double accel_mean = accel_sum / static_cast<double>(accel_count);
    const double accel_var =
        accel_square_sum / static_cast<double>(accel_count) - accel_mean * accel_mean;
    const double gyro_limit = s.gyro_std_radps * s.gyro_std_radps;
    return gyro_var.maxCoeff() < gyro_limit && gyro_mean.norm() < s.gyro_mean_radps &&
           accel_var < s.accel_norm_std_mps2 * s.accel_norm_std_mps2 &&
           std::abs(accel_mean - kStandardGravity_mps2) < s.accel_norm_offset_mps2;
  }
};

}  // namespace

std::vector<unsigned char> still_rows(const SensorLog& log, const RestDetectionSettings& settings) {
  std::vector<unsigned char> still(log.size(), 0);
  std::size_t begin = 0;
  while (begin < log.size()) {
    // Consecutive windows of `window_s`; the last one takes what is left.
    std::size_t end = begin;
    WindowStats stats;
    while (end < log.size() && log.t_s[end] - log.t_s[begin] < settings.window_s) {
      stats.add(log.gyro_radps[end], log.accel_mps2[end]);
      ++end;
    }
    const unsigned char flag = stats.still(settings) ? 1 : 0;
    for (std::size_t i = begin; i < end; ++i) still[i] = flag;
    begin = end;
  }
  return still;
}

std::optional<RestRows> first_rest_segment(const SensorLog& log,
                                              const RestDetectionSettings& settings) {
  return first_rest_segment(log.t_s, still_rows(log, settings), settings.min_duration_s);
}

std::optional<RestRows> first_rest_segment(const std::vector<double>& t_s,
                                              const std::vector<unsigned char>& still,
                                              double min_duration_s) {
  std::size_t i = 0;
  while (i < still.size()) {
    if (!still[i]) {
      ++i;
      continue;
    }
    std::size_t end = i;
    while (end < still.size() && still[end]) ++end;
    if (t_s[end - 1] - t_s[i] >= min_duration_s) return RestRows{i, end};
    i = end;
  }
  return std::nullopt;
}

}  // namespace divenav
