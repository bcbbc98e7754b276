#include "views/timeline_bar.hpp"

#include <QComboBox>
#include <QElapsedTimer>
#include <QHBoxLayout>
#include <QLabel>
#include <QSlider>
#include <QStyle>
#include <QTimer>
#include <QToolButton>
#include <cmath>

#include "geo/georeference.hpp"
#include "models/dive_document.hpp"
#include "models/series_sampling.hpp"
#include "models/text_format.hpp"
#include "models/time_cursor.hpp"
#include "window/step_trace.hpp"

namespace divenav::ui {

namespace {
constexpr int kFrameInterval_ms = 40;  // 25 cursor steps per second while playing
constexpr int kSliderSteps_per_s = 10;
QString q(const std::string& s) {
  return QString::fromStdString(s);
}
}  // namespace

TimelineBar::TimelineBar(DiveDocument* document, TimeCursor* cursor, QWidget* parent)
    : QWidget(parent), document_(document), cursor_(cursor) {
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(6, 2, 6, 2);
  play_ = new QToolButton(this);
  play_->setObjectName("play");
  play_->setCheckable(true);
  play_->setIcon(style()->standardIcon(QStyle::SP_MediaPlay));
  play_->setToolTip(tr("Replay the dive (Space)"));
  layout->addWidget(play_);
  speed_ = new QComboBox(this);
  speed_->setObjectName("play_speed");
  for (const int speed : {1, 10, 30, 60, 120, 300}) speed_->addItem(tr("%1×").arg(speed), speed);
  speed_->setCurrentIndex(2);
  speed_->setToolTip(tr("Replay speed: dive seconds per real second"));
  layout->addWidget(speed_);
  slider_ = new QSlider(Qt::Horizontal, this);
  slider_->setObjectName("time_slider");
  slider_->setMinimumWidth(200);
  layout->addWidget(slider_, 1);
  clock_ = new QLabel(this);
  clock_->setMinimumWidth(70);
  QFont mono = clock_->font();
  mono.setBold(true);
  clock_->setFont(mono);
  layout->addWidget(clock_);
  position_ = new QLabel(this);
  position_->setObjectName("cursor_position");
  position_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(position_, 2);
  timer_ = new QTimer(this);
  timer_->setInterval(kFrameInterval_ms);

  connect(play_, &QToolButton::toggled, this, &TimelineBar::set_playing);
  connect(timer_, &QTimer::timeout, this, &TimelineBar::advance);
  connect(slider_, &QSlider::valueChanged, this, [this](int value) {
    if (slider_->isSliderDown() || slider_->hasFocus()) {
      cursor_->set_time_s(cursor_->start_s() + static_cast<double>(value) / kSliderSteps_per_s);
    }
  });
  connect(slider_, &QSlider::sliderMoved, this, [this](int value) {
    cursor_->set_time_s(cursor_->start_s() + static_cast<double>(value) / kSliderSteps_per_s);
  });
  connect(document_, &DiveDocument::changed, this, &TimelineBar::on_document_changed);
  connect(cursor_, &TimeCursor::moved, this, &TimelineBar::on_cursor_moved);
  on_document_changed();
}

TimelineBar::~TimelineBar() = default;

bool TimelineBar::playing() const {
  return timer_->isActive();
}

QString TimelineBar::position_text() const {
  return clock_->text() + "  " + position_->text();
}

void TimelineBar::set_playing(bool playing) {
  if (playing && document_->empty()) playing = false;
  if (playing && cursor_->time_s() >= cursor_->end_s()) cursor_->set_time_s(cursor_->start_s());
  if (playing) {
    play_clock_.start();
    timer_->start();
  } else {
    timer_->stop();
  }
  const QSignalBlocker block(play_);
  play_->setChecked(playing);
  play_->setIcon(style()->standardIcon(playing ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
}

void TimelineBar::toggle_playing() {
  set_playing(!playing());
}

void TimelineBar::step(double seconds) {
  cursor_->set_time_s(cursor_->time_s() + seconds);
}

void TimelineBar::advance() {
  // Dive time follows the wall clock, however slowly the views manage to redraw.
  const double elapsed_s = static_cast<double>(play_clock_.restart()) / 1000.0;
  const double speed = speed_->currentData().toDouble();
  step(speed * elapsed_s);
  if (cursor_->time_s() >= cursor_->end_s()) set_playing(false);
}

void TimelineBar::on_document_changed() {
  const StepTrace step("timeline takes the dive");
  set_playing(false);
  const DiveData& data = *document_->data();
  georeference_.reset();
  if (data.track.origin) {
    georeference_ =
        std::make_unique<Georeference>(data.track.origin->lat_deg, data.track.origin->lon_deg);
  }
  const double span_s = data.track.size() ? data.track.t_s.back() - data.track.t_s.front() : 0.0;
  const QSignalBlocker block(slider_);
  slider_->setRange(0, static_cast<int>(std::lround(span_s * kSliderSteps_per_s)));
  slider_->setPageStep(60 * kSliderSteps_per_s);
  play_->setEnabled(data.track.size() > 0);
  on_cursor_moved(cursor_->time_s());
}

void TimelineBar::on_cursor_moved(double time_s) {
  const Track& track = document_->track();
  if (track.size() == 0) {
    clock_->clear();
    position_->setText(tr("No dive loaded"));
    return;
  }
  {
    const QSignalBlocker block(slider_);
    slider_->setValue(
        static_cast<int>(std::lround((time_s - track.t_s.front()) * kSliderSteps_per_s)));
  }
  const std::size_t i = nearest_index(track.t_s, time_s);
  const Eigen::Vector3d& p = track.position_enu_m[i];
  clock_->setText(q(format_clock(track.t_s[i] - track.t_s.front())));
  QString where = tr("depth %1 m · %2 m E, %3 m N")
                      .arg(q(format_number(track.depth_m[i], 1)), q(format_number(p.x(), 1)),
                           q(format_number(p.y(), 1)));
  if (georeference_) {
    const LatLon ll = georeference_->to_lat_lon(p.x(), p.y());
    where += " · " + q(format_lat_lon(ll.lat_deg, ll.lon_deg));
  } else {
    where += tr(" · lat/lon unknown (no GPS fix)");
  }
  where += tr(" · %1 · heading %2°")
               .arg(QString::fromUtf8(std::string(to_string(track.mode[i])).c_str()),
                    q(format_number(track.heading_deg[i], 0)));
  position_->setText(where);
}

}  // namespace divenav::ui
