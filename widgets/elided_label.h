#pragma once
// A one-line label that shows as much of its text as fits, ending in "…", with the whole text
// as its tooltip: for status-bar fields whose length depends on the dataset, which must not
// force the window wider.
//
//   auto* info = new hl::ElidedLabel;
//   info->setFullText("lab-stereo · native v1 · 11 snapshots");

#include <QLabel>
#include <QString>

namespace hl {

class ElidedLabel : public QLabel {
  Q_OBJECT

 public:
  explicit ElidedLabel(QWidget* parent = nullptr) : QLabel(parent) {}

  void setFullText(const QString& text);  // also the tooltip
  const QString& fullText() const { return full_; }
  QString shownText() const;  // what fits the current width

  QSize sizeHint() const override;
  QSize minimumSizeHint() const override;

 protected:
  void resizeEvent(QResizeEvent* event) override;

 private:
  void elide();
  QString full_;
};

}  // namespace hl
