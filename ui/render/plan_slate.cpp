#include "render/plan_slate.hpp"

#include <QFont>
#include <QGuiApplication>
#include <QImage>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QString>
#include <cmath>
#include <memory>
#include <stdexcept>

namespace divenav::ui {
namespace {

// Drawing units: 0.1 mm on a 105 x 148 mm page.
constexpr int kPageW = 1050;
constexpr int kPageH = 1480;
constexpr int kMargin = 40;

QString minutes_seconds(double seconds) {
  const long s = std::lround(seconds);
  return QString("%1:%2").arg(s / 60).arg(s % 60, 2, 10, QChar('0'));
}

QString heading(double deg) {
  return QString("%1°").arg(std::lround(deg) % 360, 3, 10, QChar('0'));
}

QFont font(int height, bool bold) {
  QFont f("DejaVu Sans");
  f.setPixelSize(height);
  f.setBold(bold);
  return f;
}

class SlateDrawer {
 public:
  SlateDrawer(QPainter& painter, const DivePlan& plan, const PlanOutcome& outcome)
      : p_(painter), plan_(plan), o_(outcome) {}

  void draw() {
    p_.fillRect(QRect(0, 0, kPageW, kPageH), Qt::white);
    p_.setPen(Qt::black);
    header();
    if (!o_.legs.empty()) legs();
    deco();
    gas();
    warnings();
  }

 private:
  void text_row(const std::vector<QString>& cells, const std::vector<int>& x, int height,
                bool bold) {
    p_.setFont(font(height, bold));
    for (std::size_t i = 0; i < cells.size(); ++i) {
      const int right = i + 1 < x.size() ? x[i + 1] - 8 : kPageW - kMargin;
      p_.drawText(QRect(x[i], y_, right - x[i], height + 12), Qt::AlignLeft | Qt::AlignVCenter,
                  cells[i]);
    }
    y_ += height + 16;
  }

  void rule() {
    p_.setPen(QPen(Qt::black, 4));
    p_.drawLine(kMargin, y_, kPageW - kMargin, y_);
    y_ += 14;
  }

  void header() {
    p_.setFont(font(62, true));
    p_.drawText(QRect(kMargin, y_, kPageW - 2 * kMargin, 80), Qt::AlignLeft | Qt::AlignVCenter,
                QString("RT %1  max %2 m")
                    .arg(minutes_seconds(o_.deco.runtime_s))
                    .arg(o_.deco.max_depth_m, 0, 'f', 0));
    y_ += 84;
    p_.setFont(font(40, false));
    const QString ndl = o_.ndl_min ? QString::number(*o_.ndl_min) + " min" : QString("> 300 min");
    p_.drawText(QRect(kMargin, y_, kPageW - 2 * kMargin, 50), Qt::AlignLeft | Qt::AlignVCenter,
                QString("NDL %1 m: %2   GF %3/%4")
                    .arg(plan_.levels.front().depth_m, 0, 'f', 0)
                    .arg(ndl)
                    .arg(std::lround(plan_.deco.gf.low * 100))
                    .arg(std::lround(plan_.deco.gf.high * 100)));
    y_ += 62;
    rule();
  }

  void legs() {
    const std::vector<int> x{kMargin, 100, 215, 385, 555, 705, 880};
    text_row({"#", "m", "STEER", "RECIP", "KICKS", "TIME", "±95 m"}, x, 36, false);
    const int height = o_.legs.size() > 8 ? 44 : 54;
    for (std::size_t i = 0; i < o_.legs.size(); ++i) {
      const auto& l = o_.legs[i];
      text_row({QString::number(i + 1), QString::number(l.depth_m, 'f', 0), heading(l.steer_deg),
                heading(l.reciprocal_deg), QString::number(std::lround(l.kicks)),
                minutes_seconds(l.time_s),
                QString::number(std::lround(o_.ellipses[i].ellipse95.semi_major_m))},
               x, height, true);
    }
    p_.setFont(font(32, false));
    const auto& c = plan_.route->current;
    p_.drawText(QRect(kMargin, y_, kPageW - 2 * kMargin, 44), Qt::AlignLeft | Qt::AlignVCenter,
                QString("current %1 m/s to %2  stride %3 m  swim %4 m/s")
                    .arg(c.speed_mps, 0, 'f', 2)
                    .arg(heading(c.towards_deg))
                    .arg(o_.stride_m, 0, 'f', 2)
                    .arg(plan_.route->swim_mps, 0, 'f', 2));
    y_ += 52;
    rule();
  }

  void deco() {
    p_.setFont(font(44, true));
    QString line;
    for (const auto& s : o_.deco.switches) {
      line += QString("%1 @%2m  ")
                  .arg(QString::fromStdString(plan_.deco.gases[s.gas].label()))
                  .arg(s.depth_m, 0, 'f', 0);
    }
    if (!line.isEmpty()) {
      p_.drawText(QRect(kMargin, y_, kPageW - 2 * kMargin, 56), Qt::AlignLeft | Qt::AlignVCenter,
                  "GAS " + line);
      y_ += 62;
    }
    QString stops;
    for (const auto& s : o_.deco.stops)
      stops += QString("%1m %2'  ")
                   .arg(s.depth_m, 0, 'f', 0)
                   .arg(std::ceil(s.duration_s / 60.0), 0, 'f', 0);
    const QRect box(kMargin, y_, kPageW - 2 * kMargin, 200);
    QRect used;
    p_.drawText(box, Qt::AlignLeft | Qt::AlignTop | Qt::TextWordWrap,
                stops.isEmpty() ? QString("NO STOPS") : "STOPS " + stops, &used);
    y_ += used.height() + 10;
    rule();
  }

  void gas() {
    const std::vector<int> x{kMargin, 330, 560, 800};
    text_row({"GAS", "START", "END", "RES"}, x, 36, false);
    for (std::size_t i = 0; i < o_.gas.size(); ++i) {
      const auto& g = o_.gas[i];
      text_row({QString::fromStdString(plan_.deco.gases[i].label()),
                QString::number(std::lround(plan_.cylinders[i].pressure_bar)),
                QString::number(std::lround(g.end_bar)) + (g.below_reserve ? " !" : ""),
                QString::number(std::lround(g.reserve_bar))},
               x, 50, true);
    }
  }

  void warnings() {
    int warned = 0;
    for (const auto& g : o_.gas) warned += g.below_reserve ? 1 : 0;
    if (warned == 0) return;
    p_.setFont(font(40, true));
    p_.drawText(QRect(kMargin, y_, kPageW - 2 * kMargin, 56), Qt::AlignLeft | Qt::AlignVCenter,
                "! END BELOW RESERVE");
    y_ += 60;
  }

  QPainter& p_;
  const DivePlan& plan_;
  const PlanOutcome& o_;
  int y_ = kMargin;
};

void ensure_application() {
  if (QGuiApplication::instance()) return;
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  static int argc = 1;
  static char name[] = "divenav";
  static char* argv[] = {name, nullptr};
  static std::unique_ptr<QGuiApplication> application =
      std::make_unique<QGuiApplication>(argc, argv);
}

void draw_on(QPainter& painter, const QRect& device, const DivePlan& plan, const PlanOutcome& o) {
  painter.setRenderHint(QPainter::Antialiasing);
  painter.setRenderHint(QPainter::TextAntialiasing);
  painter.setViewport(device);
  painter.setWindow(0, 0, kPageW, kPageH);
  SlateDrawer(painter, plan, o).draw();
}

}  // namespace

void write_plan_slate(const std::filesystem::path& pdf, const std::filesystem::path& png,
                      const DivePlan& plan, const PlanOutcome& outcome) {
  ensure_application();
  {
    QPdfWriter writer(QString::fromStdString(pdf.string()));
    writer.setPageSize(QPageSize(QSizeF(105.0, 148.0), QPageSize::Millimeter));
    writer.setPageMargins(QMarginsF(0, 0, 0, 0));
    writer.setResolution(300);
    writer.setTitle("DiveNav slate");
    QPainter painter;
    if (!painter.begin(&writer)) throw std::runtime_error("cannot write " + pdf.string());
    draw_on(painter, QRect(0, 0, writer.width(), writer.height()), plan, outcome);
    painter.end();
  }
  QImage image(1240, 1748, QImage::Format_RGB32);  // A6 at 300 dpi
  image.fill(Qt::white);
  {
    QPainter painter(&image);
    draw_on(painter, image.rect(), plan, outcome);
  }
  if (!image.save(QString::fromStdString(png.string()), "PNG"))
    throw std::runtime_error("cannot write " + png.string());
}

}  // namespace divenav::ui
