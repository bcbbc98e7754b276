#include "views/summary_panel.hpp"

#include <QFormLayout>
#include <QLabel>
#include <QVBoxLayout>
#include <cmath>

#include "models/dive_document.hpp"
#include "models/text_format.hpp"
#include "views/whole_row_scroll_area.hpp"
#include "window/step_trace.hpp"

namespace divenav::ui {

namespace {
QString q(const std::string& s) {
  return QString::fromStdString(s);
}
}  // namespace

SummaryPanel::SummaryPanel(DiveDocument* document, QWidget* parent)
    : QWidget(parent), document_(document) {
  setAutoFillBackground(true);
  // The figures scroll when the dock is short, instead of being squeezed over each other, and
  // only whole rows show (at 1280x800 the dock holds about eight).
  auto* outer = new QVBoxLayout(this);
  outer->setContentsMargins(0, 0, 0, 0);
  auto* scroll = new WholeRowScrollArea(this);
  scroll->setObjectName("summary_scroll");
  scroll->setFrameShape(QFrame::NoFrame);
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  outer->addWidget(scroll);
  content_ = new QWidget(scroll);
  content_->setObjectName("summary_content");
  auto* layout = new QVBoxLayout(content_);
  title_ = new QLabel(content_);
  title_->setWordWrap(true);
  QFont bold = title_->font();
  bold.setBold(true);
  bold.setPointSizeF(bold.pointSizeF() * 1.1);
  title_->setFont(bold);
  layout->addWidget(title_);
  figures_ = new QFormLayout();
  figures_->setLabelAlignment(Qt::AlignLeft);
  // Values wrap below their label when the dock is narrow, rather than running off its edge.
  figures_->setRowWrapPolicy(QFormLayout::WrapLongRows);
  figures_->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
  figures_->setVerticalSpacing(4);
  layout->addLayout(figures_);
  notes_ = new QVBoxLayout();
  notes_->setSpacing(4);
  layout->addLayout(notes_);
  layout->addStretch(1);
  scroll->set_content(content_);
  connect(document_, &DiveDocument::changed, this, &SummaryPanel::on_document_changed);
  on_document_changed();
}

QString SummaryPanel::text() const {
  QStringList lines{title_->text()};
  for (int row = 0; row < figures_->rowCount(); ++row) {
    auto* label = qobject_cast<QLabel*>(figures_->itemAt(row, QFormLayout::LabelRole)->widget());
    auto* value = qobject_cast<QLabel*>(figures_->itemAt(row, QFormLayout::FieldRole)->widget());
    if (label && value) lines << label->text() + " " + value->text();
  }
  for (const QLabel* note : note_labels_) lines << note->text();
  return lines.join('\n');
}

std::vector<QLabel*> SummaryPanel::labels() const {
  std::vector<QLabel*> out{title_};
  for (int row = 0; row < figures_->rowCount(); ++row) {
    for (const auto role : {QFormLayout::LabelRole, QFormLayout::FieldRole}) {
      if (QLayoutItem* item = figures_->itemAt(row, role)) {
        if (auto* label = qobject_cast<QLabel*>(item->widget())) out.push_back(label);
      }
    }
  }
  out.insert(out.end(), note_labels_.begin(), note_labels_.end());
  return out;
}

void SummaryPanel::on_document_changed() {
  const StepTrace step("summary takes the dive");
  while (figures_->rowCount() > 0) figures_->removeRow(0);
  const DiveData& data = *document_->data();
  title_->setText(data.title.empty() ? tr("No dive loaded") : q(data.title));
  if (!data.summary || data.track.size() == 0) {
    show_notes({});
    return;
  }
  const DiveSummary& s = *data.summary;
  const QString unknown = tr("not available");
  const auto add = [this](const QString& label, const QString& value) {
    auto* value_label = new QLabel(value, content_);
    value_label->setTextInteractionFlags(Qt::TextSelectableByMouse);
    value_label->setWordWrap(true);
    figures_->addRow(new QLabel(label, content_), value_label);
  };
  add(tr("Duration:"), q(format_duration(s.duration_s)));
  add(tr("Distance swum:"), q(format_number(s.distance_m, 0)) + tr(" m (horizontal)"));
  add(tr("Maximum depth:"), q(format_number(s.max_depth_m, 1)) + tr(" m"));
  add(tr("Fin kicks:"), data.summary_from_track_only ? unknown + tr(" (track without its summary)")
                                                     : QString::number(s.kicks));
  add(tr("Final uncertainty:"), tr("%1 m × %2 m (95% ellipse semi-axes)")
                                    .arg(q(format_number(s.final_ellipse.semi_major_m, 1)),
                                         q(format_number(s.final_ellipse.semi_minor_m, 1))));
  if (s.final_lat_lon) {
    add(tr("Exit position:"),
        q(format_lat_lon(s.final_lat_lon->lat_deg, s.final_lat_lon->lon_deg)));
  } else {
    add(tr("Exit position:"),
        tr("%1 m E, %2 m N of the entry (no GPS fix: latitude/longitude unknown)")
            .arg(q(format_number(s.final_position_enu_m.x(), 1)),
                 q(format_number(s.final_position_enu_m.y(), 1))));
  }
  if (s.stride_m) {
    add(tr("Stride (estimated):"), tr("%1 ± %2 m per kick")
                                       .arg(q(format_number(*s.stride_m, 2)),
                                            q(format_number(s.stride_sigma_m.value_or(NAN), 2))));
  }
  if (s.current_en_mps) {
    const double speed = s.current_en_mps->norm();
    const double towards = std::fmod(
        std::atan2(s.current_en_mps->x(), s.current_en_mps->y()) * 180 / M_PI + 360.0, 360.0);
    add(tr("Current (estimated):"),
        tr("%1 m/s towards %2°").arg(q(format_number(speed, 3)), q(format_number(towards, 0))));
  }
  QStringList notes;
  for (const FastAscent& ascent : data.fast_ascents) {
    notes << tr("⚠ Ascent faster than 10 m/min at %1 for %2 s (peak %3 m/min)")
                 .arg(q(format_clock(ascent.start_s - data.track.t_s.front())))
                 .arg(ascent.end_s - ascent.start_s, 0, 'f', 0)
                 .arg(ascent.peak_m_per_min, 0, 'f', 1);
  }
  for (const std::string& warning : s.warnings) notes << tr("⚠ ") + q(warning);
  for (const std::string& missing : s.not_estimated) notes << tr("Not estimated: ") + q(missing);
  for (const std::string& note : data.notes) notes << tr("Note: ") + q(note);
  if (notes.isEmpty()) notes << tr("No warnings.");
  show_notes(notes);
}

void SummaryPanel::show_notes(const QStringList& notes) {
  for (QLabel* label : note_labels_) delete label;
  note_labels_.clear();
  for (const QString& note : notes) {
    auto* label = new QLabel(note, content_);
    label->setObjectName("summary_note");
    label->setWordWrap(true);
    label->setTextFormat(Qt::PlainText);
    label->setAlignment(Qt::AlignTop | Qt::AlignLeft);
    label->setTextInteractionFlags(Qt::TextSelectableByMouse);
    notes_->addWidget(label);
    note_labels_.push_back(label);
  }
}

}  // namespace divenav::ui
