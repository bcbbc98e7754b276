#include "sim/field_conditions.hpp"

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

namespace divenav {
namespace {

constexpr double kDefaultDuration_s = 2400.0;

struct Draw {
  std::mt19937_64 random;
  double uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(random);
  }
  double sign() { return uniform(0.0, 1.0) < 0.5 ? -1.0 : 1.0; }
  double signed_between(double lo, double hi) { return sign() * uniform(lo, hi); }
  Eigen::Vector3d unit_vector() {
    std::normal_distribution<double> normal(0.0, 1.0);
    Eigen::Vector3d v(normal(random), normal(random), normal(random));
    return v.normalized();
  }
};

// The field conditions: askew by up to 30° in yaw and 10° in pitch and roll.
void draw_askew(Draw& d, FieldConditions& c) {
  c.mount_ypr_deg = {d.signed_between(10.0, 30.0), d.signed_between(3.0, 10.0),
                     d.signed_between(3.0, 10.0)};
}

// Stride changing by 6–15 % over the dive; a current that turns and grows.
void draw_varying(Draw& d, FieldConditions& c, ModelFamily& family) {
  c.stride_change_fraction = d.signed_between(0.06, 0.15);
  c.current_turn_deg = d.signed_between(45.0, 120.0);
  c.current_growth_fraction = d.uniform(0.3, 1.0);
  const double direction = d.uniform(0.0, 2.0 * std::numbers::pi);
  family.start_current_en_mps =
      d.uniform(0.05, 0.12) * Eigen::Vector2d(std::sin(direction), std::cos(direction));
}

// Timestamps jittered by a fraction of the interval; 2–5 dropped stretches of 0.3–2 s, after the
// surface calibration and before the last minute.
void draw_gaps(Draw& d, FieldConditions& c, double duration_s) {
  c.jitter_fraction = d.uniform(0.1, 0.4);
  const int count = static_cast<int>(d.uniform(2.0, 6.0));
  for (int i = 0; i < count; ++i)
    c.dropouts.push_back({d.uniform(120.0, duration_s - 60.0), d.uniform(0.3, 2.0)});
}

// A 1–2.5 minute anomaly of 8–25 µT (a wreck) while under water.
void draw_anomaly(Draw& d, FieldConditions& c, double duration_s) {
  const double length_s = d.uniform(60.0, 150.0);
  const double start_s = d.uniform(0.25, 0.7) * duration_s;
  c.anomalies.push_back({start_s, length_s, d.uniform(8.0, 25.0) * d.unit_vector()});
}

void draw_drag_motion(FieldConditions& c) {
  c.motion = MotionFamily::drag;
  c.leg_stride_spread = 0.06;
  c.cadence_wander = 0.08;
}

// A slow diver: the standard dive's cadences (0.5–1.2 Hz on the legs) times 0.6–0.7.
void draw_slow_kick(Draw& d, FieldConditions& c) {
  c.cadence_factor = d.uniform(0.6, 0.7);
}

// Frog-kick bursts and a rocking surface (docs/simulator.md).
void draw_kick_glide(Draw& d, FieldConditions& c) {
  c.burst_technique = true;
  c.swell_tilt_deg = d.uniform(6.0, 14.0);
  c.swell_hz = d.uniform(0.1, 0.2);
  c.extra_surface_rest_s = d.uniform(30.0, 90.0);
}

}  // namespace

Eigen::Vector3d MagneticAnomaly::field_enu_uT(double t_s) const {
  const double s = (t_s - start_s) / duration_s;
  if (!(s > 0.0 && s < 1.0)) return Eigen::Vector3d::Zero();
  return peak_field_enu_uT * 0.5 * (1.0 - std::cos(2.0 * std::numbers::pi * s));
}

bool FieldConditions::removes(double t_s) const {
  for (const SampleDropout& d : dropouts) {
    if (t_s >= d.start_s && t_s < d.start_s + d.duration_s) return true;
  }
  return false;
}

std::vector<std::string> model_family_names() {
  return {"standard", "askew", "varying",    "gaps",       "anomaly",
          "field",    "drag",  "drag-field", "kick-glide", "slow-kick"};
}

std::string model_family_list() {
  std::string out;
  for (const std::string& name : model_family_names()) out += (out.empty() ? "" : ", ") + name;
  return out;
}

ModelFamily draw_model_family(const std::string& name, std::uint64_t seed, double duration_s) {
  const double duration = duration_s > 0.0 ? duration_s : kDefaultDuration_s;
  ModelFamily family;
  family.name = name;
  Draw d{std::mt19937_64(seed * 0x2545F4914F6CDD1DULL + 0xf1e1dULL)};
  FieldConditions& c = family.conditions;
  const bool field = name == "field" || name == "drag-field";
  if (name == "drag" || name == "drag-field") draw_drag_motion(c);
  if (field || name == "askew") draw_askew(d, c);
  if (field || name == "varying") draw_varying(d, c, family);
  if (field || name == "gaps") draw_gaps(d, c, duration);
  if (field || name == "anomaly") draw_anomaly(d, c, duration);
  if (name == "kick-glide") draw_kick_glide(d, c);
  if (name == "slow-kick") draw_slow_kick(d, c);
  const bool known = name == "standard" || name == "drag" || name == "askew" || name == "varying" ||
                     name == "gaps" || name == "anomaly" || name == "kick-glide" ||
                     name == "slow-kick" || field;
  if (!known)
    throw std::invalid_argument("unknown model family '" + name +
                                "' (known: " + model_family_list() + ")");
  return family;
}

}  // namespace divenav
