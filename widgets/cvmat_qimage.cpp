#include "widgets/cvmat_qimage.h"

#include <vector>

#include <opencv2/imgproc.hpp>

namespace hl {

namespace {

// A cv::Mat header over the QImage's own buffer, so OpenCV writes straight into it.
cv::Mat wrap(QImage& img, int type) {
  return cv::Mat(img.height(), img.width(), type, img.bits(), static_cast<size_t>(img.bytesPerLine()));
}

}  // namespace

QImage matToQImage(const cv::Mat& mat) {
  if (mat.empty() || mat.dims != 2) return {};
  switch (mat.type()) {
    case CV_8UC1: {
      QImage img(mat.cols, mat.rows, QImage::Format_Grayscale8);
      mat.copyTo(wrap(img, CV_8UC1));
      return img;
    }
    case CV_8UC3: {
      QImage img(mat.cols, mat.rows, QImage::Format_RGB888);
      cv::Mat dst = wrap(img, CV_8UC3);
      cv::cvtColor(mat, dst, cv::COLOR_BGR2RGB);
      return img;
    }
    case CV_8UC4: {
      // ARGB32 is stored as B, G, R, A bytes on little-endian machines: the same as OpenCV's BGRA.
      QImage img(mat.cols, mat.rows, QImage::Format_ARGB32);
      cv::Mat dst = wrap(img, CV_8UC4);
      if constexpr (Q_BYTE_ORDER == Q_LITTLE_ENDIAN) {
        mat.copyTo(dst);
      } else {
        cv::mixChannels(mat, dst, std::vector<int>{0, 3, 1, 2, 2, 1, 3, 0});
      }
      return img;
    }
    case CV_16UC1: {
      QImage img(mat.cols, mat.rows, QImage::Format_Grayscale16);
      mat.copyTo(wrap(img, CV_16UC1));
      return img;
    }
    default: return {};
  }
}

QImage depthToQImage(const cv::Mat& metres, const DepthRange& range) {
  if (metres.empty() || metres.type() != CV_32FC1) return {};
  QImage img(metres.cols, metres.rows, QImage::Format_RGB32);
  for (int r = 0; r < metres.rows; ++r) {
    const float* src = metres.ptr<float>(r);
    auto* dst = reinterpret_cast<QRgb*>(img.scanLine(r));
    for (int c = 0; c < metres.cols; ++c)
      dst[c] = isDepthReading(src[c]) ? depthColour(src[c], range) : kNoReadingColour;
  }
  return img;
}

}  // namespace hl
