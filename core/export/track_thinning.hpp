#pragma once
// The rows an export keeps: the first sample at or after each multiple of `every_s` since the
// start (a grid, so jittery timestamps do not stretch the spacing), and the last; every row for
// every_s = 0.
#include <cstddef>
#include <vector>

#include "track/track.hpp"

namespace divenav {

[[nodiscard]] std::vector<std::size_t> thinned_rows(const Track& track, double every_s);

}  // namespace divenav
