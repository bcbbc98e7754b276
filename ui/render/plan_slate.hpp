#pragma once
// The printable dive slate of a plan (A6 portrait, 105 x 148 mm: large enough type to read on a
// wrist slate): legs with depth, heading to steer, its reciprocal, kicks, time and the 95 %
// ellipse; the gas switches and stops; each cylinder's planned end pressure against its reserve.
// Drawn with Qt (QPdfWriter + QPainter) for the PDF and the same drawing into a PNG. Qt-free
// header for app/.
#include <filesystem>

#include "plan/plan_outcome.hpp"

namespace divenav::ui {

// Creates a Qt application on the offscreen platform when none exists. Throws
// std::runtime_error when a file cannot be written.
void write_plan_slate(const std::filesystem::path& pdf, const std::filesystem::path& png,
                      const DivePlan& plan, const PlanOutcome& outcome);

}  // namespace divenav::ui
