#pragma once
// Depth <-> absolute pressure in a water column: p = p_surface + rho g depth. Salt water defaults
// to 1.03 kg/L (Subsurface's planner default, salinity 10300 g/10 L), fresh water to 1.00 kg/L.
namespace divenav {

struct WaterColumn {
  double surface_pressure_bar = 1.01325;
  double density_kg_l = 1.03;

  [[nodiscard]] double pressure_bar(double depth_m) const;
  [[nodiscard]] double depth_m(double pressure_bar) const;
  // bar per metre of depth: rho g (g = 9.80665 m/s^2, standard gravity).
  [[nodiscard]] double bar_per_m() const;
};

constexpr double kAtmosphereBar = 1.01325;

}  // namespace divenav
