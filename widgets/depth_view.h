#pragma once
// A depth map in false colour beside its legend. Grey pixels have no reading.
//
//   auto* d = new hl::DepthView;
//   d->setDepth(view.depth);                        // range from the map's own readings
//   d->setDepth(view.depth, hl::DepthRange{0, 5});  // or a fixed range, e.g. across snapshots

#include <optional>

#include <QWidget>
#include <opencv2/core/mat.hpp>

#include "widgets/false_colour.h"

namespace hl {

class ImageView;
class DepthLegend;

class DepthView : public QWidget {
  Q_OBJECT

 public:
  explicit DepthView(QWidget* parent = nullptr);

  // `metres` is CV_32FC1, 0 = no reading; an empty Mat clears the view.
  void setDepth(const cv::Mat& metres, std::optional<DepthRange> range = std::nullopt);
  void clear() { setDepth({}); }
  // The range the colours are drawn with; nullopt when nothing has a reading.
  const std::optional<DepthRange>& range() const { return range_; }

  ImageView* imageView() const { return image_; }
  DepthLegend* legend() const { return legend_; }

 private:
  ImageView* image_;
  DepthLegend* legend_;
  std::optional<DepthRange> range_;
};

}  // namespace hl
