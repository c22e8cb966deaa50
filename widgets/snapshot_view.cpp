#include "widgets/snapshot_view.h"

#include <QLabel>
#include <QStackedWidget>
#include <QTabWidget>
#include <QVBoxLayout>

#include "widgets/view_panel.h"

namespace hl {

SnapshotView::SnapshotView(QWidget* parent)
    : QWidget(parent), stack_(new QStackedWidget), message_(new QLabel), tabs_(new QTabWidget) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(stack_);
  message_->setAlignment(Qt::AlignCenter);
  message_->setWordWrap(true);
  message_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  stack_->addWidget(message_);
  stack_->addWidget(tabs_);
  tabs_->setDocumentMode(true);
  showMessage(tr("No snapshot"));
}

void SnapshotView::setViews(std::vector<View> views) {
  // Panels are reused while the views keep their names (same dataset), keeping tab and zoom.
  bool same = views.size() == panels_.size();
  for (size_t i = 0; same && i < views.size(); ++i) same = panels_[i]->view().spec.name == views[i].spec.name;
  if (!same) {
    const int keep = tabs_->currentIndex();
    while (tabs_->count() > 0) {
      QWidget* w = tabs_->widget(0);
      tabs_->removeTab(0);
      delete w;
    }
    panels_.clear();
    for (const View& v : views) {
      auto* p = new ViewPanel;
      panels_.push_back(p);
      tabs_->addTab(p, QString::fromStdString(v.spec.name));
    }
    if (keep >= 0 && keep < tabs_->count()) tabs_->setCurrentIndex(keep);
  }
  for (size_t i = 0; i < views.size(); ++i) panels_[i]->setView(std::move(views[i]));
  if (panels_.empty()) {
    showMessage(tr("This snapshot has no views"));
  } else {
    stack_->setCurrentWidget(tabs_);
  }
}

void SnapshotView::showMessage(const QString& text) {
  message_->setText(text);
  stack_->setCurrentWidget(message_);
}

void SnapshotView::clear() {
  setViews({});
  showMessage(tr("No snapshot"));
}

int SnapshotView::currentView() const { return tabs_->currentIndex(); }

void SnapshotView::setCurrentView(int i) { tabs_->setCurrentIndex(i); }

bool SnapshotView::showingMessage() const { return stack_->currentWidget() == message_; }

QString SnapshotView::message() const { return message_->text(); }

}  // namespace hl
