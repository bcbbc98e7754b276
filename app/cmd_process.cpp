// divenav process: reconstructs the track of a log (docs/formats.md for the outputs).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include <fmt/format.h>
#include <Eigen/Eigenvalues>
#include <nlohmann/json.hpp>

#include "attitude/attitude_estimation.hpp"
#include "command_registry.hpp"
#include "formats/dive_file_reader.hpp"
#include "formats/source_merge.hpp"
#include "formats/utc_time.hpp"
#include "io/file_text.hpp"
#include "io/log_reader.hpp"
#include "math/rotation.hpp"
#include "option_helpers.hpp"
#include "pipeline/process.hpp"
#include "plan/diver_profile.hpp"
#include "step_times.hpp"
#include "track/heading_comparison_io.hpp"
#include "track/track_io.hpp"

namespace divenav::cli {
namespace {

struct ProcessOptions {
  std::filesystem::path log;
  std::vector<std::filesystem::path> computers;
  std::size_t dive = 1;
  std::vector<std::string> offsets;
  std::optional<std::string> out;
  std::string platform = "diver";
  std::string water = "sea";
  std::optional<double> surface_pressure_hpa;
  std::optional<double> declination_deg;
  std::optional<std::string> stride;
  std::optional<std::string> diver;
  std::optional<std::string> current;
  std::vector<std::string> fixes;
  std::optional<std::string> attitude;
  bool headings = false;
  bool no_smoother = false;
  bool quiet = false;
  bool timings = false;
  std::string modes = "rules";
  std::string modes_model;
};

void declare(CLI::App& app, ProcessOptions& o) {
  app.add_option("LOG", o.log,
                 "the IMU log to reconstruct: DiveNav or x-io CSV, Sensor Logger or phyphox "
                 "folder/zip (docs/formats.md)")
      ->required()
      ->type_name("FILE");
  app.add_option("COMPUTER_FILE", o.computers,
                 "dive computers' files of the same dive (FIT, Suunto JSON, Subsurface, UDDF): "
                 "clock aligned by the depth curves, their depth and fixes used")
      ->type_name("FILE");
  app.add_option("--dive", o.dive, "which dive of a multi-dive file (1-based)")
      ->check(CLI::PositiveNumber)
      ->type_name("N");
  add_repeated(app, "--offset", o.offsets,
               "clock offset of a source in seconds (SOURCE = its path or file name), instead of "
               "the depth cross-correlation; repeat for several",
               "SOURCE=SECONDS");
  app.add_option("--out", o.out,
                 "folder for track.csv and summary.json (default: ./LOGNAME.divenav/ in the "
                 "current folder, e.g. ./dive.divenav/ for dive.csv.gz; nothing is written "
                 "next to the log)")
      ->type_name("DIR");
  add_platform_option(app, o.platform, "what carried the device");
  app.add_option("--water", o.water, "water density for depth from pressure")
      ->check(CLI::IsMember({"sea", "fresh"}));
  app.add_option("--surface-pressure", o.surface_pressure_hpa,
                 "surface pressure in hPa (default: measured at the surface)")
      ->type_name("HPA");
  add_declination_option(app, o.declination_deg);
  app.add_option("--stride", o.stride,
                 "distance per kick (diver) or step (foot) in metres, with its 1-sigma "
                 "(default 5 % of M)")
      ->type_name("M[,SIGMA_M]");
  app.add_option("--diver", o.diver,
                 "the stride from a kick calibration (`divenav calibrate-kicks`): its spread is "
                 "the 1-sigma, 2 % at least")
      ->type_name("DIVER.json")
      ->excludes("--stride");
  app.add_option("--current", o.current, "water current east and north in m/s")->type_name("E,N");
  add_repeated(app, "--fix", o.fixes,
               "a position fix at T seconds (latitude, longitude in degrees, 1-sigma in metres); "
               "repeat for several",
               "T,LAT,LON[,SIGMA_M]");
  app.add_option("--attitude", o.attitude,
                 "orientation method: best, " + attitude_method_names() + " (default: best)")
      ->type_name("METHOD");
  app.add_flag("--headings", o.headings,
               "also write headings.csv (every method's heading and sigma)");
  app.add_option("--modes", o.modes,
                 "motion modes by the rules or by the learned forest (docs/benchmarks.md "
                 "compares them on held-out dives)")
      ->check(CLI::IsMember({"rules", "learned"}))
      ->capture_default_str();
  app.add_option("--modes-model", o.modes_model,
                 "with --modes learned: the forest file (default: the shipped one)")
      ->type_name("FILE");
  app.add_flag("--no-smoother", o.no_smoother, "forward filter only (no backward smoothing pass)");
  app.add_flag("--quiet", o.quiet, "print nothing on success");
  app.add_flag("--timings", o.timings,
               "print the wall time of each step (reading, every stage, writing) on stderr");
}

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

ProcessSettings settings_from(const ProcessOptions& o) {
  ProcessSettings settings;
  settings.platform = platform_from_string(o.platform);
  settings.water = o.water == "sea" ? Water::sea : Water::fresh;
  settings.learned_modes = o.modes == "learned";
  settings.modes_model = o.modes_model;
  if (o.surface_pressure_hpa) settings.surface_pressure_hpa = *o.surface_pressure_hpa;
  if (o.declination_deg) settings.declination_deg = *o.declination_deg;
  if (const auto& stride = o.stride) {
    const auto [value, sigma] = parse_pair(*stride, "stride");
    settings.dead_reckoning.stride_m = value;
    settings.dead_reckoning.stride_sigma_m = sigma > 0.0 ? sigma : 0.05 * value;
    settings.stride_given = true;
  }
  if (const auto& diver = o.diver) {
    const DiverProfile profile = load_diver_profile(*diver);
    settings.dead_reckoning.stride_m = profile.stride_m;
    settings.dead_reckoning.stride_sigma_m = std::max(profile.stride_sd_m, 0.02 * profile.stride_m);
    settings.stride_given = true;
  }
  if (const auto& current = o.current) {
    double east = 0.0;
    double north = 0.0;
    if (std::sscanf(current->c_str(), "%lf,%lf", &east, &north) != 2) {
      throw std::invalid_argument("--current needs EAST,NORTH in m/s");
    }
    settings.dead_reckoning.current_en_mps = {east, north};
    settings.dead_reckoning.current_sigma_mps = 0.02;
    settings.current_given = true;
  }
  for (const std::string& fix : o.fixes) settings.extra_fixes.push_back(parse_fix(fix));
  settings.dead_reckoning.smooth = !o.no_smoother;
  if (const auto& method = o.attitude) {
    settings.attitude_method = attitude_method_from_string(*method);
    if (!settings.attitude_method) {
      throw std::invalid_argument(fmt::format("unknown --attitude '{}' (known: best, {})", *method,
                                              attitude_method_names()));
    }
  }
  settings.compare_headings = o.headings;
  return settings;
}

// The IMU log, and the dive computers' files after it aligned onto its clock.
MergedLog merge_inputs(const ProcessOptions& o) {
  SensorLog log = load_sensor_log(o.log, o.computers.empty() ? o.dive : 1);
  std::optional<double> start;
  if (const auto text = log.meta("start_utc")) start = parse_iso8601_utc(*text);
  MergeSettings merge;
  for (const std::string& offset : o.offsets) {
    const std::size_t equals = offset.rfind('=');
    double seconds = 0.0;
    if (equals == std::string::npos ||
        std::sscanf(offset.c_str() + equals + 1, "%lf", &seconds) != 1) {
      throw std::invalid_argument("--offset needs SOURCE=SECONDS, e.g. --offset dive.fit=-12.5");
    }
    merge.given_offsets_s[offset.substr(0, equals)] = seconds;
  }
  std::vector<std::pair<DiveFile, std::size_t>> computers;
  for (const auto& path : o.computers) computers.emplace_back(read_dive_file(path), o.dive);
  return merge_sources(std::move(log), start, computers, merge);
}

// summary.json with each source's clock offset (docs/formats.md, "Several sources").
std::string with_sources(const std::string& summary, const std::vector<SourceAlignment>& sources) {
  nlohmann::json json = nlohmann::json::parse(summary);
  json["sources"] = nlohmann::json::array();
  for (const SourceAlignment& source : sources) {
    nlohmann::json entry = {{"source", source.source},
                            {"clock_offset_s", source.clock_offset_s},
                            {"given", source.given}};
    if (source.correlation) entry["depth_correlation"] = *source.correlation;
    if (std::isfinite(source.depth_sigma_m)) entry["depth_sigma_1hz_m"] = source.depth_sigma_m;
    json["sources"].push_back(entry);
  }
  return json.dump(2) + "\n";
}

// Each computer's own route beside DiveNav's track: device_route.csv (device_route_2.csv ... when
// several sources carry one), in track.csv's format on the IMU log's clock.
void write_device_routes(const std::filesystem::path& out, const std::vector<DeviceRoute>& routes) {
  for (std::size_t i = 0; i < routes.size(); ++i) {
    const std::string name =
        i == 0 ? std::string("device_route.csv") : fmt::format("device_route_{}.csv", i + 1);
    write_track_csv(out / name, routes[i].track);
  }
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
  std::printf("level floor: %zu stances held to their floor's height, %zu level(s)\n",
              track.floor_updates, track.floor_levels);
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

// Without --out: a folder named after the log in the current folder. Inputs are never written
// next to (their folder may be read-only shared data, or a recording the user keeps as it is).
std::filesystem::path default_out_folder(const std::filesystem::path& log_path) {
  std::filesystem::path name = log_path.lexically_normal();
  if (!name.has_filename()) name = name.parent_path();  // a folder given as "recording/"
  name = name.filename();
  if (name.extension() == ".gz" || name.extension() == ".zip") name = name.stem();
  if (name.has_extension()) name = name.stem();
  if (name.empty() || name == "." || name == "..") name = "log";
  return std::filesystem::path(".") / (name.string() + ".divenav");
}

int run_process(const ProcessOptions& o) {
  const std::filesystem::path& log_path = o.log;
  const std::filesystem::path out =
      o.out ? std::filesystem::path(*o.out) : default_out_folder(log_path);
  const ProcessSettings settings = settings_from(o);
  StepTimes times;
  times.begin("reading the log");
  const MergedLog merged = merge_inputs(o);
  // Each progress report names the stage that starts; "done" ends the last one.
  const ProcessResult result =
      process_log(merged.log, settings, [&](double, const std::string& stage) {
        if (stage == "done") {
          times.end();
        } else {
          times.begin(stage);
        }
      });
  times.begin("writing the outputs");
  std::filesystem::create_directories(out.empty() ? "." : out);
  write_track_csv(out / "track.csv", result.track);
  write_file_text(out / "summary.json", with_sources(summary_json(result.summary), merged.sources));
  if (result.headings) write_heading_comparison_csv(out / "headings.csv", *result.headings);
  write_device_routes(out, merged.device_routes);
  times.end();
  if (o.timings) times.print(std::cerr);
  if (!o.quiet) {
    std::cout << "processed " << log_path.string() << ": " << result.track.size() << " rows, "
              << fmt::format("{:.1f} s, {:.1f} m, max depth ", result.summary.duration_s,
                             result.summary.distance_m)
              << (std::isnan(result.summary.max_depth_m)
                      ? std::string("unknown")
                      : fmt::format("{:.2f} m", result.summary.max_depth_m))
              << " -> " << (out / "track.csv").string() << ", " << (out / "summary.json").string()
              << "\n";
    for (const auto& warning : result.summary.warnings) std::cout << "warning: " << warning << "\n";
    std::cout.flush();
    if (result.position.foot) print_foot_figures(*result.position.foot);
  }
  return 0;
}

const CommandRegistration kRegistration{
    "process", make_command("reconstruct the track of a log", declare, run_process)};

}  // namespace
}  // namespace divenav::cli
