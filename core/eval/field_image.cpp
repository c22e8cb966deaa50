// The PNG quiver plot: the SVG's layout (fieldPlotLayout) drawn with OpenCV.
#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "eval/field_report.h"
#include "geometry/angles.h"
#include "util/number_format.h"

namespace hl {

namespace {

cv::Scalar bgr(const std::array<std::uint8_t, 3>& rgb) { return cv::Scalar(rgb[2], rgb[1], rgb[0]); }

cv::Point pt(const Eigen::Vector2d& p) {
  return {static_cast<int>(std::lround(p.x())), static_cast<int>(std::lround(p.y()))};
}

void label(cv::Mat& img, const std::string& text, cv::Point at, double size, int thickness = 1) {
  cv::putText(img, text, at, cv::FONT_HERSHEY_SIMPLEX, size, cv::Scalar(0, 0, 0), thickness, cv::LINE_AA);
}

}  // namespace

cv::Mat fieldQuiverImage(const std::vector<FieldRow>& rows, const Dataset& ds, const std::string& home,
                         const std::string& method, int cell_px, const ReturnRatioOptions& rr) {
  const FieldPlotLayout L = fieldPlotLayout(rows, ds, home, method, static_cast<double>(cell_px), rr);
  cv::Mat img(static_cast<int>(std::ceil(L.height)), static_cast<int>(std::ceil(L.width)), CV_8UC3,
              cv::Scalar(255, 255, 255));
  // Title, scaled down until it fits beside the legend.
  double size = 0.5;
  int base = 0;
  while (size > 0.25 && cv::getTextSize(L.title, cv::FONT_HERSHEY_SIMPLEX, size, 1, &base).width > L.legend_x - 8)
    size -= 0.05;
  label(img, L.title, {6, 20}, size);

  const Eigen::Vector2d lo = L.px(L.area.min()), hi = L.px(L.area.max());
  cv::rectangle(img, pt({lo.x(), hi.y()}), pt({hi.x(), lo.y()}), cv::Scalar(0, 0, 0), 1);
  const GridLayout& g = *ds.grid;
  const auto metres = [](double v) { return formatFixed(v, 2); };
  const Eigen::Vector2d first = g.position(L.first), last = g.position(L.last);
  const Eigen::Vector2d x0 = L.px({first.x(), L.area.min().y()}), x1 = L.px({last.x(), L.area.min().y()});
  label(img, metres(first.x()), pt(x0 + Eigen::Vector2d(-14, 16)), 0.35);
  label(img, metres(last.x()) + " m", pt(x1 + Eigen::Vector2d(-14, 16)), 0.35);
  const Eigen::Vector2d y0 = L.px({L.area.min().x(), first.y()}), y1 = L.px({L.area.min().x(), last.y()});
  label(img, metres(first.y()), pt(y0 + Eigen::Vector2d(-44, 4)), 0.35);
  label(img, metres(last.y()), pt(y1 + Eigen::Vector2d(-44, 4)), 0.35);

  cell_px = static_cast<int>(std::lround(L.scale * std::min(g.spacing.x(), g.spacing.y())));  // as drawn
  const int thickness = std::max(1, cell_px / 20);
  for (const Eigen::AlignedBox2d& b : L.catchment)  // the catchment area, under the arrows
    cv::rectangle(img, pt(b.min()), pt(b.max()), cv::Scalar(220, 244, 227), cv::FILLED);
  for (const FieldArrow& a : L.arrows) {
    if (!a.direction) {
      cv::circle(img, pt(a.centre), std::max(2, cell_px / 16), cv::Scalar(153, 153, 153), cv::FILLED, cv::LINE_AA);
      continue;
    }
    cv::arrowedLine(img, pt(a.tail), pt(a.tip), bgr(errorColour(a.error.value_or(kPi))), thickness, cv::LINE_AA, 0,
                    0.3);
  }
  const cv::Point h = pt(L.px(L.home));
  cv::circle(img, h, std::max(5, cell_px / 5), cv::Scalar(0, 0, 0), 2, cv::LINE_AA);
  cv::circle(img, h, 2, cv::Scalar(0, 0, 0), cv::FILLED, cv::LINE_AA);

  // Colour legend, 0 degrees at the top.
  const int bx = static_cast<int>(L.legend_x) + 4, by = static_cast<int>(L.top) + 16, bw = 14;
  const int bh = std::max(60, static_cast<int>(L.height - L.top) - 80);
  for (int y = 0; y < bh; ++y)
    cv::line(img, {bx, by + y}, {bx + bw - 1, by + y}, bgr(errorColour((y + 0.5) / bh * kPi)));
  cv::rectangle(img, {bx, by}, {bx + bw - 1, by + bh - 1}, cv::Scalar(0, 0, 0), 1);
  for (int d : {0, 90, 180}) label(img, std::to_string(d), {bx + bw + 4, by + bh * d / 180 + 4}, 0.35);
  label(img, "error, deg", {bx - 6, by - 6}, 0.35);
  return img;
}

}  // namespace hl
