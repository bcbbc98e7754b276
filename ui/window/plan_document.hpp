#pragma once
// The plan being edited in the planning mode: its divenav-plan text (the same file as
// `divenav plan` reads), where it was opened from or saved to, whether it changed since, and
// its evaluation by the core planner, run on a worker thread after every edit (only the newest
// edit's result is kept). A dive opened meanwhile is compared with the plan too.
#include <QObject>
#include <QString>
#include <memory>

#include "models/dive_data.hpp"
#include "models/plan_evaluation.hpp"

template <typename T>
class QFutureWatcher;

namespace divenav::ui {

class PlanDocument : public QObject {
  Q_OBJECT
 public:
  explicit PlanDocument(QObject* parent = nullptr);
  ~PlanDocument() override;  // waits for an evaluation in flight

  [[nodiscard]] bool has_plan() const { return !text_.empty(); }
  [[nodiscard]] const std::string& text() const { return text_; }
  [[nodiscard]] const QString& path() const { return path_; }
  [[nodiscard]] bool modified() const { return modified_; }
  [[nodiscard]] bool busy() const;
  // The newest finished evaluation (empty before the first).
  [[nodiscard]] const PlanEvaluation& evaluation() const { return evaluation_; }

  // An edit: the editor's plan, written as divenav-plan JSON and evaluated.
  void set_plan(const DivePlan& plan);
  // A plan file: read and evaluated in the background (`opened` tells the editor to refill).
  void open(const QString& path);
  // A plan restored from a session (unsaved: no path).
  void restore_text(const std::string& text);
  // Throws std::runtime_error naming the file when it cannot be written.
  void save_to(const QString& path);
  // The dive the plan is compared with (null data or an empty track: none).
  void set_dive(std::shared_ptr<const DiveData> dive);

 signals:
  void evaluated(bool from_file);  // evaluation() is new; from_file: opened or restored
  void changed();                  // text or modified state changed (title, autosave)

 private:
  struct Result;
  void evaluate(std::string text, const QString& name, bool from_file, bool read_file);
  void on_finished();

  std::string text_;
  QString path_;
  bool modified_ = false;
  std::shared_ptr<const DiveData> dive_;
  PlanEvaluation evaluation_;
  QFutureWatcher<std::shared_ptr<Result>>* watcher_;
  unsigned generation_ = 0;
  bool pending_ = false;  // the newest evaluation has not come back yet
};

}  // namespace divenav::ui
