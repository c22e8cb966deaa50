// extractFeatures(): validates, then handles the view kind (panorama seam padding, stereo
// sub-images) around the per-image detectors, applies the budget and adds colour moments.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include <opencv2/core.hpp>

#include "features/colour_moments.h"
#include "features/column_segments.h"
#include "features/detectors.h"
#include "util/yaml_util.h"

namespace hl {
namespace {

bool known(const std::string& name) {
  const std::vector<std::string> names = extractorNames();
  return std::find(names.begin(), names.end(), name) != names.end();
}

std::string namesList() {
  std::string s;
  for (const std::string& n : extractorNames()) s += (s.empty() ? "" : ", ") + n;
  return s;
}

// Descriptor width and type of each extractor, so an empty set still says what it holds.
std::pair<int, int> descriptorShape(const std::string& name) {
  if (name == "orb") return {32, CV_8U};
  if (name == "akaze") return {61, CV_8U};  // MLDB, 486 bits
  if (name == "column-segments") return {kColumnSegmentDims, CV_32F};
  return {128, CV_32F};
}

// Features of one contiguous image (its pixels), keeping window `w`, with colour if asked.
struct Part {
  detail::Detection d;
  cv::Mat colour;
};

Part extractPart(const cv::Mat& image, const ExtractorOptions& o, const detail::Window& w) {
  Part p;
  p.d = o.name == "column-segments" ? detail::detectColumnSegments(image, o, w) : detail::detectOpenCv(image, o, w);
  if (o.colour && image.channels() == 3) {
    if (o.name == "column-segments") {
      // The seed's moments are taken along the segment itself.
      std::vector<cv::Rect> patches;
      for (const cv::KeyPoint& k : p.d.keypoints) patches.push_back(columnSegmentPixels(k));
      p.colour = colourMoments(image, patches);
    } else {
      p.colour = colourMoments(image, p.d.keypoints);
    }
  }
  return p;
}

// Appends a part's features, moving keypoints by `dx` to full-view pixels.
void append(FeatureSet& f, Part&& p, float dx, int sub) {
  for (cv::KeyPoint k : p.d.keypoints) {
    k.pt.x += dx;
    f.keypoints.push_back(k);
    f.sub_image.push_back(sub);
  }
  if (!p.d.descriptors.empty()) f.descriptors.push_back(p.d.descriptors);
  if (!p.colour.empty()) f.colour.push_back(p.colour);
}

}  // namespace

std::vector<std::string> extractorNames() { return {"sift", "sift-upright", "orb", "akaze", "column-segments"}; }

std::string ExtractorOptions::check() const {
  if (!known(name)) return "name: unknown extractor '" + name + "' (valid: " + namesList() + ")";
  if (max_features < 0) return "max_features: must be >= 0 (0 = all)";
  if (sift_octave_layers < 1 || sift_octave_layers > 10) return "sift_octave_layers: must be in [1, 10]";
  if (!(sift_contrast_threshold > 0.0) || !std::isfinite(sift_contrast_threshold))
    return "sift_contrast_threshold: must be > 0";
  if (!(sift_edge_threshold > 0.0) || !std::isfinite(sift_edge_threshold)) return "sift_edge_threshold: must be > 0";
  if (!(sift_sigma > 0.0) || !std::isfinite(sift_sigma)) return "sift_sigma: must be > 0";
  if (orb_levels < 1 || orb_levels > 20) return "orb_levels: must be in [1, 20]";
  if (!(orb_scale_factor > 1.0) || !(orb_scale_factor <= 4.0)) return "orb_scale_factor: must be in (1, 4]";
  if (orb_fast_threshold < 1 || orb_fast_threshold > 254) return "orb_fast_threshold: must be in [1, 254]";
  if (!(akaze_threshold > 0.0) || !std::isfinite(akaze_threshold)) return "akaze_threshold: must be > 0";
  if (!(segment_min_gradient > 0.0) || !std::isfinite(segment_min_gradient)) return "segment_min_gradient: must be > 0";
  if (segment_min_length < 2) return "segment_min_length: must be >= 2";
  if (segment_column_step < 1) return "segment_column_step: must be >= 1";
  if (seam_margin < 0 || seam_margin > 1024) return "seam_margin: must be in [0, 1024]";
  return "";
}

std::string ExtractorOptions::key() const {
  std::ostringstream k;
  // Bump kExtractionVersion whenever extraction code changes its output: cached features made
  // by older code then stop matching the key.
  constexpr int kExtractionVersion = 1;
  k << name << ";v=" << kExtractionVersion << ";n=" << max_features;
  if (name == "sift" || name == "sift-upright")
    k << ";layers=" << sift_octave_layers << ";contrast=" << formatNumber(sift_contrast_threshold)
      << ";edge=" << formatNumber(sift_edge_threshold) << ";sigma=" << formatNumber(sift_sigma);
  if (name == "orb")
    k << ";levels=" << orb_levels << ";scale=" << formatNumber(orb_scale_factor) << ";fast=" << orb_fast_threshold;
  if (name == "akaze") k << ";threshold=" << formatNumber(akaze_threshold);
  if (name == "column-segments")
    k << ";gradient=" << formatNumber(segment_min_gradient) << ";length=" << segment_min_length
      << ";step=" << segment_column_step;
  k << ";colour=" << (colour ? 1 : 0) << ";seam=" << seam_margin;
  return k.str();
}

namespace detail {

bool Window::contains(float x) const {
  return x >= static_cast<float>(x_begin) - 0.5f && x < static_cast<float>(x_end) - 0.5f;
}

std::vector<int> selectStrongest(const std::vector<cv::KeyPoint>& kps, const Window& w) {
  std::vector<int> idx;
  for (std::size_t i = 0; i < kps.size(); ++i)
    if (w.contains(kps[i].pt.x)) idx.push_back(static_cast<int>(i));
  auto stronger = [&](int ia, int ib) {
    const cv::KeyPoint& a = kps[static_cast<std::size_t>(ia)];
    const cv::KeyPoint& b = kps[static_cast<std::size_t>(ib)];
    return std::tie(b.response, a.pt.y, a.pt.x, a.size, a.angle, a.octave, a.class_id) <
           std::tie(a.response, b.pt.y, b.pt.x, b.size, b.angle, b.octave, b.class_id);
  };
  std::sort(idx.begin(), idx.end(), stronger);
  if (w.budget > 0 && idx.size() > static_cast<std::size_t>(w.budget)) idx.resize(static_cast<std::size_t>(w.budget));
  return idx;
}

}  // namespace detail

FeatureSet extractFeatures(const View& view, const ExtractorOptions& options) {
  if (!known(options.name))
    throw std::invalid_argument("extractFeatures: unknown extractor name '" + options.name +
                                "' (valid: " + namesList() + ")");
  if (std::string e = options.check(); !e.empty())
    throw std::invalid_argument("extractFeatures: ExtractorOptions." + e);
  const cv::Mat& img = view.image;
  if (img.empty()) throw std::invalid_argument("extractFeatures: view '" + view.spec.name + "' has no image");
  if (img.depth() != CV_8U || (img.channels() != 1 && img.channels() != 3))
    throw std::invalid_argument("extractFeatures: view '" + view.spec.name + "' image must be CV_8UC1 or CV_8UC3");

  FeatureSet f;
  f.extractor = options.key();
  const auto [dcols, dtype] = descriptorShape(options.name);
  f.descriptors = cv::Mat(0, dcols, dtype);
  const bool colour = options.colour && img.channels() == 3;
  if (colour) f.colour = cv::Mat(0, kColourMomentDims, CV_32F);

  if (view.spec.kind == ViewKind::Panorama) {
    // Wrapped margins give features near the seam their full neighbourhood; only those
    // centred in the original columns are kept, so none is found twice.
    const int m = std::min(options.seam_margin, img.cols);
    cv::Mat padded;
    cv::copyMakeBorder(img, padded, 0, 0, m, m, cv::BORDER_WRAP);
    const detail::Window w{m, m + img.cols, options.max_features};
    append(f, extractPart(padded, options, w), -static_cast<float>(m), 0);
  } else if (view.spec.kind == ViewKind::StereoStrip && view.spec.strip.sub_images.size() > 1) {
    // Each sub-image alone (their borders are discontinuities); the budget shared evenly.
    const auto& subs = view.spec.strip.sub_images;
    const int n = static_cast<int>(subs.size());
    int total = 0;
    for (const PinholeIntrinsics& s : subs) total += std::max(0, s.width);
    if (total != img.cols)
      throw std::invalid_argument("extractFeatures: view '" + view.spec.name +
                                  "' spec.strip.sub_images widths sum to " + std::to_string(total) +
                                  " px, the image is " + std::to_string(img.cols) + " wide");
    int x0 = 0;
    for (int i = 0; i < n; ++i) {
      const int width = subs[static_cast<std::size_t>(i)].width;
      if (width <= 0) continue;
      const int budget =
          options.max_features == 0 ? 0 : options.max_features / n + (i < options.max_features % n ? 1 : 0);
      const cv::Mat sub = img(cv::Rect(x0, 0, width, img.rows)).clone();
      if (options.max_features == 0 || budget > 0)
        append(f, extractPart(sub, options, detail::Window{0, width, budget}), static_cast<float>(x0), i);
      x0 += width;
    }
  } else {
    append(f, extractPart(img, options, detail::Window{0, img.cols, options.max_features}), 0.0f, 0);
  }
  return f;
}

}  // namespace hl
