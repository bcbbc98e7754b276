#include "scene/surface_layer.hpp"

#include <vtkActor.h>
#include <vtkPlaneSource.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

#include "scene/vtk_helpers.hpp"

namespace divenav::ui {

SurfaceLayer::SurfaceLayer() {
  shadow_actor_->SetMapper(shadow_mapper_);
  shadow_mapper_->ScalarVisibilityOff();
  shadow_actor_->GetProperty()->SetColor(0.42, 0.48, 0.55);
  shadow_actor_->GetProperty()->SetLighting(false);
  vtkNew<vtkPolyDataMapper> surface_mapper;
  surface_mapper->SetInputConnection(surface_->GetOutputPort());
  surface_actor_->SetMapper(surface_mapper);
  surface_actor_->GetProperty()->SetColor(0.45, 0.70, 0.90);
  surface_actor_->GetProperty()->SetOpacity(0.18);
  surface_actor_->GetProperty()->SetLighting(false);
  surface_actor_->PickableOff();
}

SurfaceLayer::~SurfaceLayer() = default;

void SurfaceLayer::add_to(vtkRenderer* scene) {
  scene->AddActor(shadow_actor_);
  scene->AddActor(surface_actor_);
}

void SurfaceLayer::set_geometry(const TrackGeometry& geometry) {
  const bool visible = !geometry.empty();
  surface_actor_->SetVisibility(visible);
  shadow_actor_->SetVisibility(visible);
  if (!visible) return;
  shadow_mapper_->SetInputData(make_polyline(geometry.shadow, nullptr));
  const auto& b = geometry.bounds;
  surface_->SetOrigin(b[0], b[2], 0.0);
  surface_->SetPoint1(b[1], b[2], 0.0);
  surface_->SetPoint2(b[0], b[3], 0.0);
}

}  // namespace divenav::ui
