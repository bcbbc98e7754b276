#pragma once
// A QOpenGLWidget that hosts a vtkGenericOpenGLRenderWindow. Debian 12's VTK Qt module is built
// for Qt5, so this adapter replaces QVTKOpenGLNativeWidget; it follows the verified recipe in
// ../shared/notes/vtk-in-qt6.md call by call. VTK types are only forward-declared here so that
// the views including this header do not pull in VTK.
#include <QOpenGLWidget>
#include <memory>

class vtkGenericOpenGLRenderWindow;
class vtkRenderWindowInteractor;
class vtkObject;

namespace divenav::ui {

class VtkViewWidget : public QOpenGLWidget {
  Q_OBJECT
 public:
  explicit VtkViewWidget(QWidget* parent = nullptr);
  ~VtkViewWidget() override;
  VtkViewWidget(const VtkViewWidget&) = delete;
  VtkViewWidget& operator=(const VtkViewWidget&) = delete;

  [[nodiscard]] vtkGenericOpenGLRenderWindow* render_window() const;
  [[nodiscard]] vtkRenderWindowInteractor* interactor() const;

  // The scene changed: render it at the next paint.
  void request_render();

  // While the user drags, software OpenGL is bound by the pixels it fills, not by the geometry:
  // render into at most kInteractivePixelBudget pixels and scale the picture up to the widget
  // (like ParaView's image reduction); back at full resolution when the interaction ends.
  // A click does not change the resolution, only a drag does, when reduction is on.
  static constexpr int kInteractivePixelBudget = 200 * 1024;
  void set_reduce_resolution_while_dragging(bool reduce);
  void set_interactive(bool interactive);
  // The size VTK renders at, in device pixels (smaller than the widget while interactive).
  [[nodiscard]] QSize render_size_px() const;

 signals:
  // A mouse button went down / the last one came up: the scene may switch level of detail.
  void interaction_started();
  void interaction_finished();
  // A click without a drag (device pixels, origin bottom-left as VTK counts them).
  void clicked(int x_px, int y_px);

 protected:
  void initializeGL() override;
  void resizeGL(int width, int height) override;
  void paintGL() override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void enterEvent(QEnterEvent* event) override;
  void leaveEvent(QEvent* event) override;

 private:
  void update_vtk_size();
  void forward_mouse_position(const QPointF& position, Qt::KeyboardModifiers modifiers,
                              int repeat = 0);
  void on_make_current(vtkObject* caller, unsigned long event, void* call_data);
  void on_is_current(vtkObject* caller, unsigned long event, void* call_data);
  void on_frame(vtkObject* caller, unsigned long event, void* call_data);
  void finalize_context();
  void on_context_destroyed();

  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace divenav::ui
