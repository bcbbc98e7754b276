#include "window/plan_document.hpp"

#include <QFileInfo>
#include <QFutureWatcher>
#include <QtConcurrent/QtConcurrentRun>

#include "io/file_text.hpp"
#include "plan/plan_writer.hpp"

namespace divenav::ui {

struct PlanDocument::Result {
  unsigned generation = 0;
  bool from_file = false;
  PlanEvaluation evaluation;
};

PlanDocument::PlanDocument(QObject* parent)
    : QObject(parent), watcher_(new QFutureWatcher<std::shared_ptr<Result>>(this)) {
  connect(watcher_, &QFutureWatcher<std::shared_ptr<Result>>::finished, this,
          &PlanDocument::on_finished);
}

PlanDocument::~PlanDocument() {
  watcher_->waitForFinished();
}

bool PlanDocument::busy() const {
  // Not the watcher's state: a fast run can finish before its result is delivered.
  return pending_;
}

void PlanDocument::set_plan(const DivePlan& plan) {
  std::string text = format_dive_plan(plan);
  if (text == text_) return;
  text_ = text;
  modified_ = true;
  emit changed();
  evaluate(std::move(text), path_.isEmpty() ? QString("plan") : path_, false, false);
}

void PlanDocument::open(const QString& path) {
  path_ = path;
  modified_ = false;
  evaluate({}, path, true, true);
}

void PlanDocument::restore_text(const std::string& text) {
  text_ = text;
  path_.clear();
  modified_ = true;
  emit changed();
  evaluate(text, "restored plan", true, false);
}

void PlanDocument::save_to(const QString& path) {
  write_file_text(std::filesystem::path(path.toStdString()), text_);
  path_ = path;
  modified_ = false;
  emit changed();
}

void PlanDocument::set_dive(std::shared_ptr<const DiveData> dive) {
  dive_ = std::move(dive);
  if (!text_.empty()) evaluate(text_, path_.isEmpty() ? QString("plan") : path_, false, false);
}

void PlanDocument::evaluate(std::string text, const QString& name, bool from_file, bool read_file) {
  const unsigned generation = ++generation_;
  pending_ = true;
  const std::filesystem::path file(name.toStdString());
  const std::filesystem::path base = read_file ? file.parent_path() : std::filesystem::path();
  // The watcher keeps only the newest: an older run still going is simply not looked at.
  auto dive = dive_;
  watcher_->setFuture(QtConcurrent::run(
      [text = std::move(text), file, base, from_file, read_file, generation, dive]() mutable {
        auto result = std::make_shared<Result>();
        result->generation = generation;
        result->from_file = from_file;
        const Track* track = dive && dive->track.size() ? &dive->track : nullptr;
        if (read_file) {
          try {
            text = read_file_text(file);
          } catch (const std::exception& error) {
            result->evaluation.error = error.what();
            return result;
          }
        }
        result->evaluation = evaluate_plan_text(text, file.string(), base, track);
        return result;
      }));
}

void PlanDocument::on_finished() {
  const std::shared_ptr<Result> result = watcher_->result();
  if (!result || result->generation != generation_) return;
  pending_ = false;
  if (result->from_file && !result->evaluation.text.empty()) text_ = result->evaluation.text;
  evaluation_ = std::move(result->evaluation);
  emit evaluated(result->from_file);
  if (result->from_file) emit changed();
}

}  // namespace divenav::ui
