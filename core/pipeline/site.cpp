#include "pipeline/site.hpp"

#include <algorithm>

#include "geo/earth_model.hpp"
#include "pipeline/log_metadata.hpp"

namespace divenav {

std::vector<LocalFix> Site::local_fixes() const {
  std::vector<LocalFix> out;
  if (!georeference) return out;
  for (const SurfaceFix& fix : fixes) {
    const Eigen::Vector3d enu = georeference->to_enu_m(fix.lat_deg, fix.lon_deg);
    out.push_back({fix.t_s, enu.head<2>(), fix.sigma_m});
  }
  return out;
}

namespace {

// `--declination`, else the World Magnetic Model's at the first fix (or the log's position
// metadata) on the log's date.
DeclinationChoice site_declination(const SensorLog& log, const Site& site,
                                   std::optional<double> given_deg) {
  DeclinationRequest request;
  request.given_deg = given_deg;
  request.has_magnetometer = log.has_mag();
  request.date_text = log.meta("date");
  if (!site.fixes.empty()) {
    request.site = LatLon{site.fixes.front().lat_deg, site.fixes.front().lon_deg};
  } else if (const auto lat = metadata_number(log, "latitude_deg"),
             lon = metadata_number(log, "longitude_deg");
             lat && lon) {
    request.site = LatLon{*lat, *lon};
  }
  return choose_declination(request);
}

}  // namespace

Site locate_site(const SensorLog& log, const std::vector<SurfaceFix>& extra_fixes,
                 std::optional<double> given_declination_deg) {
  Site site;
  site.fixes = log.fixes;
  site.fixes.insert(site.fixes.end(), extra_fixes.begin(), extra_fixes.end());
  std::sort(site.fixes.begin(), site.fixes.end(),
            [](const SurfaceFix& a, const SurfaceFix& b) { return a.t_s < b.t_s; });
  if (!site.fixes.empty()) {
    site.georeference.emplace(site.fixes.front().lat_deg, site.fixes.front().lon_deg);
    site.latitude_deg = site.fixes.front().lat_deg;
  } else {
    site.notes.not_estimated.push_back(
        "geographic position: no GPS fix, the track is in metres from the start only");
    if (const auto latitude = metadata_number(log, "latitude_deg")) {
      site.latitude_deg = *latitude;
    } else {
      site.notes.warnings.push_back(
          "site latitude unknown (no fix, no 'latitude_deg' metadata): normal gravity taken at "
          "45°");
    }
  }
  site.gravity_mps2 = normal_gravity_mps2(site.latitude_deg);
  site.declination = site_declination(log, site, given_declination_deg);
  site.notes.warnings.insert(site.notes.warnings.end(), site.declination.warnings.begin(),
                             site.declination.warnings.end());
  return site;
}

}  // namespace divenav
