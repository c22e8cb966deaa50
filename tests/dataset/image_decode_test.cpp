// decodePng and decodeJpeg (libpng and libjpeg with our error handlers) against
// cv::imdecode(IMREAD_UNCHANGED), which they replace: the same pixels for every colour type,
// and errors that name the file instead of a bare "libpng error:" or "Corrupt JPEG data:".
#include <gtest/gtest.h>
#include <zlib.h>

#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "dataset/jpeg_decode.h"
#include "dataset/png_decode.h"
#include "testing.h"
#include "util/errors.h"

namespace hl {
namespace {

namespace fs = std::filesystem;

void put32(std::string& s, uint32_t v) {
  for (int k = 3; k >= 0; --k) s += static_cast<char>((v >> (8 * k)) & 0xff);
}

void chunk(std::string& png, const char* type, const std::string& data) {
  put32(png, static_cast<uint32_t>(data.size()));
  const std::string body = std::string(type, 4) + data;
  png += body;
  put32(png,
        static_cast<uint32_t>(crc32(0, reinterpret_cast<const Bytef*>(body.data()), static_cast<uInt>(body.size()))));
}

// A PNG that OpenCV cannot write: any colour type and bit depth, optional PLTE and tRNS.
std::string handMadePng(int w, int h, int depth, int type, const std::string& plte, const std::string& trns, int seed) {
  const int samples = type == 0 || type == 3 ? 1 : type == 4 ? 2 : type == 2 ? 3 : 4;
  const size_t row_bytes = (static_cast<size_t>(w) * samples * depth + 7) / 8;
  std::string raw;
  uint32_t x = static_cast<uint32_t>(seed) * 2654435761u + 1;
  for (int r = 0; r < h; ++r) {
    raw += '\0';  // filter: none
    for (size_t b = 0; b < row_bytes; ++b) {
      x = x * 1664525u + 1013904223u;
      uint8_t v = static_cast<uint8_t>(x >> 24);
      if (type == 3 && depth == 8) v = static_cast<uint8_t>(v % 4);  // inside the 4-entry palette
      raw += static_cast<char>(v);
    }
  }
  uLongf size = compressBound(static_cast<uLong>(raw.size()));
  std::string z(size, '\0');
  compress(reinterpret_cast<Bytef*>(z.data()), &size, reinterpret_cast<const Bytef*>(raw.data()),
           static_cast<uLong>(raw.size()));
  z.resize(size);
  std::string png = "\x89PNG\r\n\x1a\n", ihdr;
  put32(ihdr, static_cast<uint32_t>(w));
  put32(ihdr, static_cast<uint32_t>(h));
  ihdr += {static_cast<char>(depth), static_cast<char>(type), 0, 0, 0};
  chunk(png, "IHDR", ihdr);
  if (!plte.empty()) chunk(png, "PLTE", plte);
  if (!trns.empty()) chunk(png, "tRNS", trns);
  chunk(png, "IDAT", z);
  chunk(png, "IEND", "");
  return png;
}

void expectSameAsOpenCv(const std::string& bytes, const std::string& what, bool jpeg = false) {
  const cv::Mat want = cv::imdecode(
      cv::Mat(1, static_cast<int>(bytes.size()), CV_8UC1, const_cast<char*>(bytes.data())), cv::IMREAD_UNCHANGED);
  ASSERT_FALSE(want.empty()) << what;
  const cv::Mat got = jpeg ? decodeJpeg(bytes, what) : decodePng(bytes, what);
  ASSERT_EQ(got.type(), want.type()) << what;
  ASSERT_EQ(got.size(), want.size()) << what;
  EXPECT_EQ(cv::norm(got, want, cv::NORM_INF), 0.0) << what;
}

std::string encode(const cv::Mat& m, const std::string& ext = ".png", const std::vector<int>& params = {}) {
  std::vector<uchar> buf;
  cv::imencode(ext, m, buf, params);
  return {buf.begin(), buf.end()};
}

TEST(PngDecode, SamePixelsAsOpenCvForEveryColourType) {
  for (int type : {CV_8UC1, CV_8UC3, CV_8UC4, CV_16UC1, CV_16UC3, CV_16UC4}) {
    cv::Mat m(23, 37, type);
    cv::randu(m, 0, CV_MAT_DEPTH(type) == CV_16U ? 65535 : 255);
    expectSameAsOpenCv(encode(m), "imencode type " + std::to_string(type));
  }
  cv::Mat bits(9, 19, CV_8UC1);
  cv::randu(bits, 0, 2);
  bits *= 255;
  std::vector<uchar> buf;
  cv::imencode(".png", bits, buf, {cv::IMWRITE_PNG_BILEVEL, 1});
  expectSameAsOpenCv(std::string(buf.begin(), buf.end()), "1-bit grey");
  const std::string palette("\x00\x00\x00\xff\x00\x00\x00\xff\x00\x10\x20\x30", 12);
  for (int depth : {1, 2, 4, 8}) expectSameAsOpenCv(handMadePng(13, 7, depth, 0, "", "", depth), "grey bits");
  expectSameAsOpenCv(handMadePng(13, 7, 8, 3, palette, "", 1), "palette");
  expectSameAsOpenCv(handMadePng(13, 7, 8, 3, palette, std::string("\x80\xff\x00", 3), 2), "palette + tRNS");
  expectSameAsOpenCv(handMadePng(13, 7, 8, 4, "", "", 3), "grey + alpha");
  expectSameAsOpenCv(handMadePng(13, 7, 16, 4, "", "", 4), "grey + alpha 16");
  expectSameAsOpenCv(handMadePng(13, 7, 8, 0, "", std::string("\x00\x07", 2), 5), "grey + tRNS");
  expectSameAsOpenCv(handMadePng(13, 7, 8, 2, "", std::string("\x00\x07\x00\x08\x00\x09", 6), 6), "rgb + tRNS");
}

TEST(PngDecode, TheSamplesDecodeAsOpenCvDecodesThem) {
  int checked = 0;
  const fs::path shared = test::sharedDataset("");
  ASSERT_TRUE(fs::is_directory(shared) || !test::sharedDataRequired()) << shared;
  for (const fs::path& dir : {test::sourceRoot() / "datasets", shared}) {
    if (!fs::is_directory(dir)) continue;  // the bundled samples alone have more than 40
    for (const auto& e : fs::recursive_directory_iterator(dir))
      if ((e.path().extension() == ".png" || e.path().extension() == ".jpg") && checked < 60) {
        expectSameAsOpenCv(test::readText(e.path()), e.path().string(), e.path().extension() == ".jpg");
        ++checked;
      }
  }
  EXPECT_GE(checked, 40);
}

// libpng's message reached stderr as "libpng error: IDAT: ..." with no file; now it is the
// error's, after the file's name.
TEST(PngDecode, ErrorsNameTheFileAndSayWhat) {
  cv::Mat m(40, 60, CV_8UC3);
  cv::randu(m, 0, 255);
  std::string bytes = encode(m);
  const auto expectError = [](const std::string& b, const std::string& part) {
    try {
      (void)decodePng(b, "dir/x.png");
      ADD_FAILURE() << "decoded: " << part;
    } catch (const DatasetError& e) {
      const std::string w = e.what();
      EXPECT_NE(w.find("dir/x.png"), std::string::npos) << w;
      EXPECT_NE(w.find(part), std::string::npos) << w;
    }
  };
  std::string crc = bytes;
  crc[29] = static_cast<char>(crc[29] ^ 0xff);  // IHDR's CRC
  expectError(crc, "IHDR: CRC error");
  std::string data = bytes;
  for (size_t i = 60; i < data.size() - 20; ++i) data[i] = static_cast<char>(data[i] ^ 0x5a);
  expectError(data, "PNG cannot be decoded");
  expectError(bytes.substr(0, bytes.size() / 2), "truncated");
}

TEST(JpegDecode, SamePixelsAsOpenCv) {
  cv::Mat smooth(48, 64, CV_8UC3);
  for (int r = 0; r < smooth.rows; ++r)
    for (int c = 0; c < smooth.cols; ++c)
      smooth.at<cv::Vec3b>(r, c) = cv::Vec3b(uchar(4 * c), uchar(5 * r), uchar(r + c));
  cv::Mat noise(37, 53, CV_8UC3), grey;
  cv::randu(noise, 0, 255);
  cv::extractChannel(noise, grey, 1);
  for (const cv::Mat& m : {smooth, noise, grey}) {
    expectSameAsOpenCv(encode(m, ".jpg"), "jpeg", true);
    expectSameAsOpenCv(encode(m, ".jpg", {cv::IMWRITE_JPEG_QUALITY, 40}), "jpeg q40", true);
    expectSameAsOpenCv(encode(m, ".jpg", {cv::IMWRITE_JPEG_PROGRESSIVE, 1}), "progressive", true);
    expectSameAsOpenCv(encode(m, ".jpg", {cv::IMWRITE_JPEG_RST_INTERVAL, 2}), "restart markers", true);
  }
}

// OpenCV decodes damaged JPEG data into an image and lets libjpeg print "Corrupt JPEG data: 181
// extraneous bytes before marker 0xd9" with no file; here it is an error naming the file.
TEST(JpegDecode, CorruptDataIsAnErrorNamingTheFile) {
  cv::Mat m(120, 160, CV_8UC3);
  cv::randu(m, 0, 255);
  std::string bytes = encode(m, ".jpg");
  for (size_t i = bytes.size() / 2; i < bytes.size() / 2 + 40; ++i) bytes[i] = static_cast<char>(bytes[i] ^ 0x5a);
  try {
    (void)decodeJpeg(bytes, "dir/x.jpg");
    FAIL() << "corrupt JPEG data was decoded";
  } catch (const DatasetError& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("dir/x.jpg"), std::string::npos) << w;
    EXPECT_NE(w.find("JPEG data is corrupt: Corrupt JPEG data"), std::string::npos) << w;
  }
  EXPECT_THROW(decodeJpeg(bytes.substr(0, 300), "dir/x.jpg"), DatasetError);
  EXPECT_THROW(decodeJpeg("\xff\xd8 not a jpeg", "dir/x.jpg"), DatasetError);
}

}  // namespace
}  // namespace hl
