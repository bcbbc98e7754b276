#include "plan/buhlmann_tissues.hpp"

#include <algorithm>
#include <cmath>

namespace divenav {
namespace {

// ZHL-16C (Bühlmann & Völlm, "Tauchmedizin", 2002), compartment 1 with the 5-min half-time.
constexpr std::array<double, kCompartments> kN2HalfTime_min{
    5.0,   8.0,   12.5,  18.5,  27.0,  38.3,  54.3,  77.0,
    109.0, 146.0, 187.0, 239.0, 305.0, 390.0, 498.0, 635.0};
constexpr std::array<double, kCompartments> kN2A{1.1696, 1.0,   0.8618, 0.7562, 0.62,   0.5043,
                                                 0.441,  0.4,   0.375,  0.35,   0.3295, 0.3065,
                                                 0.2835, 0.261, 0.248,  0.2327};
constexpr std::array<double, kCompartments> kN2B{0.5578, 0.6514, 0.7222, 0.7825, 0.8126, 0.8434,
                                                 0.8693, 0.8910, 0.9092, 0.9222, 0.9319, 0.9403,
                                                 0.9477, 0.9544, 0.9602, 0.9653};
constexpr std::array<double, kCompartments> kHeHalfTime_min{
    1.88,  3.02,  4.72,  6.99,  10.21,  14.48,  20.53,  29.11,
    41.20, 55.19, 70.69, 90.34, 115.29, 147.42, 188.24, 240.03};
constexpr std::array<double, kCompartments> kHeA{1.6189, 1.383,  1.1919, 1.0458, 0.922,  0.8205,
                                                 0.7305, 0.6502, 0.595,  0.5545, 0.5333, 0.5189,
                                                 0.5181, 0.5176, 0.5172, 0.5119};
constexpr std::array<double, kCompartments> kHeB{0.4770, 0.5747, 0.6527, 0.7223, 0.7582, 0.7957,
                                                 0.8279, 0.8553, 0.8757, 0.8903, 0.8997, 0.9073,
                                                 0.9122, 0.9171, 0.9217, 0.9267};

// Schreiner: tension after t of a compartment with rate constant k, starting at p0, breathing an
// inspired pressure that starts at pi0 and changes at rate r (bar/s).
double schreiner(double p0, double pi0, double r, double k, double t) {
  return pi0 + r * (t - 1.0 / k) - (pi0 - p0 - r / k) * std::exp(-k * t);
}

}  // namespace

BuhlmannTissues::BuhlmannTissues(double surface_pressure_bar) {
  n2_bar_.fill((surface_pressure_bar - kWaterVapourBar) * kNitrogenInAir);
  he_bar_.fill(0.0);
}

void BuhlmannTissues::expose(double start_bar, double end_bar, double duration_s,
                             const BreathingGas& gas) {
  if (!(duration_s > 0.0)) return;
  const double rate_bar_s = (end_bar - start_bar) / duration_s;
  const double inspired0 = std::max(0.0, start_bar - kWaterVapourBar);
  for (int i = 0; i < kCompartments; ++i) {
    const double k_n2 = std::log(2.0) / (kN2HalfTime_min[i] * 60.0);
    const double k_he = std::log(2.0) / (kHeHalfTime_min[i] * 60.0);
    n2_bar_[i] =
        schreiner(n2_bar_[i], inspired0 * gas.n2(), rate_bar_s * gas.n2(), k_n2, duration_s);
    he_bar_[i] = schreiner(he_bar_[i], inspired0 * gas.he, rate_bar_s * gas.he, k_he, duration_s);
  }
}

BuhlmannTissues::Coefficients BuhlmannTissues::mixed(int i) const {
  const double total = n2_bar_[i] + he_bar_[i];
  if (total <= 0.0) return {kN2A[i], kN2B[i]};
  return {(kN2A[i] * n2_bar_[i] + kHeA[i] * he_bar_[i]) / total,
          (kN2B[i] * n2_bar_[i] + kHeB[i] * he_bar_[i]) / total};
}

double BuhlmannTissues::ceiling_bar(double gf) const {
  // Tolerated tension at ambient p: p + gf (a + p/b - p); solved for p.
  double ceiling = 0.0;
  for (int i = 0; i < kCompartments; ++i) {
    const auto [a, b] = mixed(i);
    const double tension = n2_bar_[i] + he_bar_[i];
    ceiling = std::max(ceiling, (tension - gf * a) * b / (gf + b * (1.0 - gf)));
  }
  return ceiling;
}

double BuhlmannTissues::ceiling_bar(const GradientFactors& gf, double anchor_bar,
                                    double surface_bar) const {
  if (!(anchor_bar > surface_bar)) return ceiling_bar(gf.high);
  double ceiling = 0.0;
  for (int i = 0; i < kCompartments; ++i) {
    const auto [a, b] = mixed(i);
    const double tension = n2_bar_[i] + he_bar_[i];
    // Tolerated tensions at the surface (GF high) and at the anchor (GF low); the line between.
    const double at_surface = surface_bar + gf.high * (a + surface_bar / b - surface_bar);
    const double at_anchor = anchor_bar + gf.low * (a + anchor_bar / b - anchor_bar);
    const double slope = (at_anchor - at_surface) / (anchor_bar - surface_bar);
    if (!(slope > 0.0)) {
      ceiling = std::max(ceiling, (tension - gf.high * a) * b / (gf.high + b * (1.0 - gf.high)));
      continue;
    }
    ceiling = std::max(ceiling, surface_bar + (tension - at_surface) / slope);
  }
  return ceiling;
}

}  // namespace divenav
