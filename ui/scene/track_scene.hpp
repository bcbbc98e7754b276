#pragma once
// The 3-D track scene (VTK), independent of any widget: the window's 3-D view and the headless
// `divenav render` draw the same renderer. East-North-Up metres map to VTK x-y-z; depth is
// scaled by the exaggeration (the axes still label true metres). VTK types are forward-declared
// so that including this header does not pull VTK in.
#include <Eigen/Core>
#include <cstddef>
#include <memory>
#include <optional>
#include <string>

#include "track/track.hpp"

class vtkRenderer;

namespace divenav::ui {

enum class TrackColouring { mode, time, speed, uncertainty };
inline constexpr TrackColouring kAllColourings[] = {
    TrackColouring::mode, TrackColouring::time, TrackColouring::speed, TrackColouring::uncertainty};
// Legend title with unit, e.g. "Speed (m/s)".
[[nodiscard]] std::string colouring_title(TrackColouring colouring);
// Menu word, e.g. "speed"; and back (nullopt for an unknown word).
[[nodiscard]] std::string colouring_name(TrackColouring colouring);
[[nodiscard]] std::optional<TrackColouring> colouring_from_name(const std::string& name);

// A vertical exaggeration that makes a dive's depth span readable against its horizontal extent
// (1, 2, 3, 5, 10, 20, 30 or 50), for the first view of a track.
[[nodiscard]] double suggested_depth_exaggeration(const Track& track);

struct CameraPose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d focal_point = Eigen::Vector3d::Zero();
  Eigen::Vector3d view_up = Eigen::Vector3d::UnitZ();
};

class TrackScene {
 public:
  TrackScene();
  ~TrackScene();
  TrackScene(const TrackScene&) = delete;
  TrackScene& operator=(const TrackScene&) = delete;

  [[nodiscard]] vtkRenderer* renderer() const;

  // The track is shared, not copied (a 2-hour dive holds 720,000 samples).
  // `exaggeration` unset keeps the current one.
  void set_track(std::shared_ptr<const Track> track, std::optional<double> exaggeration = {});
  void set_colouring(TrackColouring colouring);
  void set_depth_exaggeration(double factor);
  void set_cursor_index(std::size_t index);
  [[nodiscard]] TrackColouring colouring() const;
  [[nodiscard]] double depth_exaggeration() const;

  // While interacting, draw the polyline simplified so that no dropped sample is more than
  // `tolerance_px` pixels away from what is drawn, at the current zoom and viewport height.
  void set_interactive(bool interactive, double tolerance_px = 1.0);
  [[nodiscard]] bool interactive() const;
  // A long track's still picture is simplified too, to a quarter of a pixel at the zoom and
  // viewport of each render (the same picture; a 2-hour track at every sample costs 220 ms a
  // frame on software GL, and every cursor move redraws it). Off: every sample is drawn.
  static constexpr std::size_t kSimplifyStillAbovePoints = 20000;
  static constexpr double kStillTolerance_px = 0.25;
  void set_simplify_still_picture(bool simplify);
  // Vertices of the track polyline that is drawn now (after the next render for a still one).
  [[nodiscard]] std::size_t drawn_point_count() const;

  // Looks at the whole track from the south-west, above the surface.
  void reset_camera();
  [[nodiscard]] CameraPose camera_pose() const;

  // The track sample nearest to a display position (pixels, origin bottom-left, as VTK counts),
  // within `radius_px`; nullopt when nothing is that close.
  [[nodiscard]] std::optional<std::size_t> pick(double x_px, double y_px,
                                                double radius_px = 12.0) const;
  // Where sample `index` appears (display pixels, origin bottom-left); nullopt when it is behind
  // the camera or there is no such sample.
  [[nodiscard]] std::optional<Eigen::Vector2d> display_position(std::size_t index) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace divenav::ui
