#include "dataset/jpeg_decode.h"

#include <csetjmp>
#include <cstdio>
#include <vector>

#include <jpeglib.h>
#include <opencv2/imgcodecs.hpp>

#include "util/errors.h"

namespace hl {

namespace {

// Plain data only: the longjmp out of libjpeg skips no destructor.
struct JpegErrors {
  jpeg_error_mgr base;
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX] = {};
  bool corrupt = false;  // a warning: libjpeg went on over damaged data
};

[[noreturn]] void onJpegError(j_common_ptr c) {
  auto* e = reinterpret_cast<JpegErrors*>(c->err);
  (*c->err->format_message)(c, e->message);
  std::longjmp(e->jump, 1);
}

void onJpegMessage(j_common_ptr c, int level) {
  auto* e = reinterpret_cast<JpegErrors*>(c->err);
  if (level < 0 && !e->corrupt) {  // a warning (trace messages have level >= 0)
    e->corrupt = true;
    (*c->err->format_message)(c, e->message);
  }
}

struct JpegTarget {
  cv::Mat image;
  bool cmyk = false;
};

bool readJpeg(jpeg_decompress_struct* d, JpegErrors* e, const std::string* bytes, JpegTarget* out) {
  if (setjmp(e->jump)) return false;
  jpeg_create_decompress(d);
  jpeg_mem_src(d, reinterpret_cast<const unsigned char*>(bytes->data()), static_cast<unsigned long>(bytes->size()));
  jpeg_read_header(d, TRUE);
  if (d->num_components == 4) {  // CMYK or YCCK: OpenCV converts those its own way
    out->cmyk = true;
  } else {
    d->out_color_space = d->num_components == 1 ? JCS_GRAYSCALE : JCS_EXT_BGR;
  }
  jpeg_start_decompress(d);
  out->image.create(static_cast<int>(d->output_height), static_cast<int>(d->output_width),
                    CV_8UC(d->output_components));
  while (d->output_scanline < d->output_height) {
    JSAMPROW row = out->image.ptr<JSAMPLE>(static_cast<int>(d->output_scanline));
    jpeg_read_scanlines(d, &row, 1);
  }
  jpeg_finish_decompress(d);
  return true;
}

}  // namespace

cv::Mat decodeJpeg(const std::string& bytes, const std::filesystem::path& name) {
  jpeg_decompress_struct d{};
  JpegErrors e;
  d.err = jpeg_std_error(&e.base);
  e.base.error_exit = onJpegError;
  e.base.emit_message = onJpegMessage;
  JpegTarget target;
  const bool ok = readJpeg(&d, &e, &bytes, &target);
  jpeg_destroy_decompress(&d);
  if (!ok) throw DatasetError(name, 0, "data", std::string("JPEG cannot be decoded: ") + e.message);
  if (e.corrupt) throw DatasetError(name, 0, "data", std::string("JPEG data is corrupt: ") + e.message);
  if (!target.cmyk) return std::move(target.image);
  const cv::Mat buf(1, static_cast<int>(bytes.size()), CV_8UC1, const_cast<char*>(bytes.data()));
  return cv::imdecode(buf, cv::IMREAD_UNCHANGED);
}

}  // namespace hl
