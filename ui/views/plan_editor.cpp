#include "views/plan_editor.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QScrollArea>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>
#include <cmath>

#include "window/plan_document.hpp"

namespace divenav::ui {

namespace {

QDoubleSpinBox* spin(double low, double high, double step, int decimals, const QString& suffix) {
  auto* box = new QDoubleSpinBox;
  box->setRange(low, high);
  box->setSingleStep(step);
  box->setDecimals(decimals);
  box->setSuffix(suffix);
  box->setKeyboardTracking(false);  // one edit per value typed, not per key
  return box;
}

QTableWidget* table(const QStringList& headers, const char* name) {
  auto* t = new QTableWidget(0, static_cast<int>(headers.size()));
  t->setObjectName(name);
  t->setHorizontalHeaderLabels(headers);
  t->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  t->verticalHeader()->setDefaultSectionSize(22);
  t->setMinimumHeight(90);
  return t;
}

// A row of numbers; EditRole doubles get the table's spin-box editor.
void set_row(QTableWidget* t, int row, const std::vector<double>& values) {
  for (int c = 0; c < static_cast<int>(values.size()); ++c) {
    auto* item = new QTableWidgetItem;
    item->setData(Qt::EditRole, values[static_cast<std::size_t>(c)]);
    t->setItem(row, c, item);
  }
}

double cell(const QTableWidget* t, int row, int column) {
  const QTableWidgetItem* item = t->item(row, column);
  return item ? item->data(Qt::EditRole).toDouble() : 0.0;
}

QString clock(double seconds) {
  const long s = std::lround(seconds);
  return QString("%1:%2").arg(s / 60).arg(s % 60, 2, 10, QChar('0'));
}

QString heading(double deg) {
  return QString("%1°").arg(std::lround(deg) % 360, 3, 10, QChar('0'));
}

// Two fields side by side on one form row (e.g. low / high).
void add_pair(QFormLayout* form, const QString& label, QWidget* first, QWidget* second) {
  auto* row = new QHBoxLayout;
  row->addWidget(first);
  row->addWidget(second);
  form->addRow(label, row);
}

// Add / remove buttons under a table; `fresh` is the row a new one starts as.
QWidget* with_buttons(QTableWidget* t, const std::vector<double>& fresh,
                      const std::function<void()>& edited) {
  auto* box = new QWidget;
  auto* layout = new QVBoxLayout(box);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(t);
  auto* row = new QHBoxLayout;
  auto* add = new QPushButton(QObject::tr("Add"));
  auto* remove = new QPushButton(QObject::tr("Remove"));
  add->setObjectName(t->objectName() + "_add");
  row->addWidget(add);
  row->addWidget(remove);
  row->addStretch();
  layout->addLayout(row);
  QObject::connect(add, &QPushButton::clicked, t, [t, fresh, edited] {
    const int at = t->rowCount();
    t->insertRow(at);
    set_row(t, at, fresh);
    edited();
  });
  QObject::connect(remove, &QPushButton::clicked, t, [t, edited] {
    const int at = t->currentRow() >= 0 ? t->currentRow() : t->rowCount() - 1;
    if (at < 0) return;
    t->removeRow(at);
    edited();
  });
  return box;
}

}  // namespace

PlanEditor::PlanEditor(PlanDocument* document, QWidget* parent)
    : QWidget(parent), document_(document) {
  setObjectName("plan_editor");
  // The fields scroll; the slate figures stay in view under them.
  auto* content = new QWidget;
  auto* layout = new QVBoxLayout(content);
  layout->addWidget(build_general());
  layout->addWidget(build_route());
  layout->addWidget(build_tables());
  layout->addStretch();
  auto* scroll = new QScrollArea;
  scroll->setWidget(content);
  scroll->setWidgetResizable(true);
  auto* splitter = new QSplitter(Qt::Vertical, this);
  splitter->addWidget(scroll);
  splitter->addWidget(build_results());
  splitter->setStretchFactor(0, 1);
  splitter->setStretchFactor(1, 1);
  auto* outer = new QVBoxLayout(this);
  outer->setContentsMargins(0, 0, 0, 0);
  outer->addWidget(splitter);
  connect(document_, &PlanDocument::evaluated, this, &PlanEditor::show_evaluation);
  for (QDoubleSpinBox* box : findChildren<QDoubleSpinBox*>())
    connect(box, &QDoubleSpinBox::valueChanged, this, &PlanEditor::edited);
  connect(water_, &QComboBox::currentIndexChanged, this, &PlanEditor::edited);
  connect(has_origin_, &QCheckBox::toggled, this, &PlanEditor::edited);
  for (QTableWidget* t : {gases_, levels_, legs_})
    connect(t, &QTableWidget::itemChanged, this, &PlanEditor::edited);
}

QWidget* PlanEditor::build_general() {
  auto* group = new QGroupBox(tr("Dive"));
  auto* form = new QFormLayout(group);
  water_ = new QComboBox;
  water_->addItems({tr("salt"), tr("fresh")});
  form->addRow(tr("Water"), water_);
  gf_low_ = spin(1, 150, 5, 0, " %");
  gf_high_ = spin(1, 150, 5, 0, " %");
  add_pair(form, tr("Gradient factors low / high"), gf_low_, gf_high_);
  descent_ = spin(0.1, 100, 1, 1, " m/min");
  ascent_ = spin(0.1, 100, 1, 1, " m/min");
  add_pair(form, tr("Descent / ascent"), descent_, ascent_);
  sac_bottom_ = spin(1, 100, 1, 1, " L/min");
  sac_deco_ = spin(1, 100, 1, 1, " L/min");
  add_pair(form, tr("SAC bottom / deco"), sac_bottom_, sac_deco_);
  return group;
}

QWidget* PlanEditor::build_route() {
  auto* group = new QGroupBox(tr("Route"));
  auto* form = new QFormLayout(group);
  has_origin_ = new QCheckBox(tr("known"));
  lat_ = spin(-90, 90, 0.0001, 6, "°");
  lon_ = spin(-180, 180, 0.0001, 6, "°");
  auto* origin = new QHBoxLayout;
  origin->addWidget(has_origin_);
  origin->addWidget(lat_);
  origin->addWidget(lon_);
  form->addRow(tr("Origin lat / lon"), origin);
  swim_ = spin(0.01, 5, 0.05, 2, " m/s");
  stride_ = spin(0.05, 5, 0.05, 2, " m/kick");
  add_pair(form, tr("Swim speed / stride"), swim_, stride_);
  current_ = spin(0, 5, 0.05, 2, " m/s");
  towards_ = spin(-360, 360, 5, 0, "°");
  add_pair(form, tr("Current / towards"), current_, towards_);
  bias_ = spin(0, 90, 0.5, 1, "°");
  steering_ = spin(0, 90, 0.5, 1, "°");
  add_pair(form, tr("1σ compass / steering error"), bias_, steering_);
  stride_sd_ = spin(0, 5, 0.01, 2, " m");
  current_sd_ = spin(0, 5, 0.01, 2, " m/s");
  add_pair(form, tr("1σ stride / current"), stride_sd_, current_sd_);
  return group;
}

QWidget* PlanEditor::build_tables() {
  auto* group = new QGroupBox(tr("Legs, gases and levels"));
  auto* layout = new QVBoxLayout(group);
  const auto changed = [this] { edited(); };
  legs_ = table({tr("Course °"), tr("Distance m"), tr("Depth m")}, "plan_legs");
  layout->addWidget(new QLabel(tr("Legs (the ground track wanted)")));
  layout->addWidget(with_buttons(legs_, {90.0, 50.0, 18.0}, changed));
  gases_ = table({tr("O₂ %"), tr("He %"), tr("Cylinder L"), tr("Start bar")}, "plan_gases");
  layout->addWidget(new QLabel(tr("Gases (the first is the bottom gas)")));
  layout->addWidget(with_buttons(gases_, {50.0, 0.0, 7.0, 200.0}, changed));
  levels_ = table({tr("Depth m"), tr("Runtime at end min")}, "plan_levels");
  layout->addWidget(new QLabel(tr("Levels (leave empty to follow the legs)")));
  layout->addWidget(with_buttons(levels_, {18.0, 40.0}, changed));
  return group;
}

QWidget* PlanEditor::build_results() {
  auto* group = new QGroupBox(tr("Slate (from the planner)"));
  auto* layout = new QVBoxLayout(group);
  figures_ = new QLabel(tr("No plan yet: File > New plan or Open plan."));
  figures_->setObjectName("plan_figures");
  figures_->setWordWrap(true);
  figures_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(figures_);
  slate_ = table({tr("Leg"), tr("Depth"), tr("Course"), tr("Steer"), tr("Recip."), tr("Time"),
                  tr("Kicks"), tr("Run"), tr("95 % end"), tr("Drift")},
                 "plan_slate");
  slate_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  slate_->verticalHeader()->hide();  // the Leg column numbers the rows
  slate_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  slate_->setMinimumHeight(140);
  layout->addWidget(slate_);
  return group;
}

DivePlan PlanEditor::starter_plan() {
  DivePlan plan;
  plan.deco.gf = {0.30, 0.85};
  plan.deco.gases = {BreathingGas{}};
  plan.cylinders = {Cylinder{}};
  PlanRoute route;
  route.swim_mps = 0.4;
  route.stride_m = 1.0;
  route.current = {0.1, 90.0};
  route.heading_bias_deg = 3.0;
  route.heading_leg_deg = 5.0;
  route.stride_sd_m = 0.05;
  route.current_sigma_mps = 0.03;
  for (const double course : {0.0, 90.0, 180.0, 270.0}) route.legs.push_back({course, 100.0, 18.0});
  plan.route = route;
  plan.levels_from_route = true;
  return plan;
}

void PlanEditor::show_plan(const DivePlan& plan) {
  filling_ = true;
  water_->setCurrentIndex(plan.deco.water.density_kg_l >= 1.015 ? 0 : 1);
  gf_low_->setValue(plan.deco.gf.low * 100.0);
  gf_high_->setValue(plan.deco.gf.high * 100.0);
  descent_->setValue(plan.deco.descent_m_min);
  ascent_->setValue(plan.deco.ascent_m_min);
  sac_bottom_->setValue(plan.gas.bottom_sac_l_min);
  sac_deco_->setValue(plan.gas.deco_sac_l_min);
  const PlanRoute route = plan.route.value_or(PlanRoute{});
  has_origin_->setChecked(route.origin.has_value());
  lat_->setValue(route.origin ? route.origin->lat_deg : 0.0);
  lon_->setValue(route.origin ? route.origin->lon_deg : 0.0);
  swim_->setValue(route.swim_mps);
  stride_->setValue(route.stride_m);
  current_->setValue(route.current.speed_mps);
  towards_->setValue(route.current.towards_deg);
  bias_->setValue(route.heading_bias_deg.value_or(0.0));
  steering_->setValue(route.heading_leg_deg.value_or(0.0));
  stride_sd_->setValue(route.stride_sd_m.value_or(0.0));
  current_sd_->setValue(route.current_sigma_mps.value_or(0.0));
  legs_->setRowCount(static_cast<int>(route.legs.size()));
  for (std::size_t i = 0; i < route.legs.size(); ++i) {
    const NavLeg& leg = route.legs[i];
    set_row(legs_, static_cast<int>(i), {leg.course_deg, leg.distance_m, leg.depth_m});
  }
  gases_->setRowCount(static_cast<int>(plan.deco.gases.size()));
  for (std::size_t i = 0; i < plan.deco.gases.size(); ++i) {
    const Cylinder c = i < plan.cylinders.size() ? plan.cylinders[i] : Cylinder{};
    set_row(
        gases_, static_cast<int>(i),
        {100.0 * plan.deco.gases[i].o2, 100.0 * plan.deco.gases[i].he, c.volume_l, c.pressure_bar});
  }
  const std::vector<Level> levels = plan.levels_from_route ? std::vector<Level>{} : plan.levels;
  levels_->setRowCount(static_cast<int>(levels.size()));
  for (std::size_t i = 0; i < levels.size(); ++i)
    set_row(levels_, static_cast<int>(i), {levels[i].depth_m, levels[i].runtime_end_s / 60.0});
  hidden_ = plan;
  filling_ = false;
}

DivePlan PlanEditor::plan_from_fields() const {
  DivePlan plan = hidden_;  // what the editor has no field for (rates, stops, profiles) is kept
  plan.deco.water.density_kg_l = water_->currentIndex() == 0 ? 1.03 : 1.00;
  if ((hidden_.deco.water.density_kg_l >= 1.015) == (water_->currentIndex() == 0))
    plan.deco.water.density_kg_l = hidden_.deco.water.density_kg_l;
  plan.deco.gf = {gf_low_->value() / 100.0, gf_high_->value() / 100.0};
  plan.deco.descent_m_min = descent_->value();
  plan.deco.ascent_m_min = ascent_->value();
  plan.gas.bottom_sac_l_min = sac_bottom_->value();
  plan.gas.deco_sac_l_min = sac_deco_->value();
  plan.deco.gases.clear();
  plan.cylinders.clear();
  for (int r = 0; r < gases_->rowCount(); ++r) {
    plan.deco.gases.push_back({cell(gases_, r, 0) / 100.0, cell(gases_, r, 1) / 100.0});
    plan.cylinders.push_back({cell(gases_, r, 2), cell(gases_, r, 3)});
  }
  plan.levels.clear();
  for (int r = 0; r < levels_->rowCount(); ++r)
    plan.levels.push_back({cell(levels_, r, 0), 60.0 * cell(levels_, r, 1)});
  plan.levels_from_route = plan.levels.empty();
  plan.route.reset();
  if (legs_->rowCount() > 0) {
    PlanRoute route = hidden_.route.value_or(PlanRoute{});
    route.origin.reset();
    if (has_origin_->isChecked()) route.origin = LatLon{lat_->value(), lon_->value()};
    route.swim_mps = swim_->value();
    route.stride_m = stride_->value();
    route.current = {current_->value(), towards_->value()};
    route.heading_bias_deg = bias_->value();
    route.heading_leg_deg = steering_->value();
    route.stride_sd_m = stride_sd_->value();
    route.current_sigma_mps = current_sd_->value();
    route.legs.clear();
    for (int r = 0; r < legs_->rowCount(); ++r)
      route.legs.push_back({cell(legs_, r, 0), cell(legs_, r, 1), cell(legs_, r, 2)});
    plan.route = route;
  }
  return plan;
}

void PlanEditor::edited() {
  if (filling_) return;
  document_->set_plan(plan_from_fields());
}

void PlanEditor::show_evaluation(bool from_file) {
  const PlanEvaluation& e = document_->evaluation();
  if (from_file && e.plan) show_plan(*e.plan);
  QStringList lines;
  if (!e.error.empty()) {
    lines << QString("<span style='color:#b00020'>%1</span>")
                 .arg(QString::fromStdString(e.error).toHtmlEscaped());
  }
  if (e.plan && e.outcome) {
    const PlanOutcome& o = *e.outcome;
    lines << tr("Runtime %1 · max depth %2 m · no-stop limit at %3 m: %4")
                 .arg(clock(o.deco.runtime_s))
                 .arg(o.deco.max_depth_m, 0, 'f', 1)
                 .arg(e.plan->levels.front().depth_m, 0, 'f', 0)
                 .arg(o.ndl_min ? tr("%1 min").arg(*o.ndl_min) : tr("over 300 min"));
    QStringList stops;
    for (const DecoStop& s : o.deco.stops)
      stops << tr("%1 m %2 min").arg(s.depth_m, 0, 'f', 0).arg(s.duration_s / 60.0, 0, 'f', 0);
    lines << tr("Stops: %1").arg(stops.isEmpty() ? tr("none") : stops.join(", "));
    for (const GasSwitch& s : o.deco.switches) {
      lines << tr("Switch to %1 at %2 m")
                   .arg(QString::fromStdString(
                       e.plan->deco.gases[static_cast<std::size_t>(s.gas)].label()))
                   .arg(s.depth_m, 0, 'f', 0);
    }
    for (std::size_t i = 0; i < o.gas.size(); ++i) {
      const CylinderUse& g = o.gas[i];
      lines << tr("Gas %1 (%2): %3 L used, ends %4 bar, reserve %5 bar%6")
                   .arg(i + 1)
                   .arg(QString::fromStdString(e.plan->deco.gases[i].label()))
                   .arg(g.used_l, 0, 'f', 0)
                   .arg(g.end_bar, 0, 'f', 0)
                   .arg(g.reserve_bar, 0, 'f', 0)
                   .arg(g.below_reserve ? tr(" — <b>below reserve</b>") : QString());
    }
    if (e.comparison && e.comparison->extra_current_en_mps) {
      const Eigen::Vector2d c = *e.comparison->extra_current_en_mps;
      lines << tr("Against the dive: water moved %1 m/s towards %2 beyond the plan's current")
                   .arg(c.norm(), 0, 'f', 2)
                   .arg(heading(std::fmod(std::atan2(c.x(), c.y()) * 180.0 / M_PI + 360.0, 360.0)));
    }
  }
  for (const std::string& note : e.notes)
    lines << QString("<i>%1</i>").arg(QString::fromStdString(note).toHtmlEscaped());
  figures_->setText(lines.join("<br>"));
  fill_slate();
}

void PlanEditor::fill_slate() {
  const PlanEvaluation& e = document_->evaluation();
  const std::size_t legs = e.outcome ? e.outcome->legs.size() : 0;
  slate_->setRowCount(static_cast<int>(legs));
  for (std::size_t k = 0; k < legs; ++k) {
    const LegSolution& l = e.outcome->legs[k];
    const ErrorEllipse& el = e.outcome->ellipses[k].ellipse95;
    const bool has_runtime = e.plan->levels_from_route && k < e.plan->levels.size();
    QString drift = "—";
    if (e.comparison && k < e.comparison->legs.size()) {
      const LegDrift& d = e.comparison->legs[k];
      // "!" marks a turn point reached outside the plan's 95 % ellipse.
      drift =
          tr("%1 m%2").arg(d.end_offset_en_m.norm(), 0, 'f', 0).arg(d.inside_ellipse95 ? "" : " !");
    }
    const QStringList cells = {
        QString::number(k + 1),
        tr("%1 m").arg(l.depth_m, 0, 'f', 0),
        heading(l.course_deg),
        heading(l.steer_deg),
        heading(l.reciprocal_deg),
        clock(l.time_s),
        QString::number(std::lround(l.kicks)),
        has_runtime ? clock(e.plan->levels[k].runtime_end_s) : "—",
        tr("%1×%2 m").arg(el.semi_major_m, 0, 'f', 0).arg(el.semi_minor_m, 0, 'f', 0),
        drift};
    for (int c = 0; c < static_cast<int>(cells.size()); ++c)
      slate_->setItem(static_cast<int>(k), c, new QTableWidgetItem(cells[c]));
  }
}

}  // namespace divenav::ui
