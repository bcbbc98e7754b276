#pragma once
// What the 3-D track is coloured by, and the numbers behind the colours: one value per sample
// and a legend range with round ends. Qt-free and VTK-free, so the load job can compute them.
#include <optional>
#include <string>
#include <vector>

#include "modes/motion_mode.hpp"
#include "track/track.hpp"

namespace divenav::ui {

enum class TrackColouring { mode, time, speed, uncertainty };
inline constexpr TrackColouring kAllColourings[] = {
    TrackColouring::mode, TrackColouring::time, TrackColouring::speed, TrackColouring::uncertainty};
// Legend title with unit, e.g. "Speed (m/s)".
[[nodiscard]] std::string colouring_title(TrackColouring colouring);
// Menu word, e.g. "speed"; and back (nullopt for an unknown word).
[[nodiscard]] std::string colouring_name(TrackColouring colouring);
[[nodiscard]] std::optional<TrackColouring> colouring_from_name(const std::string& name);

// One value per sample: the mode as a number, minutes since the start, speed (m/s), or the
// 95% ellipse's semi-major axis (m); NaN where unknown.
[[nodiscard]] std::vector<double> colour_values(const Track& track, TrackColouring colouring);

// A continuous legend's range, rounded to steps (0, 10, 20 m rather than 3.67, 14.0, 24.3).
struct ColourRange {
  double low = 0.0;
  double high = 1.0;
  double step = 0.2;
};
[[nodiscard]] ColourRange rounded_colour_range(const std::vector<double>& values);

// The modes present in the track, in the legend's order (kick, glide, rest, unknown).
[[nodiscard]] std::vector<MotionMode> modes_present(const Track& track);

// A vertical exaggeration that makes a dive's depth span readable against its horizontal extent
// (1, 2, 3, 5, 10, 20, 30 or 50), for the first view of a track.
[[nodiscard]] double suggested_depth_exaggeration(const Track& track);

}  // namespace divenav::ui
