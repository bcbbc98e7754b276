#include "scene/cursor_layer.hpp"

#include <vtkActor.h>
#include <vtkAppendPolyData.h>
#include <vtkConeSource.h>
#include <vtkCubeSource.h>
#include <vtkLineSource.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkTransform.h>

#include <cmath>

#include "scene/vtk_helpers.hpp"

namespace divenav::ui {

namespace {

// 1 unit long, in the device frame.
vtkSmartPointer<vtkPolyData> make_device_glyph() {
  vtkNew<vtkCubeSource> body;
  body->SetXLength(0.7);
  body->SetYLength(0.4);
  body->SetZLength(0.12);
  body->SetCenter(-0.15, 0.0, 0.0);
  vtkNew<vtkConeSource> nose;
  nose->SetHeight(0.3);
  nose->SetRadius(0.2);
  nose->SetResolution(16);
  nose->SetCenter(0.35, 0.0, 0.0);
  nose->SetDirection(1.0, 0.0, 0.0);
  vtkNew<vtkAppendPolyData> glyph;
  glyph->AddInputConnection(body->GetOutputPort());
  glyph->AddInputConnection(nose->GetOutputPort());
  glyph->Update();
  vtkSmartPointer<vtkPolyData> result = glyph->GetOutput();
  return result;
}

}  // namespace

CursorLayer::CursorLayer() {
  glyph_mapper_->SetInputData(make_device_glyph());
  glyph_->SetMapper(glyph_mapper_);
  set_colour(glyph_->GetProperty(), cursor_colour());
  glyph_->GetProperty()->SetAmbient(0.3);
  vtkNew<vtkPolyDataMapper> stalk_mapper;
  stalk_mapper->SetInputConnection(stalk_source_->GetOutputPort());
  stalk_->SetMapper(stalk_mapper);
  set_colour(stalk_->GetProperty(), cursor_colour());
  stalk_->GetProperty()->SetLineStipplePattern(0xF0F0);
  stalk_->GetProperty()->SetLighting(false);
}

CursorLayer::~CursorLayer() = default;

void CursorLayer::add_to(vtkRenderer* scene) {
  scene->AddActor(glyph_);
  scene->AddActor(stalk_);
}

void CursorLayer::set_visible(bool visible) {
  glyph_->SetVisibility(visible);
  stalk_->SetVisibility(visible);
}

void CursorLayer::place(const Eigen::Vector3d& at, const Eigen::Quaterniond& device_to_enu,
                        double size_m) {
  const Eigen::AngleAxisd rotation(device_to_enu.normalized());
  vtkNew<vtkTransform> transform;
  transform->Translate(at.x(), at.y(), at.z());
  transform->RotateWXYZ(rotation.angle() * 180.0 / M_PI, rotation.axis().x(), rotation.axis().y(),
                        rotation.axis().z());
  transform->Scale(size_m, size_m, size_m);
  glyph_->SetUserTransform(transform);
  stalk_source_->SetPoint1(at.x(), at.y(), at.z());
  stalk_source_->SetPoint2(at.x(), at.y(), 0.0);
}

}  // namespace divenav::ui
