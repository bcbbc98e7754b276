#include "scene/marker_layer.hpp"

#include <vtkActor.h>
#include <vtkBillboardTextActor3D.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <vtkTextProperty.h>

#include <algorithm>

#include "models/text_format.hpp"
#include "scene/vtk_helpers.hpp"

namespace divenav::ui {

MarkerLayer::MarkerLayer() {
  style(entry_, entry_colour());
  style(exit_, exit_colour());
  // A dive often ends where it started: the entry's label goes above its point, the exit's
  // below, so the two never cover each other.
  exit_.label->GetTextProperty()->SetVerticalJustificationToTop();
  exit_.label->SetDisplayOffset(8, -8);
}

MarkerLayer::~MarkerLayer() = default;

void MarkerLayer::style(Marker& marker, Rgb colour) {
  marker.sphere->SetThetaResolution(24);
  marker.sphere->SetPhiResolution(16);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(marker.sphere->GetOutputPort());
  marker.actor->SetMapper(mapper);
  set_colour(marker.actor->GetProperty(), colour);
  vtkTextProperty* text = marker.label->GetTextProperty();
  set_text_colour(text, colour);
  text->SetFontSize(15);
  text->BoldOn();
  text->SetJustificationToLeft();
  text->SetVerticalJustificationToBottom();
  marker.label->SetDisplayOffset(8, 8);
}

void MarkerLayer::add_to(vtkRenderer* scene) {
  for (Marker* marker : {&entry_, &exit_}) {
    scene->AddActor(marker->actor);
    scene->AddActor(marker->label);
  }
}

void MarkerLayer::place(Marker& marker, const Eigen::Vector3d& at, double radius_m,
                        const std::string& text) {
  marker.sphere->SetRadius(radius_m);
  marker.sphere->SetCenter(at.x(), at.y(), at.z());
  marker.label->SetPosition(at.x(), at.y(), at.z());
  marker.label->SetInput(text.c_str());
}

void MarkerLayer::set_geometry(const TrackGeometry& geometry, double duration_s) {
  const bool visible = !geometry.empty();
  for (Marker* marker : {&entry_, &exit_}) {
    marker->actor->SetVisibility(visible);
    marker->label->SetVisibility(visible);
  }
  if (!visible) return;
  const double radius_m = std::max(0.012 * geometry.span_m, 0.2);
  place(entry_, geometry.points.front(), radius_m, "Entry " + format_clock(0.0));
  place(exit_, geometry.points.back(), radius_m, "Exit " + format_clock(duration_s));
}

}  // namespace divenav::ui
