#pragma once
// The colour bar that explains a false-colour depth image: the colour map from near (top)
// to far (bottom) with ticks in metres, and a swatch for "no reading".
//
//   auto* legend = new hl::DepthLegend;
//   legend->setRange(hl::DepthRange{0.5, 4.0});

#include <optional>

#include <QWidget>

#include "widgets/false_colour.h"

namespace hl {

class DepthLegend : public QWidget {
  Q_OBJECT

 public:
  explicit DepthLegend(QWidget* parent = nullptr);

  // nullopt: the depth map has no readings; only the "no reading" swatch is drawn.
  void setRange(std::optional<DepthRange> range);
  const std::optional<DepthRange>& range() const { return range_; }

  QSize sizeHint() const override;
  QSize minimumSizeHint() const override;

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  std::optional<DepthRange> range_;
};

}  // namespace hl
