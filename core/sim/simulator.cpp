#include "sim/simulator.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <random>
#include <stdexcept>

#include "geo/geomagnetic_model.hpp"
#include "io/file_text.hpp"
#include "io/log_writer.hpp"
#include "sim/truth_io.hpp"

namespace divenav {
namespace {

// The log's sample instants: nominal rate, jittered, with the field conditions' dropouts removed.
std::vector<double> sample_instants(double duration_s, double rate_hz, double jitter_s,
                                    const FieldConditions& field, std::mt19937_64& random) {
  const auto rows = static_cast<std::size_t>(std::floor(duration_s * rate_hz)) + 1;
  std::uniform_real_distribution<double> jitter(-jitter_s, jitter_s);
  std::vector<double> instants(rows);
  for (std::size_t j = 0; j < rows; ++j) {
    const double nominal = static_cast<double>(j) / rate_hz;
    const double shifted = jitter_s > 0.0 && j > 0 ? nominal + jitter(random) : nominal;
    // Round to the 10 µs the log writer keeps, so truth and log rows share the same instant.
    instants[j] = std::round(std::clamp(shifted, 0.0, duration_s) * 1e5) / 1e5;
  }
  std::erase_if(instants, [&field](double t) { return field.removes(t); });
  return instants;
}

// Thermocline: warm at the surface, cooler below about 10 m.
double water_temperature_c(double depth_m) {
  return 18.0 - 6.0 * (1.0 - std::exp(-depth_m / 10.0));
}

void add_fixes(Simulation& sim, std::mt19937_64& random) {
  const Georeference site(sim.settings.site_lat_deg, sim.settings.site_lon_deg);
  std::normal_distribution<double> error(0.0, sim.settings.fix_sigma_m);
  for (const double fix_time_s : sim.scenario.fix_times_s) {
    const TruthState state = truth_at(sim.scenario.path, fix_time_s);
    const LatLon measured = site.to_lat_lon(state.position_enu_m.x() + error(random),
                                            state.position_enu_m.y() + error(random));
    sim.log.fixes.push_back(
        {fix_time_s, measured.lat_deg, measured.lon_deg, sim.settings.fix_sigma_m});
  }
}

void measure_rows(Simulation& sim, const std::vector<double>& instants, SensorModel& sensors) {
  const Eigen::Vector3d field_enu = field_enu_uT(sim.settings.field);
  const double density = water_density_kgpm3(sim.settings.water);
  const auto pressure_every = static_cast<std::size_t>(
      std::max(1.0, std::round(sim.settings.rate_hz / sim.grade.pressure_rate_hz)));
  std::normal_distribution<double> temperature_noise(0.0, 0.05);
  std::mt19937_64 temperature_random(sim.settings.scenario.seed ^ 0x7e3aULL);
  double previous_t = instants.front();
  for (std::size_t j = 0; j < instants.size(); ++j) {
    const TruthState state = truth_at(sim.scenario.path, instants[j]);
    const Eigen::Matrix3d enu_to_device = state.device_to_enu.conjugate().toRotationMatrix();
    const Eigen::Vector3d specific_force =
        enu_to_device * (state.accel_enu_mps2 + Eigen::Vector3d(0, 0, sim.gravity_mps2));
    const double dt = instants[j] - previous_t;
    previous_t = instants[j];
    sim.log.t_s.push_back(instants[j]);
    Eigen::Vector3d field_here_enu = field_enu;
    for (const MagneticAnomaly& anomaly : sim.settings.scenario.field.anomalies) {
      field_here_enu += anomaly.field_enu_uT(instants[j]);
    }
    sim.log.accel_mps2.push_back(sensors.accel(specific_force, dt));
    sim.log.gyro_radps.push_back(sensors.gyro(state.body_rate_radps, dt));
    if (sim.settings.with_magnetometer)
      sim.log.mag_uT.push_back(sensors.mag(enu_to_device * field_here_enu));
    if (sim.settings.with_pressure) {
      const bool sampled = j % pressure_every == 0;
      const double depth_m = -state.position_enu_m.z();
      const double pressure =
          sim.settings.surface_pressure_hpa + density * sim.gravity_mps2 * depth_m / 100.0;
      sim.log.pressure_hpa.push_back(sampled ? sensors.pressure(pressure) : NAN);
      sim.log.temp_c.push_back(sampled ? water_temperature_c(std::max(0.0, depth_m)) +
                                             temperature_noise(temperature_random)
                                       : NAN);
    }
    sim.truth.states.push_back(state);
  }
}

}  // namespace

Simulation simulate(const SimulationSettings& settings) {
  return simulate_scenario(settings, make_scenario(settings.scenario));
}

Simulation simulate_scenario(const SimulationSettings& settings, Scenario scenario) {
  if (!(settings.rate_hz >= 1.0 && settings.rate_hz <= 2000.0)) {
    throw std::invalid_argument("sample rate must be between 1 and 2000 Hz");
  }
  Simulation sim;
  sim.settings = settings;
  if (settings.field_from_model && find_magnetic_model()) {
    sim.settings.field =
        site_field(settings.site_lat_deg, settings.site_lon_deg, 0.0, settings.date_year).field;
  }
  sim.grade = sensor_grade(settings.grade);
  sim.scenario = std::move(scenario);
  sim.gravity_mps2 = normal_gravity_mps2(settings.site_lat_deg);
  std::mt19937_64 random(settings.scenario.seed * 0x9E3779B97F4A7C15ULL + 17);
  SensorModel sensors(sim.grade, settings.rate_hz, random());
  const double jitter_s = std::max(sim.grade.timestamp_jitter_s,
                                   settings.scenario.field.jitter_fraction / settings.rate_hz);
  const auto instants = sample_instants(sim.scenario.path.duration_s(), settings.rate_hz, jitter_s,
                                        settings.scenario.field, random);
  sim.log.source = "simulated";
  sim.log.device = "DiveNav simulator, " + sim.grade.name + " grade";
  sim.log.metadata = sim.scenario.log_metadata;
  sim.log.metadata["sample_rate_hz"] = std::to_string(settings.rate_hz);
  sim.log.metadata["water"] = settings.water == Water::sea ? "sea" : "fresh";
  sim.log.metadata["latitude_deg"] = std::to_string(settings.site_lat_deg);
  sim.log.metadata["longitude_deg"] = std::to_string(settings.site_lon_deg);
  sim.log.metadata["date"] = std::to_string(settings.date_year);
  sim.log.metadata["sample_timing"] = "instantaneous";  // each sample is the value at its instant
  measure_rows(sim, instants, sensors);
  if (sim.scenario.platform == "diver") add_fixes(sim, random);
  sim.errors = sensors.drawn();
  sim.truth.origin = {settings.site_lat_deg, settings.site_lon_deg};
  sim.truth.stride_m = sim.scenario.stride_m;
  sim.truth.current_enu_mps = sim.scenario.current_enu_mps;
  return sim;
}

namespace {

nlohmann::json to_json(const Eigen::MatrixXd& matrix) {
  nlohmann::json rows = nlohmann::json::array();
  for (Eigen::Index i = 0; i < matrix.rows(); ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index j = 0; j < matrix.cols(); ++j) row.push_back(matrix(i, j));
    rows.push_back(row.size() == 1 ? row[0] : row);
  }
  return rows;
}

nlohmann::json errors_json(const InertialSensorErrors& errors) {
  return {{"noise_density", errors.noise_density},
          {"bias_sigma", errors.bias_sigma},
          {"bias_walk_density", errors.bias_walk_density},
          {"scale_sigma", errors.scale_sigma},
          {"misalignment_sigma_rad", errors.misalignment_sigma_rad}};
}

nlohmann::json field_json(const FieldConditions& field) {
  nlohmann::json dropouts = nlohmann::json::array();
  for (const SampleDropout& d : field.dropouts)
    dropouts.push_back({{"start_s", d.start_s}, {"duration_s", d.duration_s}});
  nlohmann::json anomalies = nlohmann::json::array();
  for (const MagneticAnomaly& a : field.anomalies) {
    anomalies.push_back({{"start_s", a.start_s},
                         {"duration_s", a.duration_s},
                         {"peak_field_enu_uT", to_json(a.peak_field_enu_uT)}});
  }
  return {{"motion", field.motion == MotionFamily::drag ? "drag" : "standard"},
          {"mount_yaw_pitch_roll_deg", to_json(field.mount_ypr_deg)},
          {"stride_change_fraction", field.stride_change_fraction},
          {"current_turn_deg", field.current_turn_deg},
          {"current_growth_fraction", field.current_growth_fraction},
          {"jitter_fraction", field.jitter_fraction},
          {"dropouts", dropouts},
          {"anomalies", anomalies}};
}

std::string sensors_json(const Simulation& sim) {
  const SensorGrade& g = sim.grade;
  nlohmann::json json = {
      {"grade", g.name},
      {"rate_hz", sim.settings.rate_hz},
      {"accel", errors_json(g.accel)},
      {"gyro", errors_json(g.gyro)},
      {"units",
       "accel m/s^2 (density m/s^2/sqrt(Hz), walk m/s^2/sqrt(s)); gyro rad/s; mag uT; hPa"},
      {"mag_noise_uT", g.mag_noise_uT},
      {"pressure_noise_hpa", g.pressure_noise_hpa},
      {"pressure_quantum_hpa", g.pressure_quantum_hpa},
      {"pressure_rate_hz", g.pressure_rate_hz},
      {"timestamp_jitter_s", g.timestamp_jitter_s},
      {"drawn",
       {{"accel_matrix", to_json(sim.errors.accel_matrix)},
        {"accel_bias_mps2", to_json(sim.errors.accel_bias_mps2)},
        {"gyro_matrix", to_json(sim.errors.gyro_matrix)},
        {"gyro_bias_radps", to_json(sim.errors.gyro_bias_radps)},
        {"mag_soft_iron", to_json(sim.errors.mag_soft_iron)},
        {"mag_hard_iron_uT", to_json(sim.errors.mag_hard_iron_uT)}}},
      {"site",
       {{"lat_deg", sim.settings.site_lat_deg},
        {"lon_deg", sim.settings.site_lon_deg},
        {"gravity_mps2", sim.gravity_mps2},
        {"declination_deg", sim.settings.field.declination_deg},
        {"inclination_deg", sim.settings.field.inclination_deg},
        {"intensity_uT", sim.settings.field.intensity_uT},
        {"surface_pressure_hpa", sim.settings.surface_pressure_hpa},
        {"water_density_kgpm3", water_density_kgpm3(sim.settings.water)}}},
      {"field_conditions", field_json(sim.settings.scenario.field)}};
  return json.dump(2) + "\n";
}

}  // namespace

void write_simulation(const std::filesystem::path& dir, const Simulation& simulation) {
  std::filesystem::create_directories(dir);
  write_sensor_log(dir / "log.csv", simulation.log);
  write_truth_csv(dir / "truth.csv", simulation);
  write_file_text(dir / "sensors.json", sensors_json(simulation));
}

}  // namespace divenav
