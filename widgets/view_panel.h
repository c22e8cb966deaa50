#pragma once
// One decoded view of a snapshot: its image above, its depth (if the view has depth) below,
// and a line describing the pixel under the mouse (bearing, elevation, depth).
//
//   auto* panel = new hl::ViewPanel;
//   panel->setView(hl::loadViews(ds, snap)[0]);

#include <QPointF>
#include <QString>
#include <QWidget>

#include "dataset/view.h"

class QLabel;
class QSplitter;

namespace hl {

class ImageView;
class DepthView;

// "u 12, v 34 · bearing 10.5° · elevation -3.0° · depth 1.23 m" (parts the view lacks are left out).
QString describePixel(const View& view, QPointF pixel);
// "panorama 720×150, depth 16-bit" and the like.
QString describeView(const ViewSpec& spec);

class ViewPanel : public QWidget {
  Q_OBJECT

 public:
  explicit ViewPanel(QWidget* parent = nullptr);

  void setView(View view);
  const View& view() const { return view_; }

  ImageView* imageView() const { return image_; }
  DepthView* depthView() const { return depth_; }
  QString hoverText() const;

 private:
  void showPixel(QPointF pixel);

  View view_;
  QLabel* header_;
  QSplitter* splitter_;
  ImageView* image_;
  QWidget* legend_gap_;  // keeps the image as wide as the depth beside its legend, so pixels line up
  DepthView* depth_;
  QLabel* hover_;
};

}  // namespace hl
