#pragma once
// The planning mode's editor (issue 13): the main fields of a divenav-plan — water, gradient
// factors, rates, SAC, the gases, optional levels, and the route (origin, swim speed, stride,
// current, uncertainties, and the legs table: course, distance, depth) — and under them the
// slate figures the core planner returns (steer, reciprocal, time, kicks, runtime, each leg's
// 95 % end ellipse; runtime, no-stop limit, stops, gas), with the per-leg drift against an
// open dive. Every edit goes to the PlanDocument, which evaluates it in the background.
#include <QWidget>
#include <functional>

#include "plan/plan_file.hpp"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QTableWidget;

namespace divenav::ui {

class PlanDocument;

class PlanEditor : public QWidget {
  Q_OBJECT
 public:
  explicit PlanEditor(PlanDocument* document, QWidget* parent = nullptr);

  // Fills every field from `plan` without counting it as an edit.
  void show_plan(const DivePlan& plan);
  // The plan the fields describe now.
  [[nodiscard]] DivePlan plan_from_fields() const;

  [[nodiscard]] QTableWidget* legs_table() const { return legs_; }
  [[nodiscard]] QTableWidget* slate_table() const { return slate_; }
  [[nodiscard]] QLabel* figures_label() const { return figures_; }

  // A plan to start from: a 100 m square at 18 m on air in a 0.1 m/s current.
  [[nodiscard]] static DivePlan starter_plan();

 private:
  QWidget* build_general();
  QWidget* build_route();
  QWidget* build_tables();
  QWidget* build_results();
  void edited();
  void show_evaluation(bool from_file);
  void fill_slate();

  PlanDocument* document_;
  bool filling_ = false;  // show_plan is setting the fields: not an edit
  QComboBox* water_;
  QDoubleSpinBox *gf_low_, *gf_high_, *descent_, *ascent_, *sac_bottom_, *sac_deco_;
  QCheckBox* has_origin_;
  QDoubleSpinBox *lat_, *lon_, *swim_, *stride_, *current_, *towards_;
  QDoubleSpinBox *bias_, *steering_, *stride_sd_, *current_sd_;
  QTableWidget* gases_;
  QTableWidget* levels_;
  QTableWidget* legs_;
  QTableWidget* slate_;
  QLabel* figures_;
  DivePlan hidden_;  // the plan last shown: keeps what has no field here
};

}  // namespace divenav::ui
