#include "support/chart_texts.hpp"

#include <QChartView>
#include <QGraphicsScene>
#include <QGraphicsSimpleTextItem>
#include <QGraphicsTextItem>
#include <QTextDocument>

namespace divenav::test {

namespace {

// The tight box of a text item, mapped to the view (rotated titles too).
QRectF tight_box(const QGraphicsItem* item, const QChartView* view) {
  QRectF local = item->boundingRect();
  if (const auto* text = dynamic_cast<const QGraphicsTextItem*>(item)) {
    const double margin = text->document()->documentMargin();
    local.adjust(margin, margin, -margin, -margin);
  }
  const QPolygonF scene = item->mapToScene(local);
  return view->mapFromScene(scene).boundingRect();
}

QString text_of(const QGraphicsItem* item) {
  if (const auto* text = dynamic_cast<const QGraphicsTextItem*>(item)) return text->toPlainText();
  if (const auto* simple = dynamic_cast<const QGraphicsSimpleTextItem*>(item))
    return simple->text();
  return {};
}

}  // namespace

std::vector<TextBox> chart_texts(const QChartView* view) {
  std::vector<TextBox> out;
  for (const QGraphicsItem* item : view->scene()->items()) {
    if (!item->isVisible() || item->effectiveOpacity() == 0.0) continue;
    const QString text = text_of(item).trimmed();
    if (text.isEmpty()) continue;
    out.push_back({text, tight_box(item, view)});
  }
  return out;
}

std::string describe(const TextBox& t) {
  return "'" + t.text.toStdString() + "' at " + std::to_string(int(t.box.x())) + "," +
         std::to_string(int(t.box.y())) + " " + std::to_string(int(t.box.width())) + "x" +
         std::to_string(int(t.box.height()));
}

std::vector<QString> chart_look(const QChartView* view) {
  std::vector<QString> look;
  for (const TextBox& t : chart_texts(view))
    look.push_back(t.text + QString(" %1,%2").arg(t.box.x()).arg(t.box.y()));
  return look;
}

}  // namespace divenav::test
