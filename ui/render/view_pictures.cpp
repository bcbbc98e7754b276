#include "render/view_pictures.hpp"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <QApplication>
#include <QWidget>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "models/dive_document.hpp"
#include "models/series_sampling.hpp"
#include "models/time_cursor.hpp"
#include "scene/track_scene.hpp"
#include "views/depth_profile_view.hpp"
#include "views/heading_comparison_view.hpp"
#include "views/plan_view.hpp"
#include "views/signals_view.hpp"
#include "views/summary_panel.hpp"

namespace divenav::ui {

namespace {

struct NamedView {
  ViewId id;
  const char* name;
};
constexpr NamedView kViews[] = {{ViewId::track3d, "track3d"},
                                {ViewId::plan, "plan"},
                                {ViewId::depth, "depth"},
                                {ViewId::heading, "heading"},
                                {ViewId::sensor_signals, "signals"},
                                {ViewId::summary, "summary"}};

std::unique_ptr<QWidget> make_view(ViewId view, DiveDocument* document, TimeCursor* cursor,
                                   const ViewState& state) {
  switch (view) {
    case ViewId::plan: {
      auto plan = std::make_unique<PlanView>(document, cursor);
      plan->set_ellipse_spacing_s(state.ellipse_spacing_s);
      plan->set_lat_lon_grid(state.plan_grid == "latlon");
      return plan;
    }
    case ViewId::depth:
      return std::make_unique<DepthProfileView>(document, cursor);
    case ViewId::heading:
      return std::make_unique<HeadingComparisonView>(document, cursor);
    case ViewId::sensor_signals:
      return std::make_unique<SignalsView>(document, cursor);
    case ViewId::summary:
      return std::make_unique<SummaryPanel>(document);
    case ViewId::track3d:
      break;
  }
  throw std::invalid_argument("the 3-D view is not a 2-D widget");
}

}  // namespace

const std::vector<ViewId>& all_views() {
  static const std::vector<ViewId> views = [] {
    std::vector<ViewId> out;
    for (const NamedView& v : kViews) out.push_back(v.id);
    return out;
  }();
  return views;
}

std::string view_name(ViewId view) {
  for (const NamedView& v : kViews) {
    if (v.id == view) return v.name;
  }
  return "?";
}

std::optional<ViewId> view_from_name(const std::string& name) {
  for (const NamedView& v : kViews) {
    if (name == v.name) return v.id;
  }
  return std::nullopt;
}

bool needs_display(ViewId view) {
  return view == ViewId::track3d;
}

QImage render_2d_view(ViewId view, const std::shared_ptr<const DiveData>& data,
                      const ViewState& state, double cursor_t_s, QSize size,
                      std::shared_ptr<const PreparedViews> views) {
  DiveDocument document;
  TimeCursor cursor;
  std::unique_ptr<QWidget> widget = make_view(view, &document, &cursor, state);
  widget->setAttribute(Qt::WA_DontShowOnScreen, true);
  // A size below what the view's layout needs is laid out larger (same aspect ratio) and the
  // picture scaled down: controls and charts keep their shape, the PNG has the size asked for.
  const QSize needed = widget->minimumSizeHint().expandedTo(widget->minimumSize());
  const double enlarge = std::max({1.0, static_cast<double>(needed.width()) / size.width(),
                                   static_cast<double>(needed.height()) / size.height()});
  const QSize layout_size(static_cast<int>(std::ceil(size.width() * enlarge)),
                          static_cast<int>(std::ceil(size.height() * enlarge)));
  widget->resize(layout_size);
  document.set_data(data, std::move(views));
  const Track& track = data->track;
  if (track.size()) cursor.set_range(track.t_s.front(), track.t_s.back());
  cursor.set_time_s(cursor_t_s);
  widget->show();
  // Layouts and charts settle through posted events.
  for (int pass = 0; pass < 3; ++pass) QApplication::processEvents();
  QImage image = widget->grab().toImage();
  widget->hide();
  if (image.size() != size) {
    image = image.scaled(size, Qt::IgnoreAspectRatio, Qt::SmoothTransformation);
  }
  return image;
}

QImage render_3d_view(const std::shared_ptr<const DiveData>& data, const ViewState& state,
                      double cursor_t_s, QSize size, std::shared_ptr<const PreparedViews> views) {
  TrackScene scene;
  if (const auto colouring = colouring_from_name(state.colouring)) scene.set_colouring(*colouring);
  const std::shared_ptr<const Track> track(data, &data->track);
  if (views &&
      (!state.depth_exaggeration || *state.depth_exaggeration == views->track_3d->exaggeration)) {
    scene.set_track(track, views->track_3d);
  } else {
    scene.set_track(track,
                    state.depth_exaggeration.value_or(suggested_depth_exaggeration(data->track)));
  }
  if (data->track.size()) scene.set_cursor_index(nearest_index(data->track.t_s, cursor_t_s));
  // Text and markers have pixel sizes: a small picture is rendered at least 800x600 (same
  // aspect ratio) and scaled down, so it looks like the window, only smaller.
  const double enlarge = std::max({1.0, 800.0 / size.width(), 600.0 / size.height()});
  const QSize render_size(static_cast<int>(std::lround(size.width() * enlarge)),
                          static_cast<int>(std::lround(size.height() * enlarge)));
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(render_size.width(), render_size.height());
  scene.attach(window);
  scene.reset_camera();
  window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  vtkImageData* pixels = grab->GetOutput();
  int dims[3];
  pixels->GetDimensions(dims);
  QImage image(dims[0], dims[1], QImage::Format_RGB888);
  const auto* source = static_cast<const unsigned char*>(pixels->GetScalarPointer());
  for (int row = 0; row < dims[1]; ++row) {
    // VTK's rows start at the bottom.
    std::memcpy(image.scanLine(dims[1] - 1 - row),
                source + static_cast<std::size_t>(row) * dims[0] * 3,
                static_cast<std::size_t>(dims[0]) * 3);
  }
  scene.detach(window);
  window->Finalize();
  if (image.size() != size)
    image = image.scaled(size, Qt::IgnoreAspectRatio, Qt::SmoothTransformation);
  return image;
}

namespace {

std::array<double, 4> viewport_px(vtkRenderer* renderer, QSize size) {
  const double* v = renderer->GetViewport();
  return {v[0] * size.width(), v[2] * size.width(), v[1] * size.height(), v[3] * size.height()};
}

}  // namespace

ThreeDimensionalLayout lay_out_3d_view(const std::shared_ptr<const DiveData>& data, QSize size) {
  TrackScene scene;
  scene.set_track(std::shared_ptr<const Track>(data, &data->track),
                  suggested_depth_exaggeration(data->track));
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(size.width(), size.height());
  scene.attach(window);
  scene.reset_camera();
  window->Render();
  ThreeDimensionalLayout layout;
  layout.scene_px = viewport_px(scene.renderer(), size);
  layout.caption_strip_px = viewport_px(scene.caption_renderer(), size);
  layout.legend_column_px = viewport_px(scene.legend_renderer(), size);
  const std::array<double, 4> text = scene.caption_box();  // in the strip's pixels
  layout.caption_text_px = {
      text[0] + layout.caption_strip_px[0], text[1] + layout.caption_strip_px[0],
      text[2] + layout.caption_strip_px[2], text[3] + layout.caption_strip_px[2]};
  scene.detach(window);
  window->Finalize();
  return layout;
}

}  // namespace divenav::ui
