#pragma once
// The plan picture's legend: which entries the dive and the plan call for, where the legend
// goes (a strip above the map, or a column beside it in a wide, short panel: plan_layout in
// plan_painter.hpp) and how it is painted.
#include <QRectF>
#include <vector>

#include "views/plan_painter.hpp"

class QPainter;

namespace divenav::ui {

// Paints the legend in `layout.legend`; appends the box of each label to `texts`.
void paint_plan_legend(QPainter& p, const PlanLayout& layout, const DiveData& data,
                       const PlanStyle& style, std::vector<QRectF>& texts);

}  // namespace divenav::ui
