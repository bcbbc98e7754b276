#include "vtk/vtk_view_widget.hpp"
#include "window/step_trace.hpp"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkNew.h>
#include <vtkOpenGLState.h>

#include <QMouseEvent>
#include <QOpenGLContext>  // also the GL enums (Qt's qopengl.h); VTK's GLEW header is not used
#include <QWheelEvent>
#include <algorithm>
#include <cmath>

namespace divenav::ui {

namespace {
// A press and release closer than this (logical pixels) is a click, not a drag.
constexpr double kClickSlop_px = 3.0;
}  // namespace

struct VtkViewWidget::Impl {
  vtkNew<vtkGenericOpenGLRenderWindow> window;
  vtkNew<vtkGenericRenderWindowInteractor> interactor;
  vtkNew<vtkInteractorStyleTrackballCamera> style;
  bool render_needed = true;  // false when an interactor render already filled the frame
  bool in_paint = false;
  int buttons_down = 0;
  double render_scale = 1.0;  // VTK's picture size / the widget's, below 1 while interactive
  bool reduce_while_dragging = false;
  QPointF press_position;
};

VtkViewWidget::VtkViewWidget(QWidget* parent) : QOpenGLWidget(parent), impl_(new Impl) {
  setFocusPolicy(Qt::StrongFocus);
  setMouseTracking(true);
  setMinimumSize(160, 120);
  auto* window = impl_->window.Get();
  // Not ready until initializeGL: the interactor's Initialize() would otherwise render before a
  // context exists (GLEW error, then a crash).
  window->SetReadyForRendering(false);
  window->SetFrameBlitModeToNoBlit();
  window->SetMultiSamples(0);
  window->SetUseOffScreenBuffers(false);
  window->AddObserver(vtkCommand::WindowMakeCurrentEvent, this, &VtkViewWidget::on_make_current);
  window->AddObserver(vtkCommand::WindowIsCurrentEvent, this, &VtkViewWidget::on_is_current);
  window->AddObserver(vtkCommand::WindowFrameEvent, this, &VtkViewWidget::on_frame);
  impl_->interactor->SetInteractorStyle(impl_->style);
  window->SetInteractor(impl_->interactor);
  impl_->interactor->SetRenderWindow(window);
  impl_->interactor->Initialize();
  connect(this, &QOpenGLWidget::resized, this, &VtkViewWidget::update_vtk_size);
}

VtkViewWidget::~VtkViewWidget() {
  // QOpenGLWidget's own destructor destroys the context after ours has run: no callback then.
  if (context()) disconnect(context(), nullptr, this, nullptr);
  makeCurrent();
  finalize_context();
  doneCurrent();
  impl_->window->RemoveAllObservers();
}

vtkGenericOpenGLRenderWindow* VtkViewWidget::render_window() const {
  return impl_->window.Get();
}

vtkRenderWindowInteractor* VtkViewWidget::interactor() const {
  return impl_->interactor.Get();
}

void VtkViewWidget::request_render() {
  impl_->render_needed = true;
  update();
}

void VtkViewWidget::on_make_current(vtkObject*, unsigned long, void*) {
  // Not QOpenGLWidget::makeCurrent(): that also rebinds Qt's framebuffer behind VTK's state
  // cache, and every picture comes out black (see the recipe).
  if (QOpenGLContext* own = context()) own->makeCurrent(own->surface());
}

void VtkViewWidget::on_is_current(vtkObject*, unsigned long, void* call_data) {
  const QOpenGLContext* current = QOpenGLContext::currentContext();
  *static_cast<bool*>(call_data) =
      current != nullptr && current == context() && current->surface() == context()->surface();
}

void VtkViewWidget::on_frame(vtkObject*, unsigned long, void*) {
  if (!impl_->in_paint) {
    // The interactor style rendered on its own (a drag): the frame is ready, only blit it.
    impl_->render_needed = false;
    update();
  }
}

void VtkViewWidget::finalize_context() {
  if (impl_->window->GetReadyForRendering()) {
    impl_->window->Finalize();
    impl_->window->SetReadyForRendering(false);
  }
}

void VtkViewWidget::on_context_destroyed() {
  makeCurrent();
  finalize_context();
  doneCurrent();
}

void VtkViewWidget::initializeGL() {
  const StepTrace step("3-D view: VTK takes the OpenGL context");
  auto* window = impl_->window.Get();
  window->SetForceMaximumHardwareLineWidth(1);
  window->SetReadyForRendering(true);
  window->SetOwnContext(0);
  window->OpenGLInitContext();
  window->GetState()->Reset();
  // Re-parenting the widget destroys the context: release VTK's resources while it still exists.
  connect(context(), &QOpenGLContext::aboutToBeDestroyed, this,
          &VtkViewWidget::on_context_destroyed, Qt::UniqueConnection);
  update_vtk_size();
}

void VtkViewWidget::set_reduce_resolution_while_dragging(bool reduce) {
  impl_->reduce_while_dragging = reduce;
}

void VtkViewWidget::set_interactive(bool interactive) {
  double scale = 1.0;
  if (interactive) {
    const double ratio = devicePixelRatioF();
    const double pixels = width() * ratio * height() * ratio;
    if (pixels > kInteractivePixelBudget) scale = std::sqrt(kInteractivePixelBudget / pixels);
  }
  if (scale == impl_->render_scale) return;
  // Mid-drag, the interactor style measures motion from the last event position, which the next
  // event takes from the current one: keep it in the new pixels, or the camera jumps.
  const double factor = scale / impl_->render_scale;
  vtkRenderWindowInteractor* interactor = impl_->interactor.Get();
  const int* now = interactor->GetEventPosition();
  interactor->SetEventPosition(static_cast<int>(std::lround(now[0] * factor)),
                               static_cast<int>(std::lround(now[1] * factor)));
  impl_->render_scale = scale;
  update_vtk_size();
}

QSize VtkViewWidget::render_size_px() const {
  const int* size = impl_->window->GetSize();
  return {size[0], size[1]};
}

void VtkViewWidget::update_vtk_size() {
  // Device pixels times the interactive reduction; the DPI follows so text keeps its size.
  const double scale = devicePixelRatioF() * impl_->render_scale;
  // Reduced sizes round down, to stay within the pixel budget.
  const auto to_px = [this, scale](int logical) {
    const double px = logical * scale;
    return std::max(1,
                    static_cast<int>(impl_->render_scale < 1.0 ? std::floor(px) : std::lround(px)));
  };
  const int width_px = to_px(width());
  const int height_px = to_px(height());
  impl_->interactor->UpdateSize(width_px, height_px);
  impl_->window->SetSize(width_px, height_px);
  impl_->window->SetDPI(std::max(1, static_cast<int>(std::lround(72.0 * scale))));
  impl_->render_needed = true;
}

void VtkViewWidget::resizeGL(int, int) {
  update_vtk_size();
}

void VtkViewWidget::paintGL() {
  const StepTrace step("3-D view frame");
  auto* window = impl_->window.Get();
  if (!window->GetReadyForRendering()) return;
  vtkOpenGLState* state = window->GetState();
  state->Reset();
  state->Push();
  state->vtkglDepthFunc(GL_LEQUAL);  // Qt leaves GL_LESS; VTK expects GL_LEQUAL
  if (impl_->render_needed) {
    impl_->in_paint = true;
    window->Render();
    impl_->in_paint = false;
  }
  impl_->render_needed = true;

  const double ratio = devicePixelRatioF();
  const int target_width = static_cast<int>(std::lround(width() * ratio));
  const int target_height = static_cast<int>(std::lround(height() * ratio));
  const int* source_size = window->GetSize();
  state->vtkglBindFramebuffer(GL_DRAW_FRAMEBUFFER, defaultFramebufferObject());
  state->vtkglDrawBuffer(GL_COLOR_ATTACHMENT0);
  const bool scissor = state->GetEnumState(GL_SCISSOR_TEST);
  state->vtkglDisable(GL_SCISSOR_TEST);
  window->BlitDisplayFramebuffer(0, 0, 0, source_size[0], source_size[1], 0, 0, target_width,
                                 target_height, GL_COLOR_BUFFER_BIT, GL_LINEAR);
  // An opaque picture: otherwise a transparent background leaks through grabs.
  state->vtkglColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
  state->vtkglClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  state->vtkglClear(GL_COLOR_BUFFER_BIT);
  if (scissor) state->vtkglEnable(GL_SCISSOR_TEST);
  state->Pop();
}

void VtkViewWidget::forward_mouse_position(const QPointF& position, Qt::KeyboardModifiers modifiers,
                                           int repeat) {
  // In VTK's pixels, which are fewer than the widget's while interactive.
  const double ratio = devicePixelRatioF() * impl_->render_scale;
  impl_->interactor->SetAltKey(modifiers.testFlag(Qt::AltModifier) ? 1 : 0);
  impl_->interactor->SetEventInformationFlipY(static_cast<int>(std::lround(position.x() * ratio)),
                                              static_cast<int>(std::lround(position.y() * ratio)),
                                              modifiers.testFlag(Qt::ControlModifier) ? 1 : 0,
                                              modifiers.testFlag(Qt::ShiftModifier) ? 1 : 0, 0,
                                              repeat);
}

namespace {
unsigned long press_event(Qt::MouseButton button) {
  switch (button) {
    case Qt::LeftButton:
      return vtkCommand::LeftButtonPressEvent;
    case Qt::MiddleButton:
      return vtkCommand::MiddleButtonPressEvent;
    case Qt::RightButton:
      return vtkCommand::RightButtonPressEvent;
    default:
      return vtkCommand::NoEvent;
  }
}
unsigned long release_event(Qt::MouseButton button) {
  switch (button) {
    case Qt::LeftButton:
      return vtkCommand::LeftButtonReleaseEvent;
    case Qt::MiddleButton:
      return vtkCommand::MiddleButtonReleaseEvent;
    case Qt::RightButton:
      return vtkCommand::RightButtonReleaseEvent;
    default:
      return vtkCommand::NoEvent;
  }
}
}  // namespace

void VtkViewWidget::mousePressEvent(QMouseEvent* event) {
  const unsigned long vtk_event = press_event(event->button());
  if (vtk_event == vtkCommand::NoEvent) return;
  if (impl_->buttons_down++ == 0) {
    impl_->press_position = event->position();
    emit interaction_started();
  }
  forward_mouse_position(event->position(), event->modifiers());
  impl_->interactor->InvokeEvent(vtk_event, event);
}

void VtkViewWidget::mouseDoubleClickEvent(QMouseEvent* event) {
  // VTK counts a double click as a press with repeat 1.
  const unsigned long vtk_event = press_event(event->button());
  if (vtk_event == vtkCommand::NoEvent) return;
  if (impl_->buttons_down++ == 0) emit interaction_started();
  forward_mouse_position(event->position(), event->modifiers(), 1);
  impl_->interactor->InvokeEvent(vtk_event, event);
}

void VtkViewWidget::mouseReleaseEvent(QMouseEvent* event) {
  const unsigned long vtk_event = release_event(event->button());
  if (vtk_event == vtkCommand::NoEvent) return;
  forward_mouse_position(event->position(), event->modifiers());
  impl_->interactor->InvokeEvent(vtk_event, event);
  if (impl_->buttons_down > 0 && --impl_->buttons_down == 0) {
    set_interactive(false);
    emit interaction_finished();
    const QPointF moved = event->position() - impl_->press_position;
    if (event->button() == Qt::LeftButton && std::hypot(moved.x(), moved.y()) < kClickSlop_px) {
      int* position = impl_->interactor->GetEventPosition();
      emit clicked(position[0], position[1]);
    }
  }
}

void VtkViewWidget::mouseMoveEvent(QMouseEvent* event) {
  if (impl_->buttons_down > 0 && impl_->reduce_while_dragging && impl_->render_scale == 1.0) {
    const QPointF moved = event->position() - impl_->press_position;
    if (std::hypot(moved.x(), moved.y()) >= kClickSlop_px) set_interactive(true);
  }
  forward_mouse_position(event->position(), event->modifiers());
  impl_->interactor->InvokeEvent(vtkCommand::MouseMoveEvent, event);
}

void VtkViewWidget::wheelEvent(QWheelEvent* event) {
  forward_mouse_position(event->position(), event->modifiers());
  const int delta = event->angleDelta().y();
  if (delta == 0) return;
  emit interaction_started();
  impl_->interactor->InvokeEvent(
      delta > 0 ? vtkCommand::MouseWheelForwardEvent : vtkCommand::MouseWheelBackwardEvent, event);
  emit interaction_finished();
  event->accept();
}

void VtkViewWidget::enterEvent(QEnterEvent* event) {
  forward_mouse_position(event->position(), event->modifiers());
  impl_->interactor->InvokeEvent(vtkCommand::EnterEvent, event);
}

void VtkViewWidget::leaveEvent(QEvent* event) {
  impl_->interactor->InvokeEvent(vtkCommand::LeaveEvent, event);
}

}  // namespace divenav::ui
