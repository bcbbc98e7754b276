#include "plan/water_column.hpp"

#include "geo/earth_model.hpp"

namespace divenav {

double WaterColumn::bar_per_m() const {
  return density_kg_l * 1000.0 * kStandardGravity_mps2 * 1e-5;
}

double WaterColumn::pressure_bar(double depth_m) const {
  return surface_pressure_bar + bar_per_m() * depth_m;
}

double WaterColumn::depth_m(double pressure_bar) const {
  return (pressure_bar - surface_pressure_bar) / bar_per_m();
}

}  // namespace divenav
