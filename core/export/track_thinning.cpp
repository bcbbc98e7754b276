#include "export/track_thinning.hpp"

namespace divenav {

std::vector<std::size_t> thinned_rows(const Track& track, double every_s) {
  std::vector<std::size_t> rows;
  double next_t = track.size() ? track.t_s.front() : 0.0;
  for (std::size_t i = 0; i < track.size(); ++i) {
    if (track.t_s[i] < next_t && i + 1 != track.size()) continue;
    if (every_s > 0.0) {
      while (next_t <= track.t_s[i]) next_t += every_s;
    }
    rows.push_back(i);
  }
  return rows;
}

}  // namespace divenav
