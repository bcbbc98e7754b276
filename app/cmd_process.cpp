// divenav process: reconstructs the track of a log (docs/formats.md for the outputs).
#include <cmath>
#include <filesystem>
#include <iostream>

#include <fmt/format.h>

#include "attitude/attitude_estimation.hpp"
#include "command_registry.hpp"
#include "io/file_text.hpp"
#include "io/log_reader.hpp"
#include "option_helpers.hpp"
#include "pipeline/process.hpp"
#include "track/heading_comparison_io.hpp"
#include "track/track_io.hpp"

namespace divenav::cli {
namespace {

struct ProcessOptions {
  std::filesystem::path log;
  std::optional<std::string> out;
  std::string platform = "diver";
  std::string water = "sea";
  std::optional<double> surface_pressure_hpa;
  std::optional<double> declination_deg;
  std::optional<std::string> stride;
  std::optional<std::string> current;
  std::vector<std::string> fixes;
  std::optional<std::string> attitude;
  bool headings = false;
  bool no_smoother = false;
  bool quiet = false;
};

void declare(CLI::App& app, ProcessOptions& o) {
  app.add_option("LOG", o.log, "the sensor log to reconstruct (docs/formats.md)")
      ->required()
      ->type_name("FILE");
  app.add_option("--out", o.out,
                 "folder for track.csv and summary.json (default: the log's folder)")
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
  app.add_flag("--no-smoother", o.no_smoother, "forward filter only (no backward smoothing pass)");
  app.add_flag("--quiet", o.quiet, "print nothing on success");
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
  if (o.surface_pressure_hpa) settings.surface_pressure_hpa = *o.surface_pressure_hpa;
  if (o.declination_deg) settings.declination_deg = *o.declination_deg;
  if (const auto& stride = o.stride) {
    const auto [value, sigma] = parse_pair(*stride, "stride");
    settings.dead_reckoning.stride_m = value;
    settings.dead_reckoning.stride_sigma_m = sigma > 0.0 ? sigma : 0.05 * value;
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

int run_process(const ProcessOptions& o) {
  const std::filesystem::path& log_path = o.log;
  const std::filesystem::path out = o.out.value_or((log_path.parent_path() / "").string());
  const ProcessSettings settings = settings_from(o);
  const SensorLog log = read_sensor_log(log_path);
  const ProcessResult result = process_log(log, settings);
  std::filesystem::create_directories(out.empty() ? "." : out);
  write_track_csv(out / "track.csv", result.track);
  write_file_text(out / "summary.json", summary_json(result.summary));
  if (result.headings) write_heading_comparison_csv(out / "headings.csv", *result.headings);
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
  }
  return 0;
}

const CommandRegistration kRegistration{
    "process", make_command("reconstruct the track of a log", declare, run_process)};

}  // namespace
}  // namespace divenav::cli
