#pragma once
// The 3-D track scene (VTK), independent of any widget: the window's 3-D view and the headless
// `divenav render` draw the same renderers. East-North-Up metres map to VTK x-y-z; depth is
// scaled by the exaggeration (the axes still label true metres). The scene is made of one prop
// builder per layer (track line and legend, cursor glyph, entry/exit markers, surface and
// shadow, axes and depth ruler, caption frame); the geometry they draw is prepared off the GUI
// thread (track_geometry.hpp). VTK types are forward-declared so that including this header
// does not pull VTK in.
#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <memory>
#include <optional>
#include <string>

#include "scene/track_colouring.hpp"
#include "scene/track_geometry.hpp"
#include "track/track.hpp"

class vtkRenderer;
class vtkRenderWindow;

namespace divenav::ui {

struct CameraPose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d focal_point = Eigen::Vector3d::Zero();
  Eigen::Vector3d view_up = Eigen::Vector3d::UnitZ();
};

// The caption under which the 3-D picture is drawn: the exaggeration and why it was chosen.
[[nodiscard]] std::string depth_caption(const TrackGeometry& geometry);

class TrackScene {
 public:
  TrackScene();
  ~TrackScene();
  TrackScene(const TrackScene&) = delete;
  TrackScene& operator=(const TrackScene&) = delete;

  // The 3-D renderer (its camera is the scene's camera).
  [[nodiscard]] vtkRenderer* renderer() const;
  // Adds the scene's renderers (3-D, caption strip, legend column) to a window, and removes them.
  void attach(vtkRenderWindow* window);
  void detach(vtkRenderWindow* window);

  // The track is shared, not copied (a 2-hour dive holds 720,000 samples). With `geometry`
  // (prepared off the GUI thread for this track) nothing proportional to the track's length is
  // computed here; without, it is built for `exaggeration` (or the current one).
  void set_track(std::shared_ptr<const Track> track, std::optional<double> exaggeration = {});
  void set_track(std::shared_ptr<const Track> track, std::shared_ptr<const TrackGeometry> geometry);
  // A geometry of the current track at another exaggeration (see build_track_geometry).
  void set_geometry(std::shared_ptr<const TrackGeometry> geometry);
  [[nodiscard]] const std::shared_ptr<const TrackGeometry>& geometry() const;
  void set_colouring(TrackColouring colouring);
  // Builds the geometry on this thread: for short tracks and tests; the window builds it in the
  // background and calls set_geometry.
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
  static constexpr std::size_t kSimplifyStillAbovePoints = ui::kSimplifyStillAbovePoints;
  static constexpr double kStillTolerance_px = ui::kStillTolerance_px;
  void set_simplify_still_picture(bool simplify);
  // Vertices of the track polyline that is drawn now (after the next render for a still one).
  [[nodiscard]] std::size_t drawn_point_count() const;

  // Looks at the whole track from the south-west, above the surface.
  void reset_camera();
  [[nodiscard]] CameraPose camera_pose() const;

  // The caption strip's and legend column's renderers, and the caption's text box (pixels of
  // its strip: x min, x max, y min, y max) at the last render, e.g. to check that it fits.
  [[nodiscard]] vtkRenderer* caption_renderer() const;
  [[nodiscard]] vtkRenderer* legend_renderer() const;
  [[nodiscard]] std::array<double, 4> caption_box() const;

  // The track sample nearest to a display position (window pixels, origin bottom-left, as VTK
  // counts), within `radius_px`; nullopt when nothing is that close.
  [[nodiscard]] std::optional<std::size_t> pick(double x_px, double y_px,
                                                double radius_px = 12.0) const;
  // Where sample `index` appears (window pixels, origin bottom-left); nullopt when it is behind
  // the camera or there is no such sample.
  [[nodiscard]] std::optional<Eigen::Vector2d> display_position(std::size_t index) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace divenav::ui
