// `divenav drift`: the seed's drift analysis (§4.1-4.3, App. A) and its gyro extension, as
// printed tables and CSV curves (closed form against Monte Carlo). Every figure in
// docs/benchmarks-position.md about drift comes from this command.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "command_registry.hpp"
#include "eval/circle_noise_experiment.hpp"
#include "eval/drift_monte_carlo.hpp"
#include "eval/scheme_convergence.hpp"
#include "geo/earth_model.hpp"
#include "numeric_csv.hpp"
#include "position/drift_model.hpp"

namespace divenav::cli {
namespace {

struct DriftOptions {
  double epsilon = 1e-3;  // m s⁻² Hz⁻½
  double duration_s = 7200.0;
  double rate_hz = 10.0;
  int runs = 1000;
  int circle_runs = 200;
  std::uint64_t seed = 1;
  double speed_mps = 0.5;
  GyroErrorModel gyro{0.01, 0.01, 0.0};
  std::optional<std::filesystem::path> out;
};

void declare(CLI::App& app, DriftOptions& o) {
  app.add_option("--epsilon", o.epsilon,
                 "accelerometer white-noise density in m/s^2/sqrt(Hz) (seed §4.2)")
      ->type_name("E")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--duration", o.duration_s, "seconds simulated")
      ->type_name("S")
      ->check(CLI::PositiveNumber);
  app.add_option("--rate-hz", o.rate_hz, "integration rate in Hz")
      ->type_name("HZ")
      ->check(CLI::PositiveNumber);
  app.add_option("--runs", o.runs, "Monte Carlo runs of the drift curves")
      ->type_name("N")
      ->check(CLI::Range(2, 100000000));
  app.add_option("--circle-runs", o.circle_runs, "Monte Carlo runs of the circle experiment")
      ->type_name("N")
      ->check(CLI::Range(2, 100000000));
  app.add_option("--seed", o.seed, "random seed")->type_name("K");
  app.add_option("--speed", o.speed_mps, "swimming speed of the heading experiment in m/s")
      ->type_name("V")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--gyro-arw", o.gyro.arw_dps_per_sqrt_hz,
                 "gyro angle random walk in deg/s/sqrt(Hz)")
      ->type_name("DPS_RTHZ")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--gyro-bias", o.gyro.bias_sigma_dps, "gyro bias 1-sigma in deg/s")
      ->type_name("DPS")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--gyro-bias-walk", o.gyro.bias_walk_dps_per_sqrt_s,
                 "gyro bias random walk in deg/s/sqrt(s)")
      ->type_name("DPS_RTS")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--out", o.out, "write the CSV curves into this folder")->type_name("DIR");
}

// What single-option checks cannot say.
void require_enough_samples(const DriftOptions& o) {
  if (o.duration_s * o.rate_hz < 120.0) {
    throw std::invalid_argument("--duration × --rate-hz must give ≥ 120 samples");
  }
}

// The instants of the printed tables: the seed's 30 min, 1 h, 2 h (and `extra`) up to duration.
std::vector<double> table_times(double duration_s, std::vector<double> wanted) {
  std::vector<double> times;
  for (const double t : wanted) {
    if (t < duration_s) times.push_back(t);
  }
  times.push_back(duration_s);
  return times;
}

template <typename Point>
const Point& nearest(const std::vector<Point>& points, double t_s) {
  const Point* best = &points.front();
  for (const auto& p : points) {
    if (std::abs(p.t_s - t_s) < std::abs(best->t_s - t_s)) best = &p;
  }
  return *best;
}

std::string seed_quote(double epsilon, double t_s) {
  if (epsilon != 1e-3) return "-";
  if (t_s == 1800.0) return "1-D ~45 m";
  if (t_s == 3600.0) return "1-D ~125 m, 3-D mean ~200 m";
  if (t_s == 7200.0) return "3-D mean ~560 m";
  return "-";
}

void report_accel(const DriftOptions& o) {
  AccelDriftSettings s;
  s.noise_density_mps2_per_sqrt_hz = o.epsilon;
  s.duration_s = o.duration_s;
  s.rate_hz = o.rate_hz;
  s.runs = o.runs;
  s.seed = o.seed;
  s.curve_points = 120;
  const auto points = simulate_accel_drift(s);
  std::printf(
      "Accelerometer white noise (seed §4.2, App. A): eps = %g m/s^2/rtHz, %d runs at %g Hz,"
      " first-order scheme\n",
      o.epsilon, o.runs, o.rate_hz);
  std::printf("%8s %11s %11s %11s | %11s %11s | %11s %11s | %s\n", "t_s", "1D_theory", "1D_sum",
              "1D_MC", "3Dmean_th", "3Dmean_MC", "3Dstd_th", "3Dstd_MC", "seed");
  for (const double t : table_times(o.duration_s, {1800.0, 3600.0, 7200.0})) {
    const auto& p = nearest(points, t);
    std::printf("%8.0f %11.3f %11.3f %11.3f | %11.3f %11.3f | %11.3f %11.3f | %s\n", p.t_s,
                position_sigma_from_accel_noise_m(o.epsilon, p.t_s),
                position_sigma_from_accel_noise_discrete_m(o.epsilon, 1.0 / o.rate_hz, p.steps),
                p.sigma_1d_m, position_error_mean_3d_m(o.epsilon, p.t_s), p.mean_3d_m,
                position_error_std_3d_m(o.epsilon, p.t_s), p.std_3d_m,
                seed_quote(o.epsilon, p.t_s).c_str());
  }
  if (!o.out) return;
  NumericCsv csv({"t_s", "sigma_1d_theory_m", "sigma_1d_sum_m", "sigma_1d_mc_m", "mean_3d_theory_m",
                  "mean_3d_mc_m", "std_3d_theory_m", "std_3d_mc_m"});
  for (const auto& p : points) {
    csv.add_row({p.t_s, position_sigma_from_accel_noise_m(o.epsilon, p.t_s),
                 position_sigma_from_accel_noise_discrete_m(o.epsilon, 1.0 / o.rate_hz, p.steps),
                 p.sigma_1d_m, position_error_mean_3d_m(o.epsilon, p.t_s), p.mean_3d_m,
                 position_error_std_3d_m(o.epsilon, p.t_s), p.std_3d_m});
  }
  csv.write(*o.out / "accel_drift.csv");
}

void report_schemes(const DriftOptions& o) {
  const CircularMotion circle;
  const std::vector<double> steps{0.1, 0.05, 0.02, 0.01, 0.005};
  const double duration_s = 10.0;
  std::printf(
      "\nIntegration schemes (seed §4.3.4, Figure 10): circle r = 1 m, w = 1 rad/s, %g s,"
      " max error over the run\n",
      duration_s);
  std::printf("%14s %9s %14s %14s\n", "scheme", "step_s", "position_m", "velocity_mps");
  std::optional<NumericCsv> csv;
  if (o.out)
    csv.emplace(
        std::vector<std::string>{"order", "step_s", "position_error_m", "velocity_error_mps"});
  for (const auto scheme : {IntegrationScheme::first_order, IntegrationScheme::second_order}) {
    StrapdownSettings settings;
    settings.scheme = scheme;
    const auto result = measure_convergence(circle, steps, duration_s, settings);
    for (const auto& s : result.samples) {
      std::printf("%14s %9g %14.3e %14.3e\n", std::string(scheme_name(scheme)).c_str(), s.step_s,
                  s.position_error_m, s.velocity_error_mps);
      if (csv)
        csv->add_row(
            {double(nominal_order(scheme)), s.step_s, s.position_error_m, s.velocity_error_mps});
    }
    std::printf("%14s fitted order: position %.3f, velocity %.3f\n",
                std::string(scheme_name(scheme)).c_str(), result.position_order,
                result.velocity_order);
  }
  if (!csv) return;
  csv->write(*o.out / "scheme_convergence.csv");
  // The Figure 10 curves themselves: both schemes at the seed's steps 0.1 and 0.01.
  NumericCsv tracks({"order", "step_s", "t_s", "x_m", "y_m", "x_true_m", "y_true_m"});
  for (const auto scheme : {IntegrationScheme::first_order, IntegrationScheme::second_order}) {
    for (const double step : {0.1, 0.01}) {
      const auto track =
          integrate_circle(circle, step, duration_s, StrapdownSettings{scheme, 45.0, 0.0});
      for (std::size_t i = 0; i < track.t_s.size(); ++i) {
        const auto truth = circle.position_m(track.t_s[i]);
        tracks.add_row({double(nominal_order(scheme)), step, track.t_s[i], track.position_m[i].x(),
                        track.position_m[i].y(), truth.x(), truth.y()});
      }
    }
  }
  tracks.write(*o.out / "scheme_tracks.csv");
}

void report_circle(const DriftOptions& o) {
  CircleNoiseSettings s;
  s.runs = o.circle_runs;
  s.seed = o.seed + 2;
  s.accel_noise_density_mps2_per_sqrt_hz = o.epsilon;
  s.gyro_noise_density_dps_per_sqrt_hz = o.gyro.arw_dps_per_sqrt_hz;
  const auto regimes = simulate_circle_noise(s);
  std::printf(
      "\nCircle under four noise regimes (seed §4.1, Figure 9): %g s, step %g s, %d runs,"
      " accel %g m/s^2/rtHz, gyro %g deg/s/rtHz\n",
      s.duration_s, s.step_s, s.runs, s.accel_noise_density_mps2_per_sqrt_hz,
      s.gyro_noise_density_dps_per_sqrt_hz);
  std::printf("%14s %12s %14s %14s %14s\n", "regime", "t_s", "rms_MC_m", "rms_theory_m",
              "run0_error_m");
  for (const auto& r : regimes) {
    for (const double t : {10.0, 30.0, 60.0}) {
      const std::size_t i =
          static_cast<std::size_t>(std::llround(t / s.duration_s * r.t_s.size())) - 1;
      const double run0 = (r.example_track_m[i] - s.motion.position_m(r.t_s[i])).norm();
      std::printf("%14s %12.1f %14.4g %14.4g %14.4g\n", r.name.c_str(), r.t_s[i], r.rms_error_m[i],
                  r.theory_rms_error_m[i], run0);
    }
  }
  if (!o.out) return;
  NumericCsv csv({"regime", "t_s", "rms_error_mc_m", "rms_error_theory_m", "run0_x_m", "run0_y_m",
                  "run0_z_m"});
  for (std::size_t k = 0; k < regimes.size(); ++k) {
    const auto& r = regimes[k];
    for (std::size_t i = 0; i < r.t_s.size(); ++i) {
      csv.add_row({double(k), r.t_s[i], r.rms_error_m[i], r.theory_rms_error_m[i],
                   r.example_track_m[i].x(), r.example_track_m[i].y(), r.example_track_m[i].z()});
    }
  }
  csv.write(*o.out / "circle_noise.csv");
}

void report_heading(const DriftOptions& o) {
  HeadingDriftSettings s;
  s.speed_mps = o.speed_mps;
  s.gyro = o.gyro;
  s.duration_s = o.duration_s;
  s.rate_hz = o.rate_hz;
  s.runs = o.runs;
  s.seed = o.seed + 1;
  s.curve_points = 120;
  const auto points = simulate_heading_drift(s);
  std::printf(
      "\nGyro-only heading (seed §4.2.4 extended): ARW %g deg/s/rtHz, bias sigma %g deg/s,"
      " bias walk %g deg/s/rts, straight swim at %g m/s, %d runs\n",
      o.gyro.arw_dps_per_sqrt_hz, o.gyro.bias_sigma_dps, o.gyro.bias_walk_dps_per_sqrt_s,
      o.speed_mps, o.runs);
  std::printf("%8s %10s %10s | %11s %11s %11s | %11s %11s | %11s %11s\n", "t_s", "hdg_th_deg",
              "hdg_MC_deg", "xtrk_exact", "xtrk_small", "xtrk_MC", "along_mean", "along_MC",
              "along_sd", "along_sd_MC");
  for (const double t : table_times(o.duration_s, {60.0, 600.0, 1800.0, 3600.0})) {
    const auto& p = nearest(points, t);
    const auto th = position_error_from_heading(o.speed_mps, o.gyro, p.t_s);
    std::printf("%8.0f %10.3f %10.3f | %11.3f %11.3f %11.3f | %11.3f %11.3f | %11.3f %11.3f\n",
                p.t_s, heading_sigma_deg(o.gyro, p.t_s), p.heading_sigma_deg,
                th.cross_track_sigma_m, cross_track_sigma_small_angle_m(o.speed_mps, o.gyro, p.t_s),
                p.cross_track_sigma_m, th.along_track_mean_m, p.along_track_mean_m,
                th.along_track_sigma_m, p.along_track_sigma_m);
  }
  if (!o.out) return;
  NumericCsv csv({"t_s", "heading_sigma_theory_deg", "heading_sigma_mc_deg",
                  "cross_track_sigma_exact_m", "cross_track_sigma_small_angle_m",
                  "cross_track_sigma_mc_m", "along_track_mean_theory_m", "along_track_mean_mc_m",
                  "along_track_sigma_theory_m", "along_track_sigma_mc_m"});
  for (const auto& p : points) {
    const auto th = position_error_from_heading(o.speed_mps, o.gyro, p.t_s);
    csv.add_row({p.t_s, heading_sigma_deg(o.gyro, p.t_s), p.heading_sigma_deg,
                 th.cross_track_sigma_m,
                 cross_track_sigma_small_angle_m(o.speed_mps, o.gyro, p.t_s), p.cross_track_sigma_m,
                 th.along_track_mean_m, p.along_track_mean_m, th.along_track_sigma_m,
                 p.along_track_sigma_m});
  }
  csv.write(*o.out / "heading_drift.csv");
}

int run_drift(const DriftOptions& options) {
  require_enough_samples(options);
  if (options.out) std::filesystem::create_directories(*options.out);
  report_accel(options);
  report_schemes(options);
  report_circle(options);
  report_heading(options);
  if (options.out) std::printf("\nCSV curves written to %s\n", options.out->string().c_str());
  return 0;
}

const CommandRegistration kRegistration{
    "drift", make_command("drift theory: closed forms vs Monte Carlo, integration-scheme orders",
                          declare, run_drift)};

}  // namespace
}  // namespace divenav::cli
