#pragma once
// The scene's rulers: a grid on the floor of the track's box (east and north, a few round steps,
// the floor's outline), labelled "100 m E" along the south edge and "200 m N" along the west
// edge, and a depth ruler on the south-east vertical edge labelled in true metres downwards
// (the depth may be drawn exaggerated). Few labels, none at the box's corners, so that they do
// not run into each other (VTK's cube axes label every tick it finds room for in 3-D, not on
// the screen, and their labels pile up on a short axis).
#include <vtkNew.h>
#include <vtkSmartPointer.h>

#include <vector>

#include "scene/track_geometry.hpp"

class vtkActor;
class vtkBillboardTextActor3D;
class vtkPolyDataMapper;
class vtkRenderer;

namespace divenav::ui {

class AxesLayer {
 public:
  AxesLayer();
  ~AxesLayer();
  void add_to(vtkRenderer* scene);
  void set_geometry(const TrackGeometry& geometry);

 private:
  // Which side of its point a label's text goes (below/above is the offset's business).
  enum class Side { left, centred, right };
  void add_label(const Eigen::Vector3d& at, const std::string& text, int size_pt, Side side,
                 const int offset_px[2]);
  void clear_labels();

  vtkRenderer* renderer_ = nullptr;
  vtkNew<vtkPolyDataMapper> grid_mapper_;
  vtkNew<vtkActor> grid_;
  vtkNew<vtkPolyDataMapper> ruler_mapper_;
  vtkNew<vtkActor> ruler_;
  std::vector<vtkSmartPointer<vtkBillboardTextActor3D>> labels_;
};

}  // namespace divenav::ui
