#pragma once
// The sea surface as a translucent plane over the track's bounds, and the track's shadow on it
// (a depth cue: how far below the surface each part of the track is).
#include <vtkNew.h>

#include "scene/track_geometry.hpp"

class vtkActor;
class vtkPlaneSource;
class vtkPolyDataMapper;
class vtkRenderer;

namespace divenav::ui {

class SurfaceLayer {
 public:
  SurfaceLayer();
  ~SurfaceLayer();
  void add_to(vtkRenderer* scene);
  void set_geometry(const TrackGeometry& geometry);

 private:
  vtkNew<vtkPlaneSource> surface_;
  vtkNew<vtkActor> surface_actor_;
  vtkNew<vtkPolyDataMapper> shadow_mapper_;
  vtkNew<vtkActor> shadow_actor_;
};

}  // namespace divenav::ui
