#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "dataset/image_io.h"
#include "testing.h"
#include "util/errors.h"

namespace hl {
namespace {

TEST(ImageIo, ProbesPngPgmAndJpegHeaders) {
  test::TempDir tmp;
  cv::Mat grey16(30, 40, CV_16UC1, cv::Scalar(1234));
  cv::imwrite((tmp.path() / "d.png").string(), grey16);
  cv::imwrite((tmp.path() / "d.pgm").string(), grey16);
  cv::imwrite((tmp.path() / "c.jpg").string(), cv::Mat(30, 40, CV_8UC3, cv::Scalar(1, 2, 3)));
  auto h = probeImage(tmp.path() / "d.png");
  EXPECT_EQ(h.format, "png");
  EXPECT_EQ(h.width, 40);
  EXPECT_EQ(h.height, 30);
  EXPECT_EQ(h.bit_depth, 16);
  EXPECT_EQ(h.channels, 1);
  h = probeImage(tmp.path() / "d.pgm");
  EXPECT_EQ(h.format, "pgm");
  EXPECT_EQ(h.bit_depth, 16);
  h = probeImage(tmp.path() / "c.jpg");
  EXPECT_EQ(h.format, "jpeg");
  EXPECT_EQ(h.width, 40);
  EXPECT_EQ(h.channels, 3);
}

TEST(ImageIo, PgmIsBigEndianAndDecodesToMetres) {
  test::TempDir tmp;
  // Hand-written 2 x 1 16-bit PGM: values 0x0102 = 258 and 0 (no reading).
  const std::string header = "P5\n# comment\n2 1\n65535\n";
  test::writeText(tmp.path() / "d.pgm", header + std::string("\x01\x02\x00\x00", 4));
  DepthEncoding enc;
  enc.kind = DepthEncoding::Kind::Depth16;
  enc.scale = 0.001;
  const cv::Mat d = readDepth(tmp.path() / "d.pgm", enc, {2, 1});
  EXPECT_NEAR(d.at<float>(0, 0), 0.258f, 1e-6);
  EXPECT_EQ(d.at<float>(0, 1), 0.0f);
}

TEST(ImageIo, TruncatedPgmIsRefused) {
  test::TempDir tmp;
  test::writeText(tmp.path() / "t.pgm", std::string("P5\n4 4\n255\n\x01\x02", 13));
  EXPECT_THROW(probeImage(tmp.path() / "t.pgm"), DatasetError);
  EXPECT_THROW(readImage(tmp.path() / "t.pgm"), DatasetError);
  test::writeText(tmp.path() / "h.pgm", "P5\n100000 100000\n255\n");
  try {
    probeImage(tmp.path() / "h.pgm");
    FAIL();
  } catch (const DatasetError& e) {
    EXPECT_NE(std::string(e.what()).find("limit"), std::string::npos);
  }
}

// OpenCV decodes a JPEG cut short into a whole image (the rest grey): it must be refused,
// for baseline, progressive and restart-interval files alike, at any cut.
TEST(ImageIo, TruncatedJpegIsRefused) {
  test::TempDir tmp;
  cv::Mat img(120, 160, CV_8UC3);
  cv::randu(img, 0, 255);
  cv::GaussianBlur(img, img, cv::Size(5, 5), 0);
  const std::vector<std::vector<int>> variants = {
      {}, {cv::IMWRITE_JPEG_PROGRESSIVE, 1}, {cv::IMWRITE_JPEG_RST_INTERVAL, 4}, {cv::IMWRITE_JPEG_QUALITY, 100}};
  for (size_t v = 0; v < variants.size(); ++v) {
    std::vector<uint8_t> buf;
    ASSERT_TRUE(cv::imencode(".jpg", img, buf, variants[v]));
    const std::string whole(buf.begin(), buf.end());
    const auto full = tmp.path() / ("whole" + std::to_string(v) + ".jpg");
    test::writeText(full, whole);
    EXPECT_EQ(readImage(full).size(), img.size()) << v;
    for (double cut : {0.5, 0.9, 0.999}) {
      const auto part = tmp.path() / ("cut" + std::to_string(v) + ".jpg");
      const size_t n = static_cast<size_t>(cut * static_cast<double>(whole.size()));
      test::writeText(part, whole.substr(0, n));
      if (v == 0) {  // baseline: OpenCV itself returns a whole image
        ASSERT_FALSE(
            cv::imdecode(std::vector<uint8_t>(buf.begin(), buf.begin() + static_cast<long>(n)), cv::IMREAD_COLOR)
                .empty())
            << "test premise: OpenCV decodes the cut file at " << cut;
      }
      try {
        (void)readImage(part);
        ADD_FAILURE() << "variant " << v << " cut at " << cut << " was accepted";
      } catch (const DatasetError& e) {
        EXPECT_NE(std::string(e.what()).find("JPEG file is truncated"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find(part.string()), std::string::npos) << e.what();
      }
    }
  }
  // Bytes after the end-of-image marker (some cameras append data) are not truncation.
  std::vector<uint8_t> buf;
  cv::imencode(".jpg", img, buf);
  test::writeText(tmp.path() / "trailing.jpg", std::string(buf.begin(), buf.end()) + "EXTRA");
  EXPECT_EQ(readImage(tmp.path() / "trailing.jpg").size(), img.size());
}

TEST(ImageIo, GarbageAndEmptyFiles) {
  test::TempDir tmp;
  test::writeText(tmp.path() / "g.png", "this is not an image at all");
  test::writeText(tmp.path() / "e.png", "");
  EXPECT_THROW(readImage(tmp.path() / "g.png"), DatasetError);
  EXPECT_THROW(readImage(tmp.path() / "e.png"), DatasetError);
  EXPECT_THROW(readImage(tmp.path() / "missing.png"), DatasetError);
}

TEST(ImageIo, DepthEncodingRoundTrips) {
  cv::Mat m(2, 3, CV_32FC1);
  m.at<float>(0, 0) = 0.0f;
  m.at<float>(0, 1) = 1.234f;
  m.at<float>(0, 2) = 100.0f;  // beyond 65.535 m at 1 mm: clamps
  m.at<float>(1, 0) = -1.0f;   // invalid: no reading
  m.at<float>(1, 1) = std::nanf("");
  m.at<float>(1, 2) = 0.0004f;  // rounds to 0 units: kept as the smallest reading, not "none"
  DepthEncoding enc;
  enc.kind = DepthEncoding::Kind::Depth16;
  enc.scale = 0.001;
  const cv::Mat back = decodeDepth(encodeDepth(m, enc), enc);
  EXPECT_EQ(back.at<float>(0, 0), 0.0f);
  EXPECT_NEAR(back.at<float>(0, 1), 1.234f, 1e-6);
  EXPECT_NEAR(back.at<float>(0, 2), 65.535f, 1e-4);
  EXPECT_EQ(back.at<float>(1, 0), 0.0f);
  EXPECT_EQ(back.at<float>(1, 1), 0.0f);
  EXPECT_NEAR(back.at<float>(1, 2), 0.001f, 1e-7);
  DepthEncoding disp;
  disp.kind = DepthEncoding::Kind::Disparity16;
  disp.scale = 1.0 / 64;
  disp.baseline = 0.5;
  disp.focal = 700;
  const cv::Mat b2 = decodeDepth(encodeDepth(m, disp), disp);
  EXPECT_NEAR(b2.at<float>(0, 1), 1.234f, 1e-3);
}

}  // namespace
}  // namespace hl
