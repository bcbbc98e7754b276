#include "vtk/gl_warm_up.hpp"

// GLX after Xlib; both before anything of Qt (which would define names they use).
#include <GL/glx.h>
#include <X11/Xlib.h>

#include <thread>

#include "window/step_trace.hpp"

namespace divenav::ui {

struct GlWarmUp::Impl {
  std::thread thread;
  bool joined = false;
  bool up = false;
  Display* display = nullptr;
  GLXPbuffer pbuffer = 0;
  GLXContext context = nullptr;

  void run();
};

void GlWarmUp::Impl::run() {
  const StepTrace step("OpenGL driver brought up on a thread of its own");
  display = XOpenDisplay(nullptr);
  if (display == nullptr) return;
  const int config_attributes[] = {GLX_DRAWABLE_TYPE,
                                   GLX_PBUFFER_BIT,
                                   GLX_RENDER_TYPE,
                                   GLX_RGBA_BIT,
                                   GLX_RED_SIZE,
                                   8,
                                   GLX_GREEN_SIZE,
                                   8,
                                   GLX_BLUE_SIZE,
                                   8,
                                   None};
  int count = 0;
  GLXFBConfig* configs =
      glXChooseFBConfig(display, DefaultScreen(display), config_attributes, &count);
  if (configs == nullptr || count == 0) return;
  const int pbuffer_attributes[] = {GLX_PBUFFER_WIDTH, 16, GLX_PBUFFER_HEIGHT, 16, None};
  pbuffer = glXCreatePbuffer(display, configs[0], pbuffer_attributes);
  context = glXCreateNewContext(display, configs[0], GLX_RGBA_TYPE, nullptr, True);
  XFree(configs);
  if (pbuffer == 0 || context == nullptr) return;
  if (!glXMakeContextCurrent(display, pbuffer, pbuffer, context)) return;
  // One drawn triangle: the rasteriser's first shader is compiled, which initialises the JIT.
  glClearColor(0.5f, 0.5f, 0.5f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glBegin(GL_TRIANGLES);
  glColor3f(1.0f, 0.0f, 0.0f);
  glVertex2f(-1.0f, -1.0f);
  glVertex2f(1.0f, -1.0f);
  glVertex2f(0.0f, 1.0f);
  glEnd();
  glFinish();
  glXMakeContextCurrent(display, None, None, nullptr);
  up = true;
}

GlWarmUp::GlWarmUp() : impl_(new Impl) {
  // Qt's xcb platform uses Xlib from several threads too; this must be the first Xlib call.
  XInitThreads();
  impl_->thread = std::thread([impl = impl_.get()] { impl->run(); });
}

bool GlWarmUp::wait() {
  if (!impl_->joined) {
    impl_->thread.join();
    impl_->joined = true;
  }
  return impl_->up;
}

GlWarmUp::~GlWarmUp() {
  wait();
  if (impl_->display == nullptr) return;
  if (impl_->context != nullptr) glXDestroyContext(impl_->display, impl_->context);
  if (impl_->pbuffer != 0) glXDestroyPbuffer(impl_->display, impl_->pbuffer);
  XCloseDisplay(impl_->display);
}

}  // namespace divenav::ui
