#pragma once
// Scores orientation estimates against a reference (BROAD's optical truth, the simulator's
// truth.csv) with the benchmark's metrics (orientation_error.hpp), and checks what the metric
// silently assumes: that the log and the reference share their rows, and how well their clocks
// agree. The reference's lag is measured by matching the body rate implied by consecutive
// reference orientations with the gyro shifted by whole rows (parabola through the best three).
// It is reported, and a second score with the reference shifted by the rounded lag shows what the
// lag costs; the official figure is the unshifted one.
#include <cstddef>
#include <vector>

#include "attitude/attitude_estimation.hpp"
#include "eval/orientation_error.hpp"
#include "eval/orientation_truth.hpp"
#include "io/sensor_log.hpp"

namespace divenav {

struct TruthLag {
  double lag_rows = 0.0;  // positive: the gyro is late relative to the reference
  double lag_s = 0.0;
  std::size_t samples = 0;  // moving rows the estimate rests on (0: not measurable)
};

[[nodiscard]] TruthLag estimate_truth_lag(const SensorLog& log, const OrientationTruth& truth,
                                          int max_rows = 10);

// Throws InputError (naming the truth file and the line) when the truth does not have one row per
// log row at the same times (within half the median interval).
void require_matching_rows(const SensorLog& log, const OrientationTruth& truth);

struct MethodScore {
  AttitudeMethod method = AttitudeMethod::smoother;
  OrientationRmse rmse;              // the benchmark's figure
  OrientationRmse rmse_lag_shifted;  // with the reference shifted by the measured lag
  double heading_offset_deg = 0.0;   // circular mean of the signed heading error
  double sigma_coverage = 0.0;       // fraction of scored rows with |heading error| <= heading σ
  double mean_heading_sigma_deg = 0.0;
};

struct AttitudeEvaluation {
  TruthLag truth_lag;
  double magnetometer_lag_s = 0.0;  // as measured and compensated by the estimators
  std::vector<MethodScore> scores;
};

[[nodiscard]] MethodScore score_estimate(const AttitudeEstimate& estimate,
                                         const OrientationTruth& truth, int lag_shift_rows);

[[nodiscard]] AttitudeEvaluation evaluate_attitude(const SensorLog& log,
                                                   const OrientationTruth& truth,
                                                   const std::vector<AttitudeMethod>& methods,
                                                   const AttitudeSettings& settings = {});

}  // namespace divenav
