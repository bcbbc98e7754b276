#pragma once
// The device at the time cursor: a small box with a nose on its forward (+x) face, turned by the
// device-to-ENU quaternion, and a dashed stalk up to the surface to read its depth.
#include <vtkNew.h>

#include <Eigen/Geometry>

class vtkActor;
class vtkLineSource;
class vtkPolyDataMapper;
class vtkRenderer;

namespace divenav::ui {

class CursorLayer {
 public:
  CursorLayer();
  ~CursorLayer();
  void add_to(vtkRenderer* scene);
  void set_visible(bool visible);
  // `at`: scene position (depth already exaggerated); `size_m`: the glyph's length.
  void place(const Eigen::Vector3d& at, const Eigen::Quaterniond& device_to_enu, double size_m);

 private:
  vtkNew<vtkPolyDataMapper> glyph_mapper_;
  vtkNew<vtkActor> glyph_;
  vtkNew<vtkLineSource> stalk_source_;
  vtkNew<vtkActor> stalk_;
};

}  // namespace divenav::ui
