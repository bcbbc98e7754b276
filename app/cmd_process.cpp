// divenav process: reconstructs the track of a log (docs/formats.md for the outputs).
#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "arguments.hpp"
#include "attitude/attitude_estimation.hpp"
#include "command_registry.hpp"
#include "io/file_text.hpp"
#include "io/log_reader.hpp"
#include "math/rotation.hpp"
#include "pipeline/process.hpp"
#include "track/heading_comparison_io.hpp"
#include "track/track_io.hpp"

namespace divenav::cli {
namespace {

SurfaceFix parse_fix(const std::string& text) {
  SurfaceFix fix;
  char c1 = 0;
  char c2 = 0;
  char c3 = 0;
  const int got = std::sscanf(text.c_str(), "%lf%c%lf%c%lf%c%lf", &fix.t_s, &c1, &fix.lat_deg, &c2,
                              &fix.lon_deg, &c3, &fix.sigma_m);
  if ((got != 5 && got != 7) || c1 != ',' || c2 != ',') {
    throw std::invalid_argument("--fix needs T,LAT,LON[,SIGMA_M], e.g. --fix 0,52.6291,1.2923,5");
  }
  return fix;
}

std::pair<double, double> parse_pair(const std::string& text, const std::string& option) {
  double a = 0.0;
  double b = 0.0;
  char comma = 0;
  const int got = std::sscanf(text.c_str(), "%lf%c%lf", &a, &comma, &b);
  if (got == 1) return {a, -1.0};
  if (got != 3 || comma != ',') throw std::invalid_argument("--" + option + " needs V or V,SIGMA");
  return {a, b};
}

ProcessSettings settings_from(const Arguments& args) {
  ProcessSettings settings;
  settings.platform = platform_from_string(args.value_or("platform", "diver"));
  const std::string water = args.value_or("water", "sea");
  if (water != "sea" && water != "fresh") throw std::invalid_argument("--water is sea or fresh");
  settings.water = water == "sea" ? Water::sea : Water::fresh;
  if (args.value("surface-pressure")) settings.surface_pressure_hpa = args.number_or("surface-pressure", 0);
  if (args.value("declination")) settings.declination_deg = args.number_or("declination", 0);
  if (const auto stride = args.value("stride")) {
    const auto [value, sigma] = parse_pair(*stride, "stride");
    settings.dead_reckoning.stride_m = value;
    settings.dead_reckoning.stride_sigma_m = sigma > 0.0 ? sigma : 0.05 * value;
    settings.stride_given = true;
  }
  if (const auto current = args.value("current")) {
    double east = 0.0;
    double north = 0.0;
    if (std::sscanf(current->c_str(), "%lf,%lf", &east, &north) != 2) {
      throw std::invalid_argument("--current needs EAST,NORTH in m/s");
    }
    settings.dead_reckoning.current_en_mps = {east, north};
    settings.dead_reckoning.current_sigma_mps = 0.02;
    settings.current_given = true;
  }
  if (const auto fix = args.value("fix")) settings.extra_fixes.push_back(parse_fix(*fix));
  settings.dead_reckoning.smooth = !args.flag("no-smoother");
  if (const auto method = args.value("attitude")) {
    settings.attitude_method = attitude_method_from_string(*method);
    if (!settings.attitude_method) {
      throw std::invalid_argument("unknown --attitude '" + *method + "' (known: best, " + attitude_method_names() + ")");
    }
  }
  settings.compare_headings = args.flag("headings");
  return settings;
}

// A foot-mounted walk's loop-closure figures (docs/benchmarks-position.md): the walks start and
// end at the same place, so the final displacement is the error.
void print_foot_figures(const FootTrack& track) {
  const double path = track.horizontal_path_length_m();
  const double error = track.final_displacement_m();
  const Eigen::Vector3d end = track.position_m.back() - track.position_m[track.first_row];
  const Eigen::Matrix2d p = track.covariance_en_m2.back();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> ellipse(p);
  // Squared Mahalanobis distance of the horizontal loop-closure error under the final
  // covariance: χ²(2), below 5.99 for 95 % of honest runs.
  const double mahalanobis2 = end.head<2>().dot(p.ldlt().solve(end.head<2>()));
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
  std::fflush(stdout);
}

int run_process(const std::vector<std::string>& words) {
  const Arguments args(words,
                       {"out", "platform", "water", "surface-pressure", "declination", "stride",
                        "current", "fix", "attitude"},
                       {"no-smoother", "quiet", "headings"});
  if (args.positional().size() != 1) throw std::invalid_argument("give exactly one LOG file");
  const std::filesystem::path log_path = args.positional()[0];
  const std::filesystem::path out = args.value_or("out", (log_path.parent_path() / "").string());
  const ProcessSettings settings = settings_from(args);
  const SensorLog log = read_sensor_log(log_path);
  const ProcessResult result = process_log(log, settings);
  std::filesystem::create_directories(out.empty() ? "." : out);
  write_track_csv(out / "track.csv", result.track);
  write_file_text(out / "summary.json", summary_json(result.summary));
  if (result.headings) write_heading_comparison_csv(out / "headings.csv", *result.headings);
  if (!args.flag("quiet")) {
    std::cout << "processed " << log_path.string() << ": " << result.track.size() << " rows, "
              << result.summary.duration_s << " s, " << result.summary.distance_m << " m, max depth "
              << (std::isnan(result.summary.max_depth_m) ? std::string("unknown")
                                                         : std::to_string(result.summary.max_depth_m) + " m")
              << " -> " << (out / "track.csv").string() << ", "
              << (out / "summary.json").string() << "\n";
    for (const auto& warning : result.summary.warnings) std::cout << "warning: " << warning << "\n";
    std::cout.flush();
    if (result.position.foot) print_foot_figures(*result.position.foot);
  }
  return 0;
}

const CommandRegistration kRegistration{
    "process",
    {"reconstruct the track of a log",
     "divenav process LOG [--out DIR] [--platform diver|foot|vehicle] [--water sea|fresh] "
     "[--surface-pressure HPA] [--declination DEG] [--stride M[,SIGMA]] [--current E,N] "
     "[--fix T,LAT,LON[,SIGMA]] [--attitude best|strapdown|complementary|linear-kf|ekf|smoother] "
     "[--headings] [--no-smoother] [--quiet]",
     run_process}};

}  // namespace
}  // namespace divenav::cli
