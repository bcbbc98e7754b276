#pragma once
// Entry and exit: a sphere at each end of the track with a label ("Entry 0:00", "Exit 42:10").
#include <vtkNew.h>

#include "models/colour_scheme.hpp"
#include "scene/track_geometry.hpp"

class vtkActor;
class vtkBillboardTextActor3D;
class vtkRenderer;
class vtkSphereSource;

namespace divenav::ui {

class MarkerLayer {
 public:
  MarkerLayer();
  ~MarkerLayer();
  void add_to(vtkRenderer* scene);
  // Hidden for an empty geometry. `duration_s`: the exit label's clock.
  void set_geometry(const TrackGeometry& geometry, double duration_s);

 private:
  struct Marker {
    vtkNew<vtkSphereSource> sphere;
    vtkNew<vtkActor> actor;
    vtkNew<vtkBillboardTextActor3D> label;
  };
  void style(Marker& marker, Rgb colour);
  void place(Marker& marker, const Eigen::Vector3d& at, double radius_m, const std::string& text);

  Marker entry_;
  Marker exit_;
};

}  // namespace divenav::ui
