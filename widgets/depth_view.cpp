#include "widgets/depth_view.h"

#include <QHBoxLayout>

#include "widgets/cvmat_qimage.h"
#include "widgets/depth_legend.h"
#include "widgets/image_view.h"

namespace hl {

DepthView::DepthView(QWidget* parent) : QWidget(parent), image_(new ImageView), legend_(new DepthLegend) {
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(image_, 1);
  layout->addWidget(legend_);
  image_->setPlaceholderText(tr("no depth"));
}

void DepthView::setDepth(const cv::Mat& metres, std::optional<DepthRange> range) {
  range_ = range ? range : autoDepthRange(metres);
  legend_->setRange(range_);
  legend_->setVisible(!metres.empty());
  // A map without any reading still shows (all grey), so the user sees it is empty.
  image_->setImage(depthToQImage(metres, range_.value_or(DepthRange{})));
}

}  // namespace hl
