#include "scene/scene_overlay.hpp"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <algorithm>

#include "scene/vtk_helpers.hpp"

namespace divenav::ui {

namespace {
constexpr double kBackground[3] = {0.97, 0.98, 0.99};
}

SceneOverlay::SceneOverlay(vtkRenderer* scene) : scene_(scene) {
  for (vtkRenderer* overlay : {caption_renderer_.Get(), legend_renderer_.Get()}) {
    overlay->SetBackground(kBackground[0], kBackground[1], kBackground[2]);
    overlay->InteractiveOff();  // the mouse always turns the 3-D scene
  }
  set_text_style(caption_->GetTextProperty(), 13);
  // From the strip's bottom-left corner up (VTK centres a multi-line text on its first line).
  caption_->GetTextProperty()->SetVerticalJustificationToBottom();
  caption_->GetTextProperty()->SetLineSpacing(1.1);
  caption_->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  caption_->SetPosition(0.01, 0.12);
  caption_renderer_->AddActor2D(caption_);

  set_text_style(empty_note_->GetTextProperty(), 18);
  empty_note_->GetTextProperty()->SetJustificationToCentered();
  empty_note_->GetTextProperty()->SetVerticalJustificationToCentered();
  empty_note_->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  empty_note_->SetPosition(0.5, 0.5);
  empty_note_->SetInput("No track loaded");
  scene_->AddActor2D(empty_note_);

  before_render_->SetClientData(this);
  before_render_->SetCallback([](vtkObject* caller, unsigned long, void* client, void*) {
    static_cast<SceneOverlay*>(client)->lay_out(static_cast<vtkRenderWindow*>(caller));
  });
}

SceneOverlay::~SceneOverlay() = default;

void SceneOverlay::attach(vtkRenderWindow* window) {
  window->AddRenderer(scene_);
  window->AddRenderer(caption_renderer_);
  window->AddRenderer(legend_renderer_);
  observer_ = window->AddObserver(vtkCommand::StartEvent, before_render_);
  lay_out(window);
}

void SceneOverlay::detach(vtkRenderWindow* window) {
  window->RemoveObserver(observer_);
  window->RemoveRenderer(legend_renderer_);
  window->RemoveRenderer(caption_renderer_);
  window->RemoveRenderer(scene_);
}

void SceneOverlay::set_caption(const std::string& text) {
  caption_->SetInput(text.c_str());
}

std::array<double, 4> SceneOverlay::caption_box() const {
  std::array<double, 4> box{0, 0, 0, 0};
  caption_->GetBoundingBox(caption_renderer_, box.data());
  return box;
}

void SceneOverlay::set_empty(bool empty) {
  empty_ = empty;
  empty_note_->SetVisibility(empty);
  caption_->SetVisibility(!empty);
}

void SceneOverlay::lay_out(vtkRenderWindow* window) {
  const int* size = window->GetSize();
  const double width_px = std::max(size[0], 1);
  const double height_px = std::max(size[1], 1);
  const double px_per_pt = std::max(window->GetDPI(), 1) / 72.0;
  // Never more than a third of a small picture.
  const double strip = std::min(kCaptionHeight_pt * px_per_pt / height_px, 0.33);
  const double column = std::min(kLegendWidth_pt * px_per_pt / width_px, 0.33);
  caption_renderer_->SetDraw(!empty_);
  legend_renderer_->SetDraw(!empty_);
  if (empty_) {
    scene_->SetViewport(0.0, 0.0, 1.0, 1.0);
  } else {
    scene_->SetViewport(0.0, 0.0, 1.0 - column, 1.0 - strip);
  }
  caption_renderer_->SetViewport(0.0, 1.0 - strip, 1.0, 1.0);
  legend_renderer_->SetViewport(1.0 - column, 0.0, 1.0, 1.0 - strip);
}

}  // namespace divenav::ui
