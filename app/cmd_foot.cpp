// `divenav foot LOG`: foot-mounted pedestrian dead reckoning (ZUPT error-state Kalman filter) on
// one log, with the loop-closure figures of docs/benchmarks-position.md. The pipeline's
// `divenav process --platform foot` calls the same core function.
#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "command_registry.hpp"
#include "io/log_reader.hpp"
#include "math/rotation.hpp"
#include "numeric_csv.hpp"
#include "position/foot_zupt.hpp"

namespace divenav::cli {
namespace {

void print_summary(const SensorLog& log, const FootTrack& track) {
  const double path = track.horizontal_path_length_m();
  const double error = track.final_displacement_m();
  const Eigen::Vector3d end = track.position_m.back() - track.position_m[track.first_row];
  const Eigen::Matrix2d p = track.covariance_en_m2.back();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> ellipse(p);
  // Squared Mahalanobis distance of the horizontal loop-closure error under the final
  // covariance: χ²(2), below 5.99 for 95 % of honest runs.
  const double mahalanobis2 = end.head<2>().dot(p.ldlt().solve(end.head<2>()));
  std::printf("log: %s (%zu rows, %.1f s)\n", log.source.c_str(), log.size(), log.duration_s());
  std::printf(
      "stance phases: %zu; first rest %.1f s, noise %s: accel %.3g m/s^2/rtHz, gyro %.3g "
      "deg/s/rtHz\n",
      track.stance_phases, track.noise.rest_s, track.noise.measured ? "measured" : "defaults",
      track.noise.accel_noise_density_mps2_per_sqrt_hz,
      rad_to_deg(track.noise.gyro_noise_density_radps_per_sqrt_hz));
  const Eigen::Vector3d q = track.swing_noise_density_mps2_per_sqrt_hz;
  std::printf("swing noise (%s): %.3f horizontal, %.3f vertical m/s^2/rtHz over %zu swings\n",
              track.swing_noise_measured ? "measured" : (q.isZero() ? "off" : "given"), q.x(),
              q.z(), track.swings);
  std::printf("horizontal path length: %.2f m\n", path);
  std::printf(
      "final displacement: %.1f mm 3-D (%.3f %% of path), %.1f mm horizontal, %.1f mm vertical\n",
      1e3 * error, 100.0 * error / path, 1e3 * end.head<2>().norm(), 1e3 * end.z());
  std::printf(
      "final horizontal 1-sigma ellipse: %.1f x %.1f mm; error Mahalanobis^2 %.2f (95 %% < 5.99)\n",
      1e3 * std::sqrt(ellipse.eigenvalues()(1)), 1e3 * std::sqrt(ellipse.eigenvalues()(0)),
      mahalanobis2);
}

void write_track(const FootTrack& track, const std::filesystem::path& path) {
  NumericCsv csv({"t_s", "east_m", "north_m", "up_m", "ve_mps", "vn_mps", "vu_mps", "stance",
                  "cov_ee_m2", "cov_en_m2", "cov_nn_m2"});
  for (std::size_t i = track.first_row; i < track.size(); ++i) {
    const auto& p = track.position_m[i];
    const auto& v = track.velocity_mps[i];
    const auto& c = track.covariance_en_m2[i];
    csv.add_row({track.t_s[i], p.x(), p.y(), p.z(), v.x(), v.y(), v.z(),
                 track.stance[i] ? 1.0 : 0.0, c(0, 0), c(0, 1), c(1, 1)});
  }
  csv.write(path);
}

struct FootOptions {
  std::filesystem::path log;
  std::optional<std::filesystem::path> out;
  FootSettings settings;
  std::string swing_noise = "measured";
  std::string timing{sample_timing_name(FootSettings{}.timing)};
};

void declare(CLI::App& app, FootOptions& o) {
  app.add_option("LOG", o.log, "the foot-mounted IMU log")->required()->type_name("FILE");
  app.add_option("--out", o.out, "write DIR/foot_track.csv")->type_name("DIR");
  app.add_option("--lat", o.settings.latitude_deg, "latitude in degrees, for normal gravity")
      ->type_name("DEG")
      ->check(CLI::Range(-90.0, 90.0));
  app.add_option("--margin", o.settings.stance.edge_margin_s,
                 "seconds trimmed from each edge of a stance phase")
      ->type_name("S")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--swing-noise", o.swing_noise,
                 "swing-phase acceleration noise: measured, or a density in m/s^2/sqrt(Hz)")
      ->type_name("measured|DENSITY");
  app.add_option("--timing", o.timing,
                 "what a gyro row stands for: the mean over the interval before it, or the "
                 "instant")
      ->check(CLI::IsMember({"interval-mean", "instantaneous"}));
}

FootSettings parse_settings(const FootOptions& o) {
  FootSettings settings = o.settings;
  if (o.swing_noise != "measured") {
    settings.measure_swing_noise = false;
    double density = -1.0;
    if (!CLI::detail::lexical_cast(o.swing_noise, density) || !(density >= 0.0)) {
      throw std::invalid_argument("--swing-noise must be 'measured' or a density >= 0");
    }
    settings.swing_noise_density_mps2_per_sqrt_hz = density;
  }
  settings.timing = parse_sample_timing(o.timing);
  return settings;
}

int run_foot(const FootOptions& o) {
  const FootSettings settings = parse_settings(o);
  const SensorLog log = read_sensor_log(o.log);
  const FootTrack track = reconstruct_foot_track(log, settings);
  print_summary(log, track);
  if (const auto& out = o.out) {
    std::filesystem::create_directories(*out);
    const auto path = *out / "foot_track.csv";
    write_track(track, path);
    std::printf("track written to %s\n", path.c_str());
  }
  return 0;
}

const CommandRegistration kRegistration{
    "foot", make_command("foot-mounted walk: ZUPT dead reckoning and loop-closure figures", declare,
                         run_foot)};

}  // namespace
}  // namespace divenav::cli
