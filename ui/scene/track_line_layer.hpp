#pragma once
// The track polyline coloured by the chosen variable, with its legend. A long track is drawn
// at a level of detail bound to the screen: while the camera moves, simplified to
// `tolerance_px`; still, to a quarter pixel at each render's zoom. The full polyline is only
// built when it is drawn (short tracks, or simplification switched off).
#include <vtkNew.h>

#include <cstddef>
#include <memory>

#include "scene/track_geometry.hpp"

class vtkActor;
class vtkLookupTable;
class vtkPolyDataMapper;
class vtkRenderer;
class vtkScalarBarActor;

namespace divenav::ui {

class TrackLineLayer {
 public:
  TrackLineLayer();
  ~TrackLineLayer();
  // The line goes in the 3-D renderer, the legend in the overlay.
  void add_to(vtkRenderer* scene, vtkRenderer* overlay);

  void set_geometry(std::shared_ptr<const TrackGeometry> geometry);
  void set_colouring(TrackColouring colouring);
  [[nodiscard]] TrackColouring colouring() const { return colouring_; }
  // `world_per_px`: metres per pixel at the focal point for the current camera and viewport.
  void set_interactive(bool interactive, double tolerance_m);
  [[nodiscard]] bool interactive() const { return interactive_; }
  void set_simplify_still_picture(bool simplify);
  // Before each render: the still picture's level of detail follows the zoom.
  void refresh_still_lod(double world_per_px);
  [[nodiscard]] std::size_t drawn_point_count() const;

 private:
  [[nodiscard]] bool still_simplified() const;
  void update_visibility();
  void rebuild_lookup_table();
  void rebuild_lod(double tolerance_m);
  void build_full_line();

  std::shared_ptr<const TrackGeometry> geometry_;
  TrackColouring colouring_ = TrackColouring::mode;
  bool interactive_ = false;
  bool simplify_still_ = true;
  bool full_built_ = false;
  double lod_tolerance_m_ = 0.0;  // what the simplified line was built for (0: none yet)
  std::size_t lod_count_ = 0;
  vtkNew<vtkPolyDataMapper> full_mapper_;
  vtkNew<vtkActor> full_actor_;
  vtkNew<vtkPolyDataMapper> lod_mapper_;
  vtkNew<vtkActor> lod_actor_;
  vtkNew<vtkLookupTable> lut_;
  vtkNew<vtkScalarBarActor> legend_;
};

}  // namespace divenav::ui
