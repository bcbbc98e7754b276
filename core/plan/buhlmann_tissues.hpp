#pragma once
// Bühlmann ZHL-16C tissue tensions (nitrogen and helium, 16 compartments) and the ceiling they
// allow under gradient factors. Half-times and a/b coefficients are ZHL-16C as Subsurface's
// core/deco.cpp uses them (compartment 1 at 5 min, "1b"); the inspired pressure subtracts a water
// vapour pressure of 0.0627 bar (Bühlmann's value, respiratory quotient 1). Loading over a
// segment whose ambient pressure changes linearly is the Schreiner equation, exact for both a
// level stretch and a constant-rate ascent or descent.
#include <array>

#include "plan/breathing_gas.hpp"

namespace divenav {

constexpr int kCompartments = 16;
constexpr double kWaterVapourBar = 0.0627;
constexpr double kNitrogenInAir = 0.7902;

struct GradientFactors {
  double low = 1.0;   // fraction (0.30 for "GF 30"), applied at the anchor (first stop)
  double high = 1.0;  // fraction, applied at the surface
};

class BuhlmannTissues {
 public:
  // Saturated with air at the surface (no previous dive).
  explicit BuhlmannTissues(double surface_pressure_bar);

  // `duration_s` breathing `gas` while the ambient pressure goes linearly from `start_bar` to
  // `end_bar`.
  void expose(double start_bar, double end_bar, double duration_s, const BreathingGas& gas);

  // The shallowest ambient pressure every compartment tolerates with one gradient factor `gf`.
  [[nodiscard]] double ceiling_bar(double gf) const;
  // The same with the gradient factor varying linearly from gf.low at `anchor_bar` to gf.high
  // at `surface_bar` (Baker's gradient factors; the tolerated tension is interpolated linearly
  // in ambient pressure between the two points, as Subsurface's tissue_tolerance_calc does).
  [[nodiscard]] double ceiling_bar(const GradientFactors& gf, double anchor_bar,
                                   double surface_bar) const;

  [[nodiscard]] const std::array<double, kCompartments>& n2_bar() const { return n2_bar_; }
  [[nodiscard]] const std::array<double, kCompartments>& he_bar() const { return he_bar_; }

 private:
  struct Coefficients {
    double a = 0.0;
    double b = 0.0;
  };
  // The inert-gas-weighted a and b of compartment i.
  [[nodiscard]] Coefficients mixed(int i) const;

  std::array<double, kCompartments> n2_bar_{};
  std::array<double, kCompartments> he_bar_{};
};

}  // namespace divenav
