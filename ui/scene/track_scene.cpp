#include "scene/track_scene.hpp"

#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "models/text_format.hpp"
#include "scene/axes_layer.hpp"
#include "scene/cursor_layer.hpp"
#include "scene/marker_layer.hpp"
#include "scene/scene_overlay.hpp"
#include "scene/surface_layer.hpp"
#include "scene/track_line_layer.hpp"

namespace divenav::ui {

std::string depth_caption(const TrackGeometry& geometry) {
  if (geometry.empty()) return {};
  const double depth_m = -geometry.bounds[4] / geometry.exaggeration;
  const double across_m = geometry.span_m / 1.1;  // without the bounds' margin
  if (geometry.exaggeration == 1.0) {
    return "Depth at true scale (x1): " + format_number(depth_m, 0) + " m deep, " +
           format_number(across_m, 0) + " m across";
  }
  return "Depth drawn x" + format_number(geometry.exaggeration, 0) + " (labels in true metres):\n" +
         "only " + format_number(depth_m, 0) + " m deep but " + format_number(across_m, 0) +
         " m across. Set x1 for true scale.";
}

struct TrackScene::Impl {
  vtkNew<vtkRenderer> renderer;
  SceneOverlay overlay{renderer};
  TrackLineLayer line;
  CursorLayer cursor_glyph;
  MarkerLayer markers;
  SurfaceLayer surface;
  AxesLayer axes;
  vtkNew<vtkCallbackCommand> before_render;

  std::shared_ptr<const Track> track;
  std::shared_ptr<const TrackGeometry> geometry = std::make_shared<TrackGeometry>();
  std::size_t cursor = 0;
  double exaggeration = 1.0;

  Impl() {
    renderer->SetBackground(0.99, 0.995, 1.0);
    renderer->SetBackground2(0.80, 0.87, 0.93);
    renderer->GradientBackgroundOn();
    line.add_to(renderer, overlay.legend_renderer());
    cursor_glyph.add_to(renderer);
    markers.add_to(renderer);
    surface.add_to(renderer);
    axes.add_to(renderer);
    // The still level of detail follows the zoom and viewport of each render.
    before_render->SetClientData(this);
    before_render->SetCallback([](vtkObject*, unsigned long, void* client, void*) {
      auto* impl = static_cast<Impl*>(client);
      impl->line.refresh_still_lod(impl->world_per_pixel());
    });
    renderer->AddObserver(vtkCommand::StartEvent, before_render);
    apply_geometry();
  }

  [[nodiscard]] bool has_track() const { return track && track->size() > 0 && !geometry->empty(); }

  void apply_geometry() {
    const bool shown = has_track();
    overlay.set_empty(!shown);
    line.set_geometry(shown ? geometry : std::make_shared<TrackGeometry>());
    cursor_glyph.set_visible(shown);
    const double duration_s = shown ? track->t_s.back() - track->t_s.front() : 0.0;
    markers.set_geometry(*geometry, duration_s);
    surface.set_geometry(*geometry);
    axes.set_geometry(*geometry);
    overlay.set_caption(depth_caption(*geometry));
    exaggeration = geometry->exaggeration;
    update_cursor();
  }

  void update_cursor() {
    if (!has_track()) return;
    cursor = std::min(cursor, geometry->points.size() - 1);
    cursor_glyph.place(geometry->points[cursor], track->device_to_enu[cursor],
                       std::max(0.06 * geometry->span_m, 0.5));
  }

  [[nodiscard]] double world_per_pixel() const {
    vtkCamera* camera = renderer->GetActiveCamera();
    const int* size = renderer->GetSize();
    const double height_px = std::max(size[1], 1);
    if (camera->GetParallelProjection()) return 2.0 * camera->GetParallelScale() / height_px;
    const double angle_rad = camera->GetViewAngle() * M_PI / 180.0;
    return 2.0 * camera->GetDistance() * std::tan(angle_rad / 2.0) / height_px;
  }
};

TrackScene::TrackScene() : impl_(std::make_unique<Impl>()) {}

TrackScene::~TrackScene() = default;

vtkRenderer* TrackScene::renderer() const {
  return impl_->renderer.Get();
}

void TrackScene::attach(vtkRenderWindow* window) {
  impl_->overlay.attach(window);
}

void TrackScene::detach(vtkRenderWindow* window) {
  impl_->overlay.detach(window);
}

void TrackScene::set_track(std::shared_ptr<const Track> track, std::optional<double> exaggeration) {
  const double factor = exaggeration && *exaggeration > 0.0 ? *exaggeration : impl_->exaggeration;
  auto geometry = track ? build_track_geometry(*track, factor) : nullptr;
  set_track(std::move(track), std::move(geometry));
}

void TrackScene::set_track(std::shared_ptr<const Track> track,
                           std::shared_ptr<const TrackGeometry> geometry) {
  impl_->track = std::move(track);
  impl_->geometry = geometry ? std::move(geometry) : std::make_shared<TrackGeometry>();
  impl_->cursor = 0;
  impl_->apply_geometry();
  reset_camera();
}

void TrackScene::set_geometry(std::shared_ptr<const TrackGeometry> geometry) {
  if (!geometry) return;
  impl_->geometry = std::move(geometry);
  impl_->apply_geometry();
  impl_->renderer->ResetCameraClippingRange();
}

const std::shared_ptr<const TrackGeometry>& TrackScene::geometry() const {
  return impl_->geometry;
}

void TrackScene::set_colouring(TrackColouring colouring) {
  impl_->line.set_colouring(colouring);
}

void TrackScene::set_depth_exaggeration(double factor) {
  if (!(factor > 0.0) || factor == impl_->exaggeration) return;
  impl_->exaggeration = factor;
  if (!impl_->track) return;
  set_geometry(build_track_geometry(*impl_->track, factor, impl_->geometry.get()));
}

void TrackScene::set_cursor_index(std::size_t index) {
  impl_->cursor = index;
  impl_->update_cursor();
}

TrackColouring TrackScene::colouring() const {
  return impl_->line.colouring();
}

double TrackScene::depth_exaggeration() const {
  return impl_->exaggeration;
}

void TrackScene::set_interactive(bool interactive, double tolerance_px) {
  impl_->line.set_interactive(interactive, tolerance_px * impl_->world_per_pixel());
}

void TrackScene::set_simplify_still_picture(bool simplify) {
  impl_->line.set_simplify_still_picture(simplify);
}

bool TrackScene::interactive() const {
  return impl_->line.interactive();
}

std::size_t TrackScene::drawn_point_count() const {
  return impl_->line.drawn_point_count();
}

void TrackScene::reset_camera() {
  vtkCamera* camera = impl_->renderer->GetActiveCamera();
  std::array<double, 6> bounds = impl_->geometry->bounds;
  const Eigen::Vector3d centre{(bounds[0] + bounds[1]) / 2, (bounds[2] + bounds[3]) / 2,
                               (bounds[4] + bounds[5]) / 2};
  // From the south-south-west and above, so north is "into" the picture and east to the right.
  const Eigen::Vector3d from = Eigen::Vector3d(-0.35, -1.0, 0.5).normalized();
  camera->SetFocalPoint(centre.x(), centre.y(), centre.z());
  camera->SetPosition(centre.x() + from.x(), centre.y() + from.y(), centre.z() + from.z());
  camera->SetViewUp(0.0, 0.0, 1.0);
  impl_->renderer->ResetCamera(bounds.data());
  camera->Zoom(1.05);
  impl_->renderer->ResetCameraClippingRange();
}

vtkRenderer* TrackScene::caption_renderer() const {
  return impl_->overlay.caption_renderer();
}

vtkRenderer* TrackScene::legend_renderer() const {
  return impl_->overlay.legend_renderer();
}

std::array<double, 4> TrackScene::caption_box() const {
  return impl_->overlay.caption_box();
}

CameraPose TrackScene::camera_pose() const {
  vtkCamera* camera = impl_->renderer->GetActiveCamera();
  CameraPose pose;
  camera->GetPosition(pose.position.data());
  camera->GetFocalPoint(pose.focal_point.data());
  camera->GetViewUp(pose.view_up.data());
  return pose;
}

namespace {

// World to window pixels for the renderer's current camera and viewport.
class DisplayProjection {
 public:
  explicit DisplayProjection(vtkRenderer* renderer) {
    const int* size = renderer->GetSize();
    const int* origin = renderer->GetOrigin();
    width_px_ = size[0];
    height_px_ = size[1];
    origin_px_ = {origin[0], origin[1]};
    vtkMatrix4x4* matrix = renderer->GetActiveCamera()->GetCompositeProjectionTransformMatrix(
        renderer->GetTiledAspectRatio(), -1.0, 1.0);
    for (int r = 0; r < 4; ++r) {
      for (int c = 0; c < 4; ++c) world_to_clip_(r, c) = matrix->GetElement(r, c);
    }
  }
  [[nodiscard]] bool valid() const { return width_px_ > 0 && height_px_ > 0; }
  [[nodiscard]] std::optional<Eigen::Vector2d> operator()(const Eigen::Vector3d& world) const {
    const Eigen::Vector4d clip = world_to_clip_ * world.homogeneous();
    if (clip.w() <= 0.0) return std::nullopt;  // behind the camera
    return Eigen::Vector2d{origin_px_.x() + (clip.x() / clip.w() + 1.0) * 0.5 * width_px_,
                           origin_px_.y() + (clip.y() / clip.w() + 1.0) * 0.5 * height_px_};
  }

 private:
  Eigen::Matrix4d world_to_clip_;
  Eigen::Vector2d origin_px_ = Eigen::Vector2d::Zero();
  int width_px_ = 0;
  int height_px_ = 0;
};

}  // namespace

std::optional<std::size_t> TrackScene::pick(double x_px, double y_px, double radius_px) const {
  const DisplayProjection project(impl_->renderer);
  if (!project.valid()) return std::nullopt;
  const Eigen::Vector2d target{x_px, y_px};
  double best_sq = radius_px * radius_px;
  std::optional<std::size_t> best;
  const auto& points = impl_->geometry->points;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto display = project(points[i]);
    if (!display) continue;
    const double distance_sq = (*display - target).squaredNorm();
    if (distance_sq < best_sq) {
      best_sq = distance_sq;
      best = i;
    }
  }
  return best;
}

std::optional<Eigen::Vector2d> TrackScene::display_position(std::size_t index) const {
  const DisplayProjection project(impl_->renderer);
  const auto& points = impl_->geometry->points;
  if (!project.valid() || index >= points.size()) return std::nullopt;
  return project(points[index]);
}

}  // namespace divenav::ui
