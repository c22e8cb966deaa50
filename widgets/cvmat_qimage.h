#pragma once
// Converting OpenCV images to QImage for display. The QImage always owns a copy of the
// pixels, so it outlives the cv::Mat and can cross threads.
//
//   QImage img = hl::matToQImage(view.image);                      // grey or BGR
//   QImage dep = hl::depthToQImage(view.depth, *hl::autoDepthRange(view.depth));

#include <QImage>
#include <opencv2/core/mat.hpp>

#include "widgets/false_colour.h"

namespace hl {

// CV_8UC1 -> Grayscale8, CV_8UC3 (BGR) -> RGB888, CV_8UC4 (BGRA) -> ARGB32, CV_16UC1 -> Grayscale16.
// Any other type, or an empty Mat, gives a null QImage.
QImage matToQImage(const cv::Mat& mat);

// A CV_32FC1 depth map in metres to RGB32 in false colour over `range`; pixels without a
// reading get kNoReadingColour. Any other type gives a null QImage.
QImage depthToQImage(const cv::Mat& metres, const DepthRange& range);

}  // namespace hl
