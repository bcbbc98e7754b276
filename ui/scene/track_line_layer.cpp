#include "scene/track_line_layer.hpp"

#include <vtkActor.h>
#include <vtkDoubleArray.h>
#include <vtkLookupTable.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTextProperty.h>
#include <vtkVariant.h>

#include <cmath>

#include "scene/vtk_helpers.hpp"

namespace divenav::ui {

TrackLineLayer::TrackLineLayer() {
  for (vtkActor* line : {full_actor_.Get(), lod_actor_.Get()}) {
    line->GetProperty()->SetLineWidth(2.0f);
    line->GetProperty()->SetLighting(false);
  }
  full_actor_->SetMapper(full_mapper_);
  lod_actor_->SetMapper(lod_mapper_);
  for (vtkPolyDataMapper* mapper : {full_mapper_.Get(), lod_mapper_.Get()}) {
    mapper->SetLookupTable(lut_);
    mapper->SetScalarModeToUsePointData();
    mapper->SetColorModeToMapScalars();
    mapper->UseLookupTableScalarRangeOn();
    mapper->ScalarVisibilityOn();
  }
  legend_->SetLookupTable(lut_);
  legend_->SetOrientationToVertical();
  // The overlay's legend column: the whole of it (the 3-D picture is beside it, not under it).
  legend_->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  legend_->SetPosition(0.06, 0.50);
  legend_->SetWidth(0.45);
  // Tick labels before the bar, so a mode legend's annotations (drawn opposite) come after it.
  legend_->SetTextPositionToPrecedeScalarBar();
  legend_->SetHeight(0.45);
  legend_->SetBarRatio(0.4);
  legend_->SetVerticalTitleSeparation(10);  // the title clear of the top label
  legend_->SetMaximumWidthInPixels(140);
  legend_->SetMaximumHeightInPixels(320);
  legend_->SetDrawAnnotations(true);
  legend_->UnconstrainedFontSizeOn();
  for (vtkTextProperty* text : {legend_->GetTitleTextProperty(), legend_->GetLabelTextProperty(),
                                legend_->GetAnnotationTextProperty()}) {
    set_text_style(text, 13);
  }
  legend_->GetTitleTextProperty()->SetFontSize(14);
  legend_->GetTitleTextProperty()->BoldOn();
  update_visibility();
}

TrackLineLayer::~TrackLineLayer() = default;

void TrackLineLayer::add_to(vtkRenderer* scene, vtkRenderer* overlay) {
  scene->AddActor(full_actor_);
  scene->AddActor(lod_actor_);
  overlay->AddActor2D(legend_);
}

void TrackLineLayer::set_geometry(std::shared_ptr<const TrackGeometry> geometry) {
  geometry_ = std::move(geometry);
  interactive_ = false;
  full_built_ = false;
  lod_tolerance_m_ = 0.0;
  full_mapper_->RemoveAllInputs();
  lod_mapper_->RemoveAllInputs();
  rebuild_lookup_table();
  update_visibility();
}

void TrackLineLayer::set_colouring(TrackColouring colouring) {
  if (colouring == colouring_) return;
  colouring_ = colouring;
  rebuild_lookup_table();
  full_built_ = false;
  if (lod_tolerance_m_ > 0.0) rebuild_lod(lod_tolerance_m_);
  update_visibility();
}

void TrackLineLayer::set_interactive(bool interactive, double tolerance_m) {
  interactive_ = interactive && geometry_ && !geometry_->empty();
  if (interactive_) {
    rebuild_lod(tolerance_m);
  } else {
    lod_tolerance_m_ = 0.0;  // the next render builds the still picture's
  }
  update_visibility();
}

void TrackLineLayer::set_simplify_still_picture(bool simplify) {
  simplify_still_ = simplify;
  lod_tolerance_m_ = 0.0;
  update_visibility();
}

bool TrackLineLayer::still_simplified() const {
  return simplify_still_ && geometry_ && geometry_->points.size() > kSimplifyStillAbovePoints;
}

std::size_t TrackLineLayer::drawn_point_count() const {
  if (!geometry_) return 0;
  return interactive_ || still_simplified() ? lod_count_ : geometry_->points.size();
}

void TrackLineLayer::update_visibility() {
  const bool has_track = geometry_ && !geometry_->empty();
  const bool simplified = interactive_ || still_simplified();
  if (has_track && !simplified && !full_built_) build_full_line();
  lod_actor_->SetVisibility(has_track && simplified);
  full_actor_->SetVisibility(has_track && !simplified);
  legend_->SetVisibility(has_track);
}

void TrackLineLayer::refresh_still_lod(double world_per_px) {
  if (interactive_ || !still_simplified()) return;
  const double wanted_m = kStillTolerance_px * world_per_px;
  // Finer when zoomed in; coarser only when it saves much (a zoom out by 1.5x).
  if (lod_tolerance_m_ > 0.0 && wanted_m >= lod_tolerance_m_ && wanted_m < 1.5 * lod_tolerance_m_)
    return;
  rebuild_lod(wanted_m);
}

void TrackLineLayer::rebuild_lod(double tolerance_m) {
  if (!geometry_ || geometry_->empty()) return;
  const std::vector<std::size_t> kept = geometry_->lod.select(tolerance_m);
  vtkSmartPointer<vtkPolyData> line = make_polyline(geometry_->points, &kept);
  line->GetPointData()->SetScalars(make_scalars(geometry_->values(colouring_), &kept));
  lod_mapper_->SetInputData(line);
  lod_count_ = kept.size();
  lod_tolerance_m_ = tolerance_m;
}

void TrackLineLayer::build_full_line() {
  vtkSmartPointer<vtkPolyData> line = make_polyline(geometry_->points, nullptr);
  line->GetPointData()->SetScalars(make_scalars(geometry_->values(colouring_), nullptr));
  full_mapper_->SetInputData(line);
  full_built_ = true;
}

void TrackLineLayer::rebuild_lookup_table() {
  lut_->ResetAnnotations();
  legend_->SetTitle(colouring_title(colouring_).c_str());
  if (!geometry_ || geometry_->empty()) return;
  if (colouring_ == TrackColouring::mode) {
    // Indexed lookup: the k-th annotation takes the k-th table colour.
    const std::vector<MotionMode>& shown = geometry_->modes;
    lut_->IndexedLookupOn();
    lut_->SetNumberOfTableValues(static_cast<vtkIdType>(shown.size()));
    for (std::size_t k = 0; k < shown.size(); ++k) {
      const Rgb c = mode_colour(shown[k]);
      lut_->SetTableValue(static_cast<vtkIdType>(k), c.r / 255.0, c.g / 255.0, c.b / 255.0, 1.0);
      lut_->SetAnnotation(vtkVariant(static_cast<int>(shown[k])), std::string(to_string(shown[k])));
    }
    lut_->SetTableRange(0.0, 3.0);
  } else {
    const ColourRange& range = geometry_->range(colouring_);
    legend_->SetNumberOfLabels(
        static_cast<int>(std::lround((range.high - range.low) / range.step)) + 1);
    legend_->SetLabelFormat(range.step < 1.0 ? (range.step < 0.1 ? "%.2f" : "%.1f") : "%.0f");
    lut_->IndexedLookupOff();
    lut_->SetNumberOfTableValues(256);
    for (int k = 0; k < 256; ++k) {
      const Rgb c = sequential_colour(k / 255.0);
      lut_->SetTableValue(k, c.r / 255.0, c.g / 255.0, c.b / 255.0, 1.0);
    }
    lut_->SetNanColor(0.6, 0.6, 0.6, 1.0);
    lut_->SetTableRange(range.low, range.high);
  }
  lut_->Build();
}

}  // namespace divenav::ui
