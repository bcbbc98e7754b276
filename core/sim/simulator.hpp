#pragma once
// The sensor simulator: a scenario's ground truth sampled at the log rate (with timestamp
// jitter), measured by a seeded sensor model, written as a native log plus its truth.
// Everything is reproducible from (scenario, seed, grade, rate, duration).
#include <filesystem>
#include <string>
#include <vector>

#include "geo/earth_model.hpp"
#include "geo/georeference.hpp"
#include "io/sensor_log.hpp"
#include "sim/scenario.hpp"
#include "sim/sensor_model.hpp"

namespace divenav {

struct SimulationSettings {
  ScenarioSettings scenario;
  std::string grade = "mems-good";
  double rate_hz = 100.0;
  double site_lat_deg = 52.6291;  // the seed's example fix
  double site_lon_deg = 1.2923;
  // The site's geomagnetic field: the World Magnetic Model's on `date_year` when it can be found
  // (so that a log processed without --declination gets the same declination back), else this.
  MagneticField field{0.6, 66.9, 49.4};
  bool field_from_model = true;
  double date_year = 2026.0;  // written to the log as metadata "date"
  double surface_pressure_hpa = 1013.25;
  Water water = Water::sea;
  double fix_sigma_m = 3.0;  // 1σ per axis of the surface GPS fixes
  bool with_magnetometer = true;
  bool with_pressure = true;
};

struct SimulatedTruth {
  std::vector<TruthState> states;  // one per log row, at the row's timestamp
  LatLon origin;                   // true entry point (ENU origin)
  double stride_m = 0.0;
  Eigen::Vector3d current_enu_mps = Eigen::Vector3d::Zero();
};

struct Simulation {
  SimulationSettings settings;
  Scenario scenario;
  SensorLog log;
  SimulatedTruth truth;
  SensorGrade grade;
  DrawnSensorErrors errors;
  double gravity_mps2 = 0.0;
};

[[nodiscard]] Simulation simulate(const SimulationSettings& settings);
// The same for a scenario built elsewhere (e.g. a dive plan's rehearsal); settings.scenario
// then only gives the seed.
[[nodiscard]] Simulation simulate_scenario(const SimulationSettings& settings, Scenario scenario);

// DIR/log.csv (what the device would write), DIR/truth.csv (ground truth per row) and
// DIR/sensors.json (the error model and the errors drawn). Creates DIR.
void write_simulation(const std::filesystem::path& dir, const Simulation& simulation);

}  // namespace divenav
