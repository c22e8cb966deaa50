// The default layout at common window sizes: no button, box or label is narrower or lower
// than it needs to show its text, and nothing sticks out of its parent, in every dock tab.
#include <gtest/gtest.h>

#include <QAbstractButton>
#include <QAbstractScrollArea>
#include <QComboBox>
#include <QDockWidget>
#include <QLabel>
#include <QLineEdit>
#include <QScrollArea>
#include <QScrollBar>
#include <QSpinBox>
#include <QTabBar>
#include <QTableView>

#include "widgets/snapshot_list.h"
#include "workbench_fixture.h"

namespace hl::gui {
namespace {

// Inside a scroll area's viewport the content may be larger than what shows: it scrolls.
bool scrolls(const QWidget* w) {
  for (const QWidget* p = w->parentWidget(); p; p = p->parentWidget())
    if (const auto* area = qobject_cast<const QAbstractScrollArea*>(p); area && area->viewport()->isAncestorOf(w))
      return true;
  return false;
}

QString describe(const QWidget* w) {
  QString text;
  if (const auto* b = qobject_cast<const QAbstractButton*>(w)) text = b->text();
  if (const auto* l = qobject_cast<const QLabel*>(w)) text = l->text().left(40);
  if (const auto* c = qobject_cast<const QComboBox*>(w)) text = c->currentText();
  return QString("%1 '%2' (%3) %4x%5")
      .arg(w->metaObject()->className(), text, w->objectName())
      .arg(w->width())
      .arg(w->height());
}

// Widgets that do not show what they hold.
QStringList clippedWidgets(QWidget* root) {
  QStringList out;
  for (QWidget* w : root->findChildren<QWidget*>()) {
    if (!w->isVisible() || w->isWindow() || qobject_cast<QTabBar*>(w->parentWidget())) continue;
    if (w->objectName().startsWith("qt_")) continue;  // Qt's own parts (dock title buttons, scroll bars)
    // A form in a scroll area (options, sensors) should fit its width: only tables and images scroll sideways.
    if (const auto* area = qobject_cast<QScrollArea*>(w);
        area && area->widget() && area->widget()->width() > area->viewport()->width())
      out << describe(w) +
                 QString(" needs %1 px of width, shows %2").arg(area->widget()->width()).arg(area->viewport()->width());
    if (!scrolls(w) && w->parentWidget() && !w->parentWidget()->rect().contains(w->geometry()) &&
        !qobject_cast<QAbstractScrollArea*>(w->parentWidget()))
      out << describe(w) + " sticks out of its parent";
    QSize need;
    if (qobject_cast<QAbstractButton*>(w) || qobject_cast<QComboBox*>(w) || qobject_cast<QSpinBox*>(w) ||
        qobject_cast<QAbstractSpinBox*>(w)) {
      need = w->minimumSizeHint();
      if (const auto* b = qobject_cast<QAbstractButton*>(w); b && !b->text().isEmpty()) need = w->sizeHint();
    } else if (const auto* l = qobject_cast<QLabel*>(w); l && !l->wordWrap() && l->pixmap().isNull()) {
      need = l->minimumSizeHint();
    } else {
      continue;
    }
    if (w->width() < need.width() || w->height() < need.height())
      out << describe(w) + QString(" needs %1x%2").arg(need.width()).arg(need.height());
  }
  return out;
}

struct LayoutFixture : WorkbenchFixture, ::testing::WithParamInterface<QSize> {};

TEST_P(LayoutFixture, NothingIsClippedInAnyDockTab) {
  window->resize(GetParam());
  QCoreApplication::processEvents();  // the layout at this size before the dataset arrives, as at startup
  ASSERT_TRUE(openAndCompare(sourceRoot() / "datasets" / "lab-stereo"));
  QCoreApplication::processEvents();
  const QList<QDockWidget*> docks = window->findChildren<QDockWidget*>();
  for (QDockWidget* dock : docks) {
    dock->raise();  // each tab in turn
    QCoreApplication::processEvents();
    const QStringList clipped = clippedWidgets(dock);
    EXPECT_TRUE(clipped.isEmpty()) << dock->objectName().toStdString() << " at " << GetParam().width() << "x"
                                   << GetParam().height() << ":\n  " << clipped.join("\n  ").toStdString();
  }
  const QStringList bar = clippedWidgets(window->statusBar());
  EXPECT_TRUE(bar.isEmpty()) << bar.join("\n  ").toStdString();
}

// In a window of at least 1280 x 800: every method's row and every column of the dataset list
// show without scrolling.
struct DesignSizeFixture : LayoutFixture {};

TEST_P(DesignSizeFixture, EveryMethodRowAndEveryListColumnShow) {
  window->resize(GetParam());
  QCoreApplication::processEvents();
  ASSERT_TRUE(openAndCompare(sourceRoot() / "datasets" / "lab-stereo"));
  raiseDockOf(window->resultsTable());
  raiseDockOf(window->snapshotList());
  QCoreApplication::processEvents();
  EXPECT_EQ(window->resultsTable()->table()->verticalScrollBar()->maximum(), 0)
      << window->resultsTable()->rowCount() << " rows in " << window->resultsTable()->table()->height() << " px";
  EXPECT_EQ(window->snapshotList()->table()->horizontalScrollBar()->maximum(), 0);
}

std::string sizeName(const ::testing::TestParamInfo<QSize>& size) {
  return std::to_string(size.param.width()) + "x" + std::to_string(size.param.height());
}

INSTANTIATE_TEST_SUITE_P(WindowSizes, DesignSizeFixture, ::testing::Values(QSize(1280, 800), QSize(1920, 1080)),
                         sizeName);
INSTANTIATE_TEST_SUITE_P(WindowSizes, LayoutFixture,
                         ::testing::Values(QSize(1280, 800), QSize(1920, 1080), QSize(960, 540)), sizeName);

}  // namespace
}  // namespace hl::gui
