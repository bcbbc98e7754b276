#pragma once
// The 3-D track view: the VTK scene in the adapter widget, with its controls (colour by, depth
// exaggeration, reset view). Drag rotates (trackball), the wheel zooms, shift-drag pans; a click
// on the track moves the time cursor there. While the camera moves the track is drawn at screen
// resolution (level of detail) and at full resolution once it settles.
#include <QWidget>
#include <memory>

#include "scene/track_scene.hpp"

class QComboBox;
class QDoubleSpinBox;
class QTimer;
template <typename T>
class QFutureWatcher;

namespace divenav::ui {

class DiveDocument;
class TimeCursor;
class VtkViewWidget;

class Track3dView : public QWidget {
  Q_OBJECT
 public:
  Track3dView(DiveDocument* document, TimeCursor* cursor, QWidget* parent = nullptr);
  ~Track3dView() override;

  [[nodiscard]] TrackScene& scene() { return *scene_; }
  [[nodiscard]] VtkViewWidget* vtk_widget() const { return vtk_; }
  [[nodiscard]] TrackColouring colouring() const { return scene_->colouring(); }
  // The exaggeration asked for (the scene shows it once its geometry is built).
  [[nodiscard]] double depth_exaggeration() const;
  [[nodiscard]] bool building_geometry() const;
  void set_colouring(TrackColouring colouring);
  void set_depth_exaggeration(double factor);

 public slots:
  void reset_view();

 signals:
  // Colouring or exaggeration changed (the session remembers them).
  void settings_changed();
  // A geometry built in the background for a new exaggeration is on screen.
  void geometry_changed();

 private:
  void on_document_changed();
  void on_cursor_moved(double time_s);
  void begin_interaction();
  void end_interaction();
  void settle();
  void on_clicked(int x_px, int y_px);
  void build_geometry(double factor);
  void on_geometry_built();

  DiveDocument* document_;
  TimeCursor* cursor_;
  std::unique_ptr<TrackScene> scene_;
  VtkViewWidget* vtk_ = nullptr;
  QComboBox* colouring_box_ = nullptr;
  QDoubleSpinBox* exaggeration_box_ = nullptr;
  QTimer* settle_timer_ = nullptr;
  QFutureWatcher<std::shared_ptr<const TrackGeometry>>* geometry_watcher_ = nullptr;
  double wanted_exaggeration_ = 1.0;
};

}  // namespace divenav::ui
