#pragma once
// The plan picture's colours, shared by its layers (plan_painter.cpp, plan_legend.cpp).
#include <QColor>

namespace divenav::ui {

inline const QColor kInk(40, 44, 52);
inline const QColor kGrid(200, 210, 220);
inline const QColor kTrack(25, 55, 110);
inline const QColor kGridLabel(90, 100, 112);
inline const QColor kPlanned(214, 110, 0);  // the plan: orange, apart from the track's blue
inline const QColor kDrift(190, 30, 45);

}  // namespace divenav::ui
