#pragma once
// The texts a Qt Charts view shows (axis labels and titles, legend entries, captions: each is a
// text item in the chart's scene), with where they are, for the legibility tests.
#include <QRectF>
#include <QString>
#include <string>
#include <vector>

class QChartView;

namespace divenav::test {

struct TextBox {
  QString text;
  QRectF box;  // in the chart view's widget pixels
};

// Every shown text of a chart view.
[[nodiscard]] std::vector<TextBox> chart_texts(const QChartView* view);

// "'text' at x,y wxh" for messages.
[[nodiscard]] std::string describe(const TextBox& t);

// The texts with their positions, one string each, to compare two looks at a chart.
[[nodiscard]] std::vector<QString> chart_look(const QChartView* view);

}  // namespace divenav::test
