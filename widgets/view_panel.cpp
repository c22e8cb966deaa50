#include "widgets/view_panel.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QSplitter>
#include <QVBoxLayout>

#include "geometry/angles.h"
#include "widgets/cvmat_qimage.h"
#include "widgets/depth_legend.h"
#include "widgets/depth_view.h"
#include "widgets/image_view.h"

namespace hl {

QString describePixel(const View& view, QPointF pixel) {
  const cv::Point2d px(pixel.x(), pixel.y());
  QStringList parts;
  parts << QString("u %1, v %2").arg(std::lround(px.x)).arg(std::lround(px.y));
  if (const auto b = view.bearing(px)) parts << QString("bearing %1°").arg(rad2deg(*b), 0, 'f', 1);
  if (const auto e = view.elevation(px)) parts << QString("elevation %1°").arg(rad2deg(*e), 0, 'f', 1);
  if (!view.depth.empty()) {
    const auto d = view.depthAt(px);
    parts << (d ? QString("depth %1 m").arg(static_cast<double>(*d), 0, 'f', 3) : QString("no depth reading"));
  }
  return parts.join(QStringLiteral(" · "));
}

QString describeView(const ViewSpec& spec) {
  const cv::Size s = spec.imageSize();
  QString text = QString("%1: %2 %3×%4")
                     .arg(QString::fromStdString(spec.name), QString::fromStdString(toString(spec.kind)))
                     .arg(s.width)
                     .arg(s.height);
  if (spec.kind == ViewKind::StereoStrip) text += QString(", %1 sub-images").arg(spec.strip.sub_images.size());
  switch (spec.depth.kind) {
    case DepthEncoding::Kind::None: text += ", no depth"; break;  // said, since its pane is then hidden
    case DepthEncoding::Kind::Depth16: text += ", depth"; break;
    case DepthEncoding::Kind::Disparity16: text += ", disparity depth"; break;
  }
  return text;
}

ViewPanel::ViewPanel(QWidget* parent)
    : QWidget(parent),
      header_(new QLabel),
      splitter_(new QSplitter(Qt::Vertical)),
      image_(new ImageView),
      legend_gap_(new QWidget),
      depth_(new DepthView),
      hover_(new QLabel) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addWidget(header_);
  layout->addWidget(splitter_, 1);
  layout->addWidget(hover_);
  auto* image_row = new QWidget;
  auto* row_layout = new QHBoxLayout(image_row);
  row_layout->setContentsMargins(0, 0, 0, 0);
  row_layout->addWidget(image_, 1);
  row_layout->addWidget(legend_gap_);
  legend_gap_->setFixedWidth(depth_->legend()->sizeHint().width());
  splitter_->addWidget(image_row);
  splitter_->addWidget(depth_);
  splitter_->setChildrenCollapsible(false);
  splitter_->setStretchFactor(0, 1);
  splitter_->setStretchFactor(1, 1);
  image_->setPlaceholderText(tr("no image"));
  hover_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  // Both images show the same pixels, so hovering either describes the same pixel.
  for (ImageView* v : {image_, depth_->imageView()}) {
    connect(v, &ImageView::pixelHovered, this, &ViewPanel::showPixel);
    connect(v, &ImageView::hoverLeft, hover_, &QLabel::clear);
  }
}

void ViewPanel::setView(View view) {
  view_ = std::move(view);
  header_->setText(describeView(view_.spec));
  image_->setImage(matToQImage(view_.image));
  depth_->setVisible(view_.spec.has_depth());
  legend_gap_->setVisible(view_.spec.has_depth());
  depth_->setDepth(view_.depth);
  hover_->clear();
}

QString ViewPanel::hoverText() const { return hover_->text(); }

void ViewPanel::showPixel(QPointF pixel) { hover_->setText(describePixel(view_, pixel)); }

}  // namespace hl
