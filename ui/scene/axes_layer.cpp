#include "scene/axes_layer.hpp"

#include <vtkActor.h>
#include <vtkBillboardTextActor3D.h>
#include <vtkCellArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "models/text_format.hpp"
#include "scene/vtk_helpers.hpp"

namespace divenav::ui {

namespace {

// Line segments, collected then handed to a mapper as one polydata.
struct Segments {
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  void add(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    const vtkIdType ids[2] = {points->InsertNextPoint(a.data()), points->InsertNextPoint(b.data())};
    lines->InsertNextCell(2, ids);
  }
  vtkSmartPointer<vtkPolyData> polydata() {
    auto out = vtkSmartPointer<vtkPolyData>::New();
    out->SetPoints(points);
    out->SetLines(lines);
    return out;
  }
};

// Round values strictly inside (low, high), a third of a step clear of both ends (the corners
// belong to the other axis and to the depth ruler).
std::vector<double> inner_ticks(double low, double high, double step) {
  std::vector<double> out;
  for (double v = std::ceil((low + step / 3) / step) * step; v < high - step / 3; v += step) {
    out.push_back(v);
  }
  return out;
}

}  // namespace

AxesLayer::AxesLayer() {
  grid_->SetMapper(grid_mapper_);
  grid_->GetProperty()->SetColor(0.66, 0.70, 0.75);
  grid_->GetProperty()->SetLighting(false);
  grid_->PickableOff();
  ruler_->SetMapper(ruler_mapper_);
  ruler_->GetProperty()->SetColor(0.35, 0.38, 0.42);
  ruler_->GetProperty()->SetLighting(false);
  ruler_->PickableOff();
}

AxesLayer::~AxesLayer() = default;

void AxesLayer::add_to(vtkRenderer* scene) {
  renderer_ = scene;
  scene->AddActor(grid_);
  scene->AddActor(ruler_);
}

void AxesLayer::clear_labels() {
  for (const auto& label : labels_) renderer_->RemoveActor(label);
  labels_.clear();
}

void AxesLayer::add_label(const Eigen::Vector3d& at, const std::string& text, int size_pt,
                          Side side, const int offset_px[2]) {
  vtkNew<vtkBillboardTextActor3D> label;
  label->SetPosition(at.x(), at.y(), at.z());
  label->SetInput(text.c_str());
  vtkTextProperty* property = label->GetTextProperty();
  set_text_style(property, size_pt);
  switch (side) {
    case Side::left:
      property->SetJustificationToRight();
      break;
    case Side::centred:
      property->SetJustificationToCentered();
      break;
    case Side::right:
      property->SetJustificationToLeft();
      break;
  }
  property->SetVerticalJustificationToCentered();
  label->SetDisplayOffset(offset_px[0], offset_px[1]);
  renderer_->AddActor(label);
  labels_.emplace_back(label);
}

void AxesLayer::set_geometry(const TrackGeometry& geometry) {
  clear_labels();
  const bool visible = !geometry.empty();
  grid_->SetVisibility(visible);
  ruler_->SetVisibility(visible);
  if (!visible) return;
  const auto& b = geometry.bounds;
  const double floor_z = b[4];
  const double step = nice_step(geometry.span_m / 4.0);
  const int decimals = step < 1.0 ? 1 : 0;
  Segments grid;
  // The floor's outline, then the grid on it.
  grid.add({b[0], b[2], floor_z}, {b[1], b[2], floor_z});
  grid.add({b[1], b[2], floor_z}, {b[1], b[3], floor_z});
  grid.add({b[1], b[3], floor_z}, {b[0], b[3], floor_z});
  grid.add({b[0], b[3], floor_z}, {b[0], b[2], floor_z});
  const int below[2] = {0, -14};
  const int beside[2] = {-8, 0};
  for (const double e : inner_ticks(b[0], b[1], step)) {
    grid.add({e, b[2], floor_z}, {e, b[3], floor_z});
    add_label({e, b[2], floor_z}, format_number(e, decimals) + " m E", 11, Side::centred, below);
  }
  for (const double n : inner_ticks(b[2], b[3], step)) {
    grid.add({b[0], n, floor_z}, {b[1], n, floor_z});
    add_label({b[0], n, floor_z}, format_number(n, decimals) + " m N", 11, Side::left, beside);
  }
  grid_mapper_->SetInputData(grid.polydata());

  // The depth ruler: true metres down the south-east edge, ticks pointing east.
  const double max_depth_m = -floor_z / geometry.exaggeration;
  const double depth_step_m = nice_step(max_depth_m / 4.0);
  const double tick_m = 0.015 * geometry.span_m;
  Segments ruler;
  ruler.add({b[1], b[2], 0.0}, {b[1], b[2], floor_z});
  const int right[2] = {6, 0};
  for (double depth_m = 0.0; depth_m <= max_depth_m + 1e-9; depth_m += depth_step_m) {
    const double z = -depth_m * geometry.exaggeration;
    ruler.add({b[1], b[2], z}, {b[1] + tick_m, b[2], z});
    add_label({b[1] + tick_m, b[2], z},
              depth_m == 0.0 ? std::string("surface")
                             : format_number(depth_m, depth_step_m < 1.0 ? 1 : 0) + " m",
              12, Side::right, right);
  }
  ruler_mapper_->SetInputData(ruler.polydata());
}

}  // namespace divenav::ui
