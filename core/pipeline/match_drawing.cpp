#include "pipeline/match_drawing.h"

#include <algorithm>

#include <opencv2/imgproc.hpp>

namespace hl {

namespace {

cv::Mat toBgr(const cv::Mat& image) {
  cv::Mat out;
  if (image.channels() == 1)
    cv::cvtColor(image, out, cv::COLOR_GRAY2BGR);
  else
    out = image.clone();
  return out;
}

bool wanted(const Match& m, const MatchDrawing& s) {
  switch (m.status) {
    case MatchStatus::Kept: return s.kept;
    case MatchStatus::GeometricOutlier: return s.geometric;
    case MatchStatus::ColourMismatch: return s.colour;
    case MatchStatus::RatioTest: return s.ratio;
    case MatchStatus::NotMutual: return s.not_mutual;
  }
  return false;
}

}  // namespace

cv::Scalar matchColour(const Match& m) {
  switch (m.status) {
    case MatchStatus::Kept: return m.hasDepth() ? cv::Scalar(60, 200, 60) : cv::Scalar(0, 210, 230);
    case MatchStatus::GeometricOutlier: return cv::Scalar(40, 40, 230);
    case MatchStatus::ColourMismatch: return cv::Scalar(220, 60, 220);
    case MatchStatus::RatioTest: return cv::Scalar(150, 150, 150);
    case MatchStatus::NotMutual: return cv::Scalar(230, 120, 30);
  }
  return cv::Scalar(255, 255, 255);
}

cv::Mat drawMatches(const PairMatches& pair, const MatchDrawing& style) {
  const cv::Mat home = toBgr(pair.home_view.image), current = toBgr(pair.current_view.image);
  const int gap = std::max(0, style.gap);
  cv::Mat canvas(home.rows + gap + current.rows, std::max(home.cols, current.cols), CV_8UC3, cv::Scalar(32, 32, 32));
  home.copyTo(canvas(cv::Rect(0, 0, home.cols, home.rows)));
  current.copyTo(canvas(cv::Rect(0, home.rows + gap, current.cols, current.rows)));
  const cv::Point2f offset(0.0f, static_cast<float>(home.rows + gap));
  constexpr int kShift = 4;  // sub-pixel drawing: coordinates in 1/16 px
  const auto fixed = [](cv::Point2f p) { return cv::Point(cvRound(p.x * 16.0f), cvRound(p.y * 16.0f)); };
  if (style.keypoints) {
    for (const auto& k : pair.home.keypoints)
      cv::circle(canvas, fixed(k.pt), 2 * 16, cv::Scalar(200, 200, 200), 1, cv::LINE_AA, kShift);
    for (const auto& k : pair.current.keypoints)
      cv::circle(canvas, fixed(k.pt + offset), 2 * 16, cv::Scalar(200, 200, 200), 1, cv::LINE_AA, kShift);
  }
  // Rejected first, kept last, so kept lines stay visible on top.
  for (int pass = 0; pass < 2; ++pass) {
    for (const Match& m : pair.result.matches) {
      if (m.kept() != (pass == 1) || !wanted(m, style)) continue;
      const cv::Point2f a = pair.home.keypoints[static_cast<size_t>(m.home)].pt;
      const cv::Point2f b = pair.current.keypoints[static_cast<size_t>(m.current)].pt + offset;
      cv::line(canvas, fixed(a), fixed(b), matchColour(m), 1, cv::LINE_AA, kShift);
    }
  }
  return canvas;
}

}  // namespace hl
