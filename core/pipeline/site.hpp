#pragma once
// Where the dive happened, from the log's surface fixes (and the caller's): the local ENU frame
// (origin at the first fix), the site latitude and its normal gravity. Without a fix the
// latitude comes from the `latitude_deg` metadata, else 45° is assumed and said so. The site also
// decides the magnetic declination: the one given, else the World Magnetic Model's there
// (geo/site_declination).
#include <optional>
#include <vector>

#include "geo/georeference.hpp"
#include "geo/site_declination.hpp"
#include "io/sensor_log.hpp"
#include "pipeline/stage_notes.hpp"
#include "position/diver_dead_reckoning.hpp"

namespace divenav {

struct Site {
  std::vector<SurfaceFix> fixes;  // the log's and the caller's, sorted by time
  std::optional<Georeference> georeference;
  double latitude_deg = 45.0;
  double gravity_mps2 = 0.0;  // normal gravity at latitude_deg
  DeclinationChoice declination;  // applied to every compass heading
  StageNotes notes;

  // The fixes in the local frame (empty without a georeference).
  [[nodiscard]] std::vector<LocalFix> local_fixes() const;
};

[[nodiscard]] Site locate_site(const SensorLog& log, const std::vector<SurfaceFix>& extra_fixes,
                               std::optional<double> given_declination_deg);

}  // namespace divenav
