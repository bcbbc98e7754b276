#pragma once
// The 2-D frame around the 3-D picture: a caption strip along the top (what the depth
// exaggeration is and why) and a column on the right for the legend, each its own renderer, so
// that nothing the 3-D scene draws (axis labels, markers) can run into them. The strip and the
// column keep their size in pixels when the window is resized.
#include <vtkNew.h>

#include <array>
#include <string>

class vtkCallbackCommand;
class vtkRenderer;
class vtkRenderWindow;
class vtkTextActor;

namespace divenav::ui {

class SceneOverlay {
 public:
  static constexpr double kCaptionHeight_pt = 50.0;
  static constexpr double kLegendWidth_pt = 150.0;

  explicit SceneOverlay(vtkRenderer* scene);
  ~SceneOverlay();
  [[nodiscard]] vtkRenderer* caption_renderer() const { return caption_renderer_; }
  [[nodiscard]] vtkRenderer* legend_renderer() const { return legend_renderer_; }

  void attach(vtkRenderWindow* window);
  void detach(vtkRenderWindow* window);
  void set_caption(const std::string& text);
  // The caption's box in its strip's pixels (x min, x max, y min, y max).
  [[nodiscard]] std::array<double, 4> caption_box() const;
  // "No track loaded" in the middle of the picture, and no frame, while there is no track.
  void set_empty(bool empty);
  // Viewports from the window's size in pixels (also done before every render of the window).
  void lay_out(vtkRenderWindow* window);

 private:
  vtkRenderer* scene_;
  vtkNew<vtkRenderer> caption_renderer_;
  vtkNew<vtkRenderer> legend_renderer_;
  vtkNew<vtkTextActor> caption_;
  vtkNew<vtkTextActor> empty_note_;
  vtkNew<vtkCallbackCommand> before_render_;
  unsigned long observer_ = 0;
  bool empty_ = true;
};

}  // namespace divenav::ui
