#include "dataset/png_decode.h"

#include <png.h>

#include <csetjmp>
#include <cstring>
#include <vector>

#include "util/errors.h"

namespace hl {

namespace {

struct PngSource {
  const std::string* bytes = nullptr;
  size_t pos = 0;
};

struct PngFailure {
  char message[256] = {};  // plain data: the longjmp out of libpng skips no destructor
};

void readPngBytes(png_structp png, png_bytep out, png_size_t n) {
  auto* s = static_cast<PngSource*>(png_get_io_ptr(png));
  if (n > s->bytes->size() - s->pos) png_error(png, "the file ends early (truncated)");
  std::memcpy(out, s->bytes->data() + s->pos, n);
  s->pos += n;
}

[[noreturn]] void onPngError(png_structp png, png_const_charp message) {
  auto* f = static_cast<PngFailure*>(png_get_error_ptr(png));
  std::snprintf(f->message, sizeof f->message, "%s", message);
  png_longjmp(png, 1);
}

void onPngWarning(png_structp, png_const_charp) {}  // benign (colour profiles, unknown chunks)

struct PngTarget {
  cv::Mat image;
  std::vector<png_bytep> rows;
};

// Everything between setjmp and a longjmp is libpng calls and plain data; the Mat lives in
// `out`, outside this frame. Returns false with `f` filled when libpng reports an error.
bool readPng(png_structp png, png_infop info, PngTarget* out) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_info(png, info);
  // The channels cv::imdecode(IMREAD_UNCHANGED) gives: grey 1 (a transparent shade dropped),
  // grey + alpha as BGRA, colour and palettes BGR, or BGRA with alpha or a transparent colour.
  const int type = png_get_color_type(png, info), depth = png_get_bit_depth(png, info);
  const bool trns = png_get_valid(png, info, PNG_INFO_tRNS) != 0;
  if (type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if (type == PNG_COLOR_TYPE_GRAY && depth < 8) png_set_expand_gray_1_2_4_to_8(png);
  if (type == PNG_COLOR_TYPE_GRAY_ALPHA) png_set_gray_to_rgb(png);
  if (trns && type != PNG_COLOR_TYPE_GRAY) png_set_tRNS_to_alpha(png);
  if (depth == 16) png_set_swap(png);  // little-endian host (static_assert in feature_blob)
  png_set_bgr(png);
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  const int w = static_cast<int>(png_get_image_width(png, info)), h = static_cast<int>(png_get_image_height(png, info));
  const int channels = png_get_channels(png, info), bits = png_get_bit_depth(png, info);
  out->image.create(h, w, CV_MAKETYPE(bits == 16 ? CV_16U : CV_8U, channels));
  out->rows.resize(static_cast<size_t>(h));
  for (int r = 0; r < h; ++r) out->rows[static_cast<size_t>(r)] = out->image.ptr<png_byte>(r);
  png_read_image(png, out->rows.data());
  png_read_end(png, nullptr);
  return true;
}

}  // namespace

cv::Mat decodePng(const std::string& bytes, const std::filesystem::path& name) {
  PngFailure failure;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &failure, onPngError, onPngWarning);
  if (!png) throw DatasetError(name, 0, "data", "PNG decoder could not start");
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    throw DatasetError(name, 0, "data", "PNG decoder could not start");
  }
  PngSource source{&bytes, 0};
  png_set_read_fn(png, &source, readPngBytes);
  PngTarget target;
  const bool ok = readPng(png, info, &target);
  png_destroy_read_struct(&png, &info, nullptr);
  if (!ok) throw DatasetError(name, 0, "data", std::string("PNG cannot be decoded: ") + failure.message);
  return std::move(target.image);
}

}  // namespace hl
