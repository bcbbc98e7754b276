#pragma once
// Field conditions and model families (issue 15): what real dives bring and the plain `dive`
// scenario does not exercise — the device strapped askew, a stride that changes over the dive, a
// current that turns and grows, jittered timestamps with dropped stretches, a magnetic anomaly
// near a wreck — and a physically different motion model (quadratic drag with coasting glides,
// cadence and stride varying leg to leg and within a leg). A family draws its conditions from
// the seed, so that estimators can be tuned on some families and seeds and reported on others.
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace divenav {

struct SampleDropout {
  double start_s = 0.0;
  double duration_s = 0.0;  // no samples in [start, start + duration)
};

// A field added to the Earth's, raised-cosine in time over its duration (a wreck passed by).
struct MagneticAnomaly {
  double start_s = 0.0;
  double duration_s = 0.0;
  Eigen::Vector3d peak_field_enu_uT = Eigen::Vector3d::Zero();
  [[nodiscard]] Eigen::Vector3d field_enu_uT(double t_s) const;
};

enum class MotionFamily {
  standard,  // first-order speed lag, stride fixed per dive (docs/simulator.md)
  drag,      // quadratic drag, thrust per kick, coasting glides; stride and cadence vary
};

struct FieldConditions {
  // The device's mounting on the diver: yaw, pitch, roll (deg) of the device against the body
  // (+x along the swim direction when all are zero).
  Eigen::Vector3d mount_ypr_deg = Eigen::Vector3d::Zero();
  double stride_change_fraction = 0.0;   // stride at the end of the dive over its start, − 1
  double current_turn_deg = 0.0;         // the current's direction turns by this over the dive
  double current_growth_fraction = 0.0;  // its speed at the end over its start, − 1
  double jitter_fraction = 0.0;          // timestamps jittered ± this fraction of the interval
  std::vector<SampleDropout> dropouts;
  std::vector<MagneticAnomaly> anomalies;
  MotionFamily motion = MotionFamily::standard;
  double leg_stride_spread = 0.0;  // drag family: 1σ of a leg's stride factor
  double cadence_wander = 0.0;     // drag family: within-leg cadence wander, fraction
  // kick-glide family: legs swum as bursts of a few kicks, each followed by a short glide (the
  // frog-kick technique), and surface rests that the swell rocks and that last longer.
  bool burst_technique = false;
  double swell_tilt_deg = 0.0;  // amplitude of the swell's pitch and roll at the surface
  double swell_hz = 0.0;
  double extra_surface_rest_s = 0.0;  // added to the rests after the calibration and at the end
  // slow-kick family: every kick segment's cadence times this (a slow, relaxed diver).
  double cadence_factor = 1.0;

  [[nodiscard]] bool removes(double t_s) const;  // inside a dropout
};

// "standard", "askew", "varying", "gaps", "anomaly", "field" (all field conditions at once),
// "drag" (the other motion model), "drag-field" (the other motion model in field conditions),
// "kick-glide" (another swimming technique, swell at the surface), "slow-kick" (cadences of
// 0.3–0.8 Hz).
[[nodiscard]] std::vector<std::string> model_family_names();
[[nodiscard]] std::string model_family_list();  // the names above, comma separated

struct ModelFamily {
  std::string name;
  FieldConditions conditions;
  // The current the family's dives start with when none is given (its current turns and grows).
  Eigen::Vector2d start_current_en_mps = Eigen::Vector2d::Zero();
};

// The family's conditions drawn from `seed` for a dive of `duration_s` (0: the default 2400 s).
// Throws std::invalid_argument for an unknown name.
[[nodiscard]] ModelFamily draw_model_family(const std::string& name, std::uint64_t seed,
                                            double duration_s);

}  // namespace divenav
