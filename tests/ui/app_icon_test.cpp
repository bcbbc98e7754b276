// The window's icon comes from resources/divenav.qrc (set by set_application_identity, which the
// test main calls): every size the package installs to hicolor must be in it.
#include <gtest/gtest.h>

#include <QGuiApplication>
#include <QIcon>

TEST(AppIcon, TheApplicationIconHasEveryInstalledSize) {
  const QIcon icon = QGuiApplication::windowIcon();
  ASSERT_FALSE(icon.isNull()) << "resources/divenav.qrc was not loaded";
  const QList<QSize> sizes = icon.availableSizes();
  for (const int size_px : {16, 32, 48, 64, 128, 256}) {
    EXPECT_TRUE(sizes.contains(QSize(size_px, size_px))) << size_px << " px missing";
  }
  EXPECT_EQ(icon.pixmap(QSize(48, 48)).size(), QSize(48, 48));
}
