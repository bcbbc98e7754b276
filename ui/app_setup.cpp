#include "app_setup.hpp"

#include <QCoreApplication>
#include <QGuiApplication>
#include <QIcon>
#include <QSurfaceFormat>

// resources/divenav.qrc is compiled into the static divenav_ui library, whose unreferenced
// objects the linker drops: Q_INIT_RESOURCE (global namespace only) keeps it.
static void load_divenav_resources() {
  Q_INIT_RESOURCE(divenav);
}

namespace divenav::ui {

void set_default_surface_format() {
  QSurfaceFormat format;
  format.setRenderableType(QSurfaceFormat::OpenGL);
  format.setVersion(3, 2);
  format.setProfile(QSurfaceFormat::CoreProfile);
  format.setRedBufferSize(8);
  format.setGreenBufferSize(8);
  format.setBlueBufferSize(8);
  format.setAlphaBufferSize(8);
  format.setDepthBufferSize(24);
  format.setStencilBufferSize(0);
  format.setSamples(0);  // multisampling costs about 2.5x on software GL
  format.setSwapBehavior(QSurfaceFormat::DoubleBuffer);
  QSurfaceFormat::setDefaultFormat(format);
}

void set_application_identity() {
  QCoreApplication::setOrganizationName(QStringLiteral("DiveNav"));
  QCoreApplication::setApplicationName(QStringLiteral("DiveNav"));
  // CMake's project(VERSION), as `divenav --version` prints it (ui/CMakeLists.txt passes it in).
  QCoreApplication::setApplicationVersion(QStringLiteral(DIVENAV_PROJECT_VERSION));
  // The desktop file's name lets Wayland compositors match the window to the menu entry.
  QGuiApplication::setDesktopFileName(QStringLiteral("org.divenav.DiveNav"));
  load_divenav_resources();
  QIcon icon;
  for (const int size_px : {16, 32, 48, 64, 128, 256}) {
    icon.addFile(QStringLiteral(":/icons/divenav-%1.png").arg(size_px), QSize(size_px, size_px));
  }
  QGuiApplication::setWindowIcon(icon);
}

}  // namespace divenav::ui
