#pragma once
// Brings the OpenGL driver up on a thread of its own while the window is being built. On
// software GL (Mesa llvmpipe) the first context in a process loads the driver and LLVM and
// initialises the JIT, about half a second in which, on the GUI thread, the window would not
// answer (docs/benchmarks-ui.md). Done here on a separate X connection, the GUI thread's own
// first context then finds all of it loaded. The connection stays open until this object is
// destroyed: closing the last one would unload the driver again.
#include <memory>

namespace divenav::ui {

class GlWarmUp {
 public:
  // Starts at once; does nothing (and says nothing) without an X display or GLX.
  GlWarmUp();
  ~GlWarmUp();  // waits for the thread, then closes its connection
  GlWarmUp(const GlWarmUp&) = delete;
  GlWarmUp& operator=(const GlWarmUp&) = delete;

  // Blocks until the driver is up (or the attempt failed); true when it is.
  bool wait();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace divenav::ui
