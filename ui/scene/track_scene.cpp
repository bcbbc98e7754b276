#include "scene/track_scene.hpp"

#include <vtkActor.h>
#include <vtkAppendPolyData.h>
#include <vtkBillboardTextActor3D.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCommand.h>
#include <vtkConeSource.h>
#include <vtkCubeAxesActor.h>
#include <vtkCubeSource.h>
#include <vtkDoubleArray.h>
#include <vtkLineSource.h>
#include <vtkLookupTable.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPlaneSource.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkSphereSource.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkTransform.h>
#include <vtkVariant.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "models/colour_scheme.hpp"
#include "models/text_format.hpp"
#include "scene/polyline_lod.hpp"

namespace divenav::ui {

std::string colouring_title(TrackColouring colouring) {
  switch (colouring) {
    case TrackColouring::mode:
      return "Motion mode";
    case TrackColouring::time:
      return "Time since start (min)";
    case TrackColouring::speed:
      return "Speed (m/s)";
    case TrackColouring::uncertainty:
      return "95% position\nuncertainty (m)";
  }
  return {};
}

std::string colouring_name(TrackColouring colouring) {
  switch (colouring) {
    case TrackColouring::mode:
      return "mode";
    case TrackColouring::time:
      return "time";
    case TrackColouring::speed:
      return "speed";
    case TrackColouring::uncertainty:
      return "uncertainty";
  }
  return {};
}

std::optional<TrackColouring> colouring_from_name(const std::string& name) {
  for (const TrackColouring colouring : kAllColourings) {
    if (colouring_name(colouring) == name) return colouring;
  }
  return std::nullopt;
}

double suggested_depth_exaggeration(const Track& track) {
  if (track.size() < 2) return 1.0;
  Eigen::Vector2d low = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d high = -low;
  double depth_span_m = 0.0;
  for (std::size_t i = 0; i < track.size(); ++i) {
    low = low.cwiseMin(track.position_enu_m[i].head<2>());
    high = high.cwiseMax(track.position_enu_m[i].head<2>());
    depth_span_m = std::max(depth_span_m, -track.position_enu_m[i].z());
  }
  const double horizontal_m = (high - low).maxCoeff();
  if (!(depth_span_m > 0.1) || !(horizontal_m > 0.0)) return 1.0;
  // Aim for a depth span of about half the horizontal extent (nearest step on a log scale),
  // never squashing it.
  const double wanted = 0.5 * horizontal_m / depth_span_m;
  double chosen = 1.0;
  for (const double step : {1.0, 2.0, 3.0, 5.0, 10.0, 20.0, 30.0, 50.0}) {
    if (std::fabs(std::log(step / wanted)) < std::fabs(std::log(chosen / wanted))) chosen = step;
  }
  return chosen;
}

namespace {

void set_colour(vtkProperty* property, Rgb colour) {
  property->SetColor(colour.r / 255.0, colour.g / 255.0, colour.b / 255.0);
}

void set_text_colour(vtkTextProperty* property, Rgb colour) {
  property->SetColor(colour.r / 255.0, colour.g / 255.0, colour.b / 255.0);
}

constexpr Rgb kInk{40, 44, 52};

// The device as a small flat box with a cone on its +x (forward) face, 1 unit long, in the
// device frame: rotated by the device-to-ENU quaternion it shows where the device points.
vtkSmartPointer<vtkPolyData> make_device_glyph() {
  vtkNew<vtkCubeSource> body;
  body->SetXLength(0.7);
  body->SetYLength(0.4);
  body->SetZLength(0.12);
  body->SetCenter(-0.15, 0.0, 0.0);
  vtkNew<vtkConeSource> nose;
  nose->SetHeight(0.3);
  nose->SetRadius(0.2);
  nose->SetResolution(16);
  nose->SetCenter(0.35, 0.0, 0.0);
  nose->SetDirection(1.0, 0.0, 0.0);
  vtkNew<vtkAppendPolyData> glyph;
  glyph->AddInputConnection(body->GetOutputPort());
  glyph->AddInputConnection(nose->GetOutputPort());
  glyph->Update();
  vtkSmartPointer<vtkPolyData> result = glyph->GetOutput();
  return result;
}

vtkSmartPointer<vtkPolyData> make_polyline(const std::vector<Eigen::Vector3d>& points,
                                           const std::vector<std::size_t>* subset) {
  const std::size_t count = subset ? subset->size() : points.size();
  vtkNew<vtkPoints> vertices;
  vertices->SetDataTypeToFloat();
  vertices->SetNumberOfPoints(static_cast<vtkIdType>(count));
  vtkNew<vtkCellArray> lines;
  lines->AllocateExact(1, static_cast<vtkIdType>(count));
  lines->InsertNextCell(static_cast<int>(count));
  for (std::size_t k = 0; k < count; ++k) {
    const Eigen::Vector3d& p = points[subset ? (*subset)[k] : k];
    vertices->SetPoint(static_cast<vtkIdType>(k), p.x(), p.y(), p.z());
    lines->InsertCellPoint(static_cast<vtkIdType>(k));
  }
  auto polyline = vtkSmartPointer<vtkPolyData>::New();
  polyline->SetPoints(vertices);
  if (count >= 2) polyline->SetLines(lines);
  return polyline;
}

vtkSmartPointer<vtkDoubleArray> make_scalars(const std::vector<double>& values,
                                             const std::vector<std::size_t>* subset) {
  const std::size_t count = subset ? subset->size() : values.size();
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName("colour");
  array->SetNumberOfValues(static_cast<vtkIdType>(count));
  for (std::size_t k = 0; k < count; ++k) {
    array->SetValue(static_cast<vtkIdType>(k), values[subset ? (*subset)[k] : k]);
  }
  return array;
}

}  // namespace

struct TrackScene::Impl {
  vtkNew<vtkRenderer> renderer;
  std::shared_ptr<const Track> track;
  TrackColouring colouring = TrackColouring::mode;
  double exaggeration = 1.0;
  std::size_t cursor = 0;
  bool interactive = false;
  double glyph_size_m = 1.0;

  std::vector<Eigen::Vector3d> scene_points;  // ENU with up scaled by the exaggeration
  std::vector<double> scalars;                // the colour variable, per sample
  PolylineLod lod;

  vtkNew<vtkPolyDataMapper> full_mapper;
  vtkNew<vtkActor> full_actor;
  vtkNew<vtkPolyDataMapper> lod_mapper;
  vtkNew<vtkActor> lod_actor;
  std::size_t lod_count = 0;
  bool simplify_still = true;
  double lod_tolerance_m = 0.0;  // the tolerance lod_actor was built for (0: none yet)
  vtkNew<vtkCallbackCommand> before_render;
  vtkNew<vtkLookupTable> lut;
  vtkNew<vtkScalarBarActor> legend;

  vtkNew<vtkPolyDataMapper> glyph_mapper;
  vtkNew<vtkActor> glyph_actor;
  vtkNew<vtkLineSource> stalk;  // from the device up to the surface, to read its depth
  vtkNew<vtkActor> stalk_actor;
  vtkNew<vtkSphereSource> entry_sphere;
  vtkNew<vtkActor> entry_actor;
  vtkNew<vtkSphereSource> exit_sphere;
  vtkNew<vtkActor> exit_actor;
  vtkNew<vtkBillboardTextActor3D> entry_label;
  vtkNew<vtkBillboardTextActor3D> exit_label;
  vtkNew<vtkPolyDataMapper> shadow_mapper;  // the track projected on the surface, for depth cues
  vtkNew<vtkActor> shadow_actor;
  vtkNew<vtkPlaneSource> surface;
  vtkNew<vtkActor> surface_actor;
  vtkNew<vtkCubeAxesActor> axes;  // east and north; depth has its own ruler (true metres, down)
  vtkNew<vtkPolyDataMapper> ruler_mapper;
  vtkNew<vtkActor> ruler_actor;
  std::vector<vtkSmartPointer<vtkBillboardTextActor3D>> ruler_labels;
  vtkNew<vtkTextActor> caption;
  vtkNew<vtkTextActor> empty_note;

  Impl();
  void build_static_props();
  void rebuild_geometry();
  void rebuild_colours();
  void rebuild_lod(double tolerance_m);
  [[nodiscard]] bool still_simplified() const;
  void update_line_visibility();
  void refresh_still_lod();
  void update_cursor();
  void update_caption();
  void update_axes(const std::array<double, 6>& bounds);
  void update_depth_ruler(const std::array<double, 6>& bounds);
  [[nodiscard]] std::array<double, 6> scene_bounds() const;
  [[nodiscard]] double world_per_pixel() const;
};

TrackScene::Impl::Impl() {
  build_static_props();
  // The still level of detail follows the zoom and viewport of each render.
  before_render->SetClientData(this);
  before_render->SetCallback([](vtkObject*, unsigned long, void* client, void*) {
    static_cast<Impl*>(client)->refresh_still_lod();
  });
  renderer->AddObserver(vtkCommand::StartEvent, before_render);
}

void TrackScene::Impl::build_static_props() {
  renderer->SetBackground(0.99, 0.995, 1.0);
  renderer->SetBackground2(0.80, 0.87, 0.93);
  renderer->GradientBackgroundOn();

  for (vtkActor* line : {full_actor.Get(), lod_actor.Get()}) {
    line->GetProperty()->SetLineWidth(2.0f);
    line->GetProperty()->SetLighting(false);
    renderer->AddActor(line);
  }
  full_actor->SetMapper(full_mapper);
  lod_actor->SetMapper(lod_mapper);
  lod_actor->VisibilityOff();
  for (vtkPolyDataMapper* mapper : {full_mapper.Get(), lod_mapper.Get()}) {
    mapper->SetLookupTable(lut);
    mapper->SetScalarModeToUsePointData();
    mapper->SetColorModeToMapScalars();
    mapper->UseLookupTableScalarRangeOn();
    mapper->ScalarVisibilityOn();
  }

  legend->SetLookupTable(lut);
  legend->SetOrientationToVertical();
  legend->SetPosition(0.87, 0.56);
  legend->SetWidth(0.12);
  legend->SetHeight(0.40);
  legend->SetBarRatio(0.22);
  legend->SetNumberOfLabels(5);
  legend->SetMaximumWidthInPixels(130);
  legend->SetMaximumHeightInPixels(320);
  legend->SetDrawAnnotations(true);
  legend->UnconstrainedFontSizeOn();
  for (vtkTextProperty* text : {legend->GetTitleTextProperty(), legend->GetLabelTextProperty(),
                                legend->GetAnnotationTextProperty()}) {
    set_text_colour(text, kInk);
    text->SetFontSize(13);
    text->ShadowOff();
    text->BoldOff();
    text->ItalicOff();
  }
  legend->GetTitleTextProperty()->SetFontSize(14);
  legend->GetTitleTextProperty()->BoldOn();
  renderer->AddActor2D(legend);

  glyph_mapper->SetInputData(make_device_glyph());
  glyph_actor->SetMapper(glyph_mapper);
  set_colour(glyph_actor->GetProperty(), cursor_colour());
  glyph_actor->GetProperty()->SetAmbient(0.3);
  renderer->AddActor(glyph_actor);
  vtkNew<vtkPolyDataMapper> stalk_mapper;
  stalk_mapper->SetInputConnection(stalk->GetOutputPort());
  stalk_actor->SetMapper(stalk_mapper);
  set_colour(stalk_actor->GetProperty(), cursor_colour());
  stalk_actor->GetProperty()->SetLineStipplePattern(0xF0F0);
  stalk_actor->GetProperty()->SetLighting(false);
  renderer->AddActor(stalk_actor);

  const auto add_marker = [this](vtkSphereSource* sphere, vtkActor* actor,
                                 vtkBillboardTextActor3D* label, Rgb colour) {
    sphere->SetThetaResolution(24);
    sphere->SetPhiResolution(16);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(sphere->GetOutputPort());
    actor->SetMapper(mapper);
    set_colour(actor->GetProperty(), colour);
    renderer->AddActor(actor);
    set_text_colour(label->GetTextProperty(), colour);
    label->GetTextProperty()->SetFontSize(15);
    label->GetTextProperty()->BoldOn();
    label->GetTextProperty()->SetJustificationToLeft();
    label->GetTextProperty()->SetVerticalJustificationToBottom();
    label->SetDisplayOffset(8, 8);
    renderer->AddActor(label);
  };
  add_marker(entry_sphere, entry_actor, entry_label, entry_colour());
  add_marker(exit_sphere, exit_actor, exit_label, exit_colour());

  shadow_actor->SetMapper(shadow_mapper);
  shadow_mapper->ScalarVisibilityOff();
  shadow_actor->GetProperty()->SetColor(0.42, 0.48, 0.55);
  shadow_actor->GetProperty()->SetLighting(false);
  renderer->AddActor(shadow_actor);

  vtkNew<vtkPolyDataMapper> surface_mapper;
  surface_mapper->SetInputConnection(surface->GetOutputPort());
  surface_actor->SetMapper(surface_mapper);
  surface_actor->GetProperty()->SetColor(0.45, 0.70, 0.90);
  surface_actor->GetProperty()->SetOpacity(0.18);
  surface_actor->GetProperty()->SetLighting(false);
  surface_actor->PickableOff();
  renderer->AddActor(surface_actor);

  axes->SetCamera(renderer->GetActiveCamera());
  axes->SetFlyModeToOuterEdges();
  axes->SetGridLineLocation(vtkCubeAxesActor::VTK_GRID_LINES_FURTHEST);
  axes->DrawXGridlinesOn();
  axes->DrawYGridlinesOn();
  // VTK 9.1 still draws the z labels and title with only ZAxisVisibilityOff().
  axes->ZAxisVisibilityOff();
  axes->ZAxisLabelVisibilityOff();
  axes->ZAxisTickVisibilityOff();
  axes->ZAxisMinorTickVisibilityOff();
  axes->DrawZGridlinesOff();
  axes->SetZTitle("");
  axes->SetScreenSize(11.0);
  axes->SetLabelOffset(12.0);
  axes->SetTitleOffset(24.0);
  for (int axis = 0; axis < 3; ++axis) {
    set_text_colour(axes->GetTitleTextProperty(axis), kInk);
    set_text_colour(axes->GetLabelTextProperty(axis), kInk);
  }
  for (vtkProperty* property : {axes->GetXAxesLinesProperty(), axes->GetYAxesLinesProperty(),
                                axes->GetZAxesLinesProperty()}) {
    property->SetColor(0.35, 0.38, 0.42);
  }
  for (vtkProperty* property :
       {axes->GetXAxesGridlinesProperty(), axes->GetYAxesGridlinesProperty(),
        axes->GetZAxesGridlinesProperty()}) {
    property->SetColor(0.70, 0.74, 0.78);
  }
  axes->SetXTitle("East");
  axes->SetYTitle("North");
  axes->SetXUnits("m");
  axes->SetYUnits("m");
  renderer->AddActor(axes);
  ruler_actor->SetMapper(ruler_mapper);
  ruler_actor->GetProperty()->SetColor(0.35, 0.38, 0.42);
  ruler_actor->GetProperty()->SetLighting(false);
  renderer->AddActor(ruler_actor);

  set_text_colour(caption->GetTextProperty(), kInk);
  caption->GetTextProperty()->SetFontSize(14);
  caption->SetPosition(10, 10);
  renderer->AddActor2D(caption);

  set_text_colour(empty_note->GetTextProperty(), kInk);
  empty_note->GetTextProperty()->SetFontSize(18);
  empty_note->GetTextProperty()->SetJustificationToCentered();
  empty_note->GetTextProperty()->SetVerticalJustificationToCentered();
  empty_note->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  empty_note->SetPosition(0.5, 0.5);
  empty_note->SetInput("No track loaded");
  renderer->AddActor2D(empty_note);
}

std::array<double, 6> TrackScene::Impl::scene_bounds() const {
  std::array<double, 6> bounds{0, 0, 0, 0, 0, 0};
  if (scene_points.empty()) return bounds;
  Eigen::Vector3d low = scene_points.front();
  Eigen::Vector3d high = low;
  for (const Eigen::Vector3d& p : scene_points) {
    low = low.cwiseMin(p);
    high = high.cwiseMax(p);
  }
  high.z() = std::max(high.z(), 0.0);  // the surface is always in view
  // A margin, and never a flat box (a track along one axis still gets a readable grid).
  const double span = std::max((high - low).head<2>().maxCoeff(), 1.0);
  low.head<2>() -= Eigen::Vector2d::Constant(0.05 * span);
  high.head<2>() += Eigen::Vector2d::Constant(0.05 * span);
  if (high.z() - low.z() < 0.02 * span) low.z() = high.z() - 0.02 * span;
  return {low.x(), high.x(), low.y(), high.y(), low.z(), high.z()};
}

void TrackScene::Impl::update_axes(const std::array<double, 6>& bounds) {
  std::array<double, 6> copy = bounds;
  axes->SetBounds(copy.data());
  axes->SetXAxisRange(bounds[0], bounds[1]);
  axes->SetYAxisRange(bounds[2], bounds[3]);
  update_depth_ruler(bounds);
}

// A depth scale on the south-east vertical edge, labelled in true metres downwards (VTK's cube
// axes cannot count downwards).
void TrackScene::Impl::update_depth_ruler(const std::array<double, 6>& bounds) {
  for (const auto& label : ruler_labels) renderer->RemoveActor(label);
  ruler_labels.clear();
  const double max_depth_m = -bounds[4] / exaggeration;
  const double step_m = nice_step(max_depth_m / 5.0);
  const double tick_m = 0.015 * std::max(bounds[1] - bounds[0], bounds[3] - bounds[2]);
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  const auto add_line = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    const vtkIdType first = points->InsertNextPoint(a.data());
    const vtkIdType second = points->InsertNextPoint(b.data());
    const vtkIdType ids[2] = {first, second};
    lines->InsertNextCell(2, ids);
  };
  const double x_east = bounds[1];
  const double y_south = bounds[2];
  add_line({x_east, y_south, 0.0}, {x_east, y_south, bounds[4]});
  const auto add_label = [&](const Eigen::Vector3d& at, const std::string& text) {
    vtkNew<vtkBillboardTextActor3D> label;
    label->SetPosition(at.x(), at.y(), at.z());
    label->SetInput(text.c_str());
    set_text_colour(label->GetTextProperty(), kInk);
    label->GetTextProperty()->SetFontSize(12);
    label->GetTextProperty()->SetJustificationToLeft();
    label->GetTextProperty()->SetVerticalJustificationToCentered();
    label->SetDisplayOffset(6, 0);
    label->SetVisibility(track && track->size() > 0);
    renderer->AddActor(label);
    ruler_labels.emplace_back(label);
  };
  for (double depth_m = 0.0; depth_m <= max_depth_m + 1e-9; depth_m += step_m) {
    const double z = -depth_m * exaggeration;
    add_line({x_east, y_south, z}, {x_east + tick_m, y_south, z});
    add_label({x_east + tick_m, y_south, z},
              depth_m == 0.0 ? std::string("surface")
                             : format_number(depth_m, step_m < 1.0 ? 1 : 0) + " m");
  }
  vtkNew<vtkPolyData> ruler;
  ruler->SetPoints(points);
  ruler->SetLines(lines);
  ruler_mapper->SetInputData(ruler);
}

void TrackScene::Impl::rebuild_geometry() {
  scene_points.clear();
  const bool has_track = track && track->size() > 0;
  empty_note->SetVisibility(!has_track);
  for (vtkProp* prop : std::initializer_list<vtkProp*>{
           glyph_actor, stalk_actor, entry_actor, exit_actor, entry_label, exit_label,
           surface_actor, shadow_actor, axes, ruler_actor, legend, caption}) {
    prop->SetVisibility(has_track);
  }
  lod_tolerance_m = 0.0;
  if (!has_track) {
    update_line_visibility();
    lod = PolylineLod();
    for (const auto& label : ruler_labels) renderer->RemoveActor(label);
    ruler_labels.clear();
    return;
  }
  scene_points.reserve(track->size());
  std::vector<std::size_t> mode_changes;
  for (std::size_t i = 0; i < track->size(); ++i) {
    Eigen::Vector3d p = track->position_enu_m[i];
    p.z() *= exaggeration;
    scene_points.push_back(p);
    if (i > 0 && track->mode[i] != track->mode[i - 1]) {
      mode_changes.push_back(i - 1);
      mode_changes.push_back(i);
    }
  }
  full_mapper->SetInputData(make_polyline(scene_points, nullptr));
  lod = PolylineLod(scene_points, mode_changes);
  update_line_visibility();

  const std::array<double, 6> bounds = scene_bounds();
  const double span = std::max(bounds[1] - bounds[0], bounds[3] - bounds[2]);
  glyph_size_m = std::max(0.06 * span, 0.5);
  const double marker_radius = std::max(0.012 * span, 0.2);
  entry_sphere->SetRadius(marker_radius);
  exit_sphere->SetRadius(marker_radius);
  const Eigen::Vector3d& first = scene_points.front();
  const Eigen::Vector3d& last = scene_points.back();
  entry_sphere->SetCenter(first.x(), first.y(), first.z());
  exit_sphere->SetCenter(last.x(), last.y(), last.z());
  entry_label->SetPosition(first.x(), first.y(), first.z());
  exit_label->SetPosition(last.x(), last.y(), last.z());
  entry_label->SetInput(("Entry " + format_clock(0.0)).c_str());
  exit_label->SetInput(("Exit " + format_clock(track->t_s.back() - track->t_s.front())).c_str());

  // The shadow is simplified to 0.2% of the scene: a few thousand vertices even for 2 hours.
  std::vector<std::size_t> shadow_indices = lod.select(0.002 * span);
  std::vector<Eigen::Vector3d> shadow_points;
  shadow_points.reserve(shadow_indices.size());
  for (const std::size_t index : shadow_indices) {
    shadow_points.emplace_back(scene_points[index].x(), scene_points[index].y(), 0.0);
  }
  shadow_mapper->SetInputData(make_polyline(shadow_points, nullptr));

  surface->SetOrigin(bounds[0], bounds[2], 0.0);
  surface->SetPoint1(bounds[1], bounds[2], 0.0);
  surface->SetPoint2(bounds[0], bounds[3], 0.0);
  update_axes(bounds);
  rebuild_colours();
  update_cursor();
}

void TrackScene::Impl::rebuild_colours() {
  if (!track || track->size() == 0) return;
  const Track& t = *track;
  scalars.assign(t.size(), std::numeric_limits<double>::quiet_NaN());
  lut->ResetAnnotations();
  if (colouring == TrackColouring::mode) {
    bool present[4] = {false, false, false, false};
    for (std::size_t i = 0; i < t.size(); ++i) {
      scalars[i] = static_cast<double>(t.mode[i]);
      present[static_cast<int>(t.mode[i])] = true;
    }
    // Indexed lookup: the k-th annotation takes the k-th table colour.
    lut->IndexedLookupOn();
    std::vector<MotionMode> shown;
    for (const MotionMode mode :
         {MotionMode::kick, MotionMode::glide, MotionMode::rest, MotionMode::unknown}) {
      if (present[static_cast<int>(mode)]) shown.push_back(mode);
    }
    lut->SetNumberOfTableValues(static_cast<vtkIdType>(shown.size()));
    for (std::size_t k = 0; k < shown.size(); ++k) {
      const Rgb c = mode_colour(shown[k]);
      lut->SetTableValue(static_cast<vtkIdType>(k), c.r / 255.0, c.g / 255.0, c.b / 255.0, 1.0);
      lut->SetAnnotation(vtkVariant(static_cast<int>(shown[k])), std::string(to_string(shown[k])));
    }
    lut->SetTableRange(0.0, 3.0);
  } else {
    for (std::size_t i = 0; i < t.size(); ++i) {
      switch (colouring) {
        case TrackColouring::time:
          scalars[i] = (t.t_s[i] - t.t_s.front()) / 60.0;
          break;
        case TrackColouring::speed:
          scalars[i] = t.speed_mps[i];
          break;
        case TrackColouring::uncertainty:
          scalars[i] = ellipse_95(t.cov_en_m2[i]).semi_major_m;
          break;
        case TrackColouring::mode:
          break;
      }
    }
    double low = std::numeric_limits<double>::infinity();
    double high = -low;
    for (const double v : scalars) {
      if (std::isfinite(v)) {
        low = std::min(low, v);
        high = std::max(high, v);
      }
    }
    if (!std::isfinite(low)) low = high = 0.0;
    if (high - low < 1e-9) high = low + 1.0;
    // Round ends and steps, so the legend reads 0, 10, 20 m rather than 3.67, 14.0, 24.3.
    const double step = nice_step((high - low) / 5.0);
    low = std::floor(low / step) * step;
    high = std::ceil(high / step) * step;
    legend->SetNumberOfLabels(static_cast<int>(std::lround((high - low) / step)) + 1);
    legend->SetLabelFormat(step < 1.0 ? (step < 0.1 ? "%.2f" : "%.1f") : "%.0f");
    lut->IndexedLookupOff();
    lut->SetNumberOfTableValues(256);
    for (int k = 0; k < 256; ++k) {
      const Rgb c = sequential_colour(k / 255.0);
      lut->SetTableValue(k, c.r / 255.0, c.g / 255.0, c.b / 255.0, 1.0);
    }
    lut->SetNanColor(0.6, 0.6, 0.6, 1.0);
    lut->SetTableRange(low, high);
  }
  lut->Build();
  legend->SetTitle(colouring_title(colouring).c_str());
  vtkPolyData* line = vtkPolyData::SafeDownCast(full_mapper->GetInput());
  if (line) line->GetPointData()->SetScalars(make_scalars(scalars, nullptr));
  full_mapper->Modified();
  update_caption();
}

void TrackScene::Impl::rebuild_lod(double tolerance_m) {
  const std::vector<std::size_t> kept = lod.select(tolerance_m);
  vtkSmartPointer<vtkPolyData> line = make_polyline(scene_points, &kept);
  line->GetPointData()->SetScalars(make_scalars(scalars, &kept));
  lod_mapper->SetInputData(line);
  lod_count = kept.size();
  lod_tolerance_m = tolerance_m;
}

bool TrackScene::Impl::still_simplified() const {
  return simplify_still && scene_points.size() > kSimplifyStillAbovePoints;
}

void TrackScene::Impl::update_line_visibility() {
  const bool has_track = !scene_points.empty();
  const bool simplified = interactive || still_simplified();
  lod_actor->SetVisibility(has_track && simplified);
  full_actor->SetVisibility(has_track && !simplified);
}

void TrackScene::Impl::refresh_still_lod() {
  if (interactive || !still_simplified()) return;
  const double wanted_m = kStillTolerance_px * world_per_pixel();
  // Finer when zoomed in; coarser only when it saves much (a zoom out by 1.5x).
  if (lod_tolerance_m > 0.0 && wanted_m >= lod_tolerance_m && wanted_m < 1.5 * lod_tolerance_m)
    return;
  rebuild_lod(wanted_m);
}

void TrackScene::Impl::update_cursor() {
  if (!track || track->size() == 0) return;
  cursor = std::min(cursor, track->size() - 1);
  const Eigen::Vector3d& p = scene_points[cursor];
  const Eigen::Quaterniond q = track->device_to_enu[cursor].normalized();
  const Eigen::AngleAxisd rotation(q);
  vtkNew<vtkTransform> transform;
  transform->Translate(p.x(), p.y(), p.z());
  transform->RotateWXYZ(rotation.angle() * 180.0 / M_PI, rotation.axis().x(), rotation.axis().y(),
                        rotation.axis().z());
  transform->Scale(glyph_size_m, glyph_size_m, glyph_size_m);
  glyph_actor->SetUserTransform(transform);
  stalk->SetPoint1(p.x(), p.y(), p.z());
  stalk->SetPoint2(p.x(), p.y(), 0.0);
}

void TrackScene::Impl::update_caption() {
  std::string text = "Colour: " + colouring_title(colouring);
  std::replace(text.begin(), text.end(), '\n', ' ');
  if (exaggeration != 1.0) {
    text += "   |   depth drawn x" + format_number(exaggeration, 0) + " (labels in true metres)";
  }
  caption->SetInput(text.c_str());
}

double TrackScene::Impl::world_per_pixel() const {
  vtkCamera* camera = renderer->GetActiveCamera();
  const int* size = renderer->GetSize();
  const double height_px = std::max(size[1], 1);
  if (camera->GetParallelProjection()) return 2.0 * camera->GetParallelScale() / height_px;
  const double angle_rad = camera->GetViewAngle() * M_PI / 180.0;
  return 2.0 * camera->GetDistance() * std::tan(angle_rad / 2.0) / height_px;
}

TrackScene::TrackScene() : impl_(std::make_unique<Impl>()) {
  impl_->rebuild_geometry();
}

TrackScene::~TrackScene() = default;

vtkRenderer* TrackScene::renderer() const {
  return impl_->renderer.Get();
}

void TrackScene::set_track(std::shared_ptr<const Track> track, std::optional<double> exaggeration) {
  impl_->track = std::move(track);
  if (exaggeration && *exaggeration > 0.0) impl_->exaggeration = *exaggeration;
  impl_->cursor = 0;
  impl_->interactive = false;
  impl_->rebuild_geometry();
  reset_camera();
}

void TrackScene::set_colouring(TrackColouring colouring) {
  if (colouring == impl_->colouring) return;
  impl_->colouring = colouring;
  impl_->rebuild_colours();
  if (impl_->lod_tolerance_m > 0.0 && (impl_->interactive || impl_->still_simplified())) {
    impl_->rebuild_lod(impl_->lod_tolerance_m);
  }
}

void TrackScene::set_depth_exaggeration(double factor) {
  if (!(factor > 0.0) || factor == impl_->exaggeration) return;
  impl_->exaggeration = factor;
  impl_->interactive = false;
  impl_->rebuild_geometry();
  impl_->renderer->ResetCameraClippingRange();
}

void TrackScene::set_cursor_index(std::size_t index) {
  impl_->cursor = index;
  impl_->update_cursor();
}

TrackColouring TrackScene::colouring() const {
  return impl_->colouring;
}
double TrackScene::depth_exaggeration() const {
  return impl_->exaggeration;
}

void TrackScene::set_interactive(bool interactive, double tolerance_px) {
  impl_->interactive = interactive && !impl_->scene_points.empty();
  if (impl_->interactive) {
    impl_->rebuild_lod(tolerance_px * impl_->world_per_pixel());
  } else {
    impl_->lod_tolerance_m = 0.0;  // the next render builds the still picture's
  }
  impl_->update_line_visibility();
}

void TrackScene::set_simplify_still_picture(bool simplify) {
  impl_->simplify_still = simplify;
  impl_->lod_tolerance_m = 0.0;
  impl_->update_line_visibility();
}

bool TrackScene::interactive() const {
  return impl_->interactive;
}

std::size_t TrackScene::drawn_point_count() const {
  return impl_->interactive || impl_->still_simplified() ? impl_->lod_count
                                                         : impl_->scene_points.size();
}

void TrackScene::reset_camera() {
  vtkCamera* camera = impl_->renderer->GetActiveCamera();
  const std::array<double, 6> bounds = impl_->scene_bounds();
  const Eigen::Vector3d centre{(bounds[0] + bounds[1]) / 2, (bounds[2] + bounds[3]) / 2,
                               (bounds[4] + bounds[5]) / 2};
  // From the south-south-west and above, so north is "into" the picture and east to the right.
  const Eigen::Vector3d from = Eigen::Vector3d(-0.35, -1.0, 0.5).normalized();
  camera->SetFocalPoint(centre.x(), centre.y(), centre.z());
  camera->SetPosition(centre.x() + from.x(), centre.y() + from.y(), centre.z() + from.z());
  camera->SetViewUp(0.0, 0.0, 1.0);
  std::array<double, 6> copy = bounds;
  impl_->renderer->ResetCamera(copy.data());
  // The legend takes the right edge: centre the track in what is left of the picture.
  camera->SetWindowCenter(0.12, 0.0);
  camera->Zoom(1.05);
  impl_->renderer->ResetCameraClippingRange();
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

// World to display pixels for the renderer's current camera and viewport.
class DisplayProjection {
 public:
  explicit DisplayProjection(vtkRenderer* renderer) {
    const int* size = renderer->GetSize();
    width_px_ = size[0];
    height_px_ = size[1];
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
    return Eigen::Vector2d{(clip.x() / clip.w() + 1.0) * 0.5 * width_px_,
                           (clip.y() / clip.w() + 1.0) * 0.5 * height_px_};
  }

 private:
  Eigen::Matrix4d world_to_clip_;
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
  const auto& points = impl_->scene_points;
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
  if (!project.valid() || index >= impl_->scene_points.size()) return std::nullopt;
  return project(impl_->scene_points[index]);
}

}  // namespace divenav::ui
