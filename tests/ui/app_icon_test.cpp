// The window's icon comes from resources/divenav.qrc (set by set_application_identity, which the
// test main calls): every size the package installs to hicolor must be in it.
#include <gtest/gtest.h>

#include <QCoreApplication>
#include <QGuiApplication>
#include <QIcon>
#include <QProcess>

TEST(AppIcon, TheApplicationIconHasEveryInstalledSize) {
  const QIcon icon = QGuiApplication::windowIcon();
  ASSERT_FALSE(icon.isNull()) << "resources/divenav.qrc was not loaded";
  const QList<QSize> sizes = icon.availableSizes();
  for (const int size_px : {16, 32, 48, 64, 128, 256}) {
    EXPECT_TRUE(sizes.contains(QSize(size_px, size_px))) << size_px << " px missing";
  }
  EXPECT_EQ(icon.pixmap(QSize(48, 48)).size(), QSize(48, 48));
}

// The window reports the same version as `divenav --version` ("divenav 0.1.0 (git ...)"): both
// come from project(VERSION), so a release bump cannot leave one of them behind.
TEST(AppIdentity, TheApplicationVersionIsTheOneTheCommandLinePrints) {
  QProcess divenav;
  divenav.start(QStringLiteral(DIVENAV_EXECUTABLE), {QStringLiteral("--version")});
  ASSERT_TRUE(divenav.waitForFinished(30000)) << "divenav --version did not finish";
  const QString line = QString::fromUtf8(divenav.readAllStandardOutput()).trimmed();
  const QStringList words = line.split(QLatin1Char(' '));
  ASSERT_GE(words.size(), 2) << line.toStdString();
  EXPECT_EQ(words.at(1).toStdString(), QCoreApplication::applicationVersion().toStdString());
}
