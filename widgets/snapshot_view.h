#pragma once
// All views of one snapshot, one tab per view (image and depth). Stepping through snapshots
// of one dataset keeps the open tab and each view's zoom.
//
//   auto* sv = new hl::SnapshotView;
//   sv->setViews(hl::loadViews(ds, snap));
//   sv->showMessage("Loading…");                  // replaces the tabs with a message

#include <vector>

#include <QString>
#include <QWidget>

#include "dataset/view.h"

class QLabel;
class QStackedWidget;
class QTabWidget;

namespace hl {

class ViewPanel;

class SnapshotView : public QWidget {
  Q_OBJECT

 public:
  explicit SnapshotView(QWidget* parent = nullptr);

  void setViews(std::vector<View> views);
  // Hides the views and shows `text` instead (no dataset, an error, ...).
  void showMessage(const QString& text);
  void clear();

  int viewCount() const { return static_cast<int>(panels_.size()); }
  ViewPanel* panel(int i) const { return panels_.at(static_cast<size_t>(i)); }
  int currentView() const;
  void setCurrentView(int i);
  bool showingMessage() const;
  QString message() const;

 private:
  QStackedWidget* stack_;
  QLabel* message_;
  QTabWidget* tabs_;
  std::vector<ViewPanel*> panels_;
};

}  // namespace hl
