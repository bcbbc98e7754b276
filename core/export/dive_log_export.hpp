#pragma once
// A reconstructed track as a dive log for dive-log programs (docs/formats.md, "Exports"):
// Subsurface XML (version 3: the site at the entry point, GPS1/GPS2 extradata for the entry and
// the reconstructed exit, samples with depth, temperature and the reconstructed heading as
// bearing) and UDDF 3.2 (site geography, the entry and exit as two more sites, waypoints with
// divetime, depth, temperature in kelvin and heading). Both read back by DiveNav's own readers
// (core/formats). Without an origin the position parts are left out, never invented.
#include <string>

#include "export/track_export.hpp"

namespace divenav {

[[nodiscard]] std::string format_subsurface_xml(const Track& track,
                                                const TrackExportSettings& settings);
[[nodiscard]] std::string format_uddf(const Track& track, const TrackExportSettings& settings);

}  // namespace divenav
