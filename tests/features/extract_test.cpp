// Feature extraction: every extractor on rendered strips and panoramas, budgets, the seam, determinism, errors.
#include <gtest/gtest.h>

#include <cstdio>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "extract_fixtures.h"
#include "features/column_segments.h"
#include "features/extractor.h"
#include "sim/views.h"

namespace hl {
namespace {

using test::named;
using test::pano;
using test::strip;

// Copies of cached views with new pixels: the image is written into a fresh matrix (a copied
// cv::Mat shares its pixels, and OpenCV writes in place into a matrix of the right size).
View withImage(const View& v, cv::Mat image) {
  View out = v;
  out.image = std::move(image);
  return out;
}

View grey(const View& v) {
  cv::Mat g;
  cv::cvtColor(v.image, g, cv::COLOR_BGR2GRAY);
  return withImage(v, g);
}

// The panorama turned by half a revolution: column u moves to (u + w/2) mod w.
View rolled(const View& v) {
  const int h = v.image.cols / 2;
  cv::Mat r;
  cv::hconcat(v.image.colRange(h, v.image.cols), v.image.colRange(0, h), r);
  return withImage(v, r);
}

void expectShape(const FeatureSet& f, const std::string& name) {
  ASSERT_EQ(f.descriptors.rows, static_cast<int>(f.size())) << name;
  ASSERT_EQ(f.sub_image.size(), f.size()) << name;
  const bool binary = name == "orb" || name == "akaze";
  EXPECT_EQ(f.binary(), binary) << name;
  EXPECT_EQ(f.descriptors.depth(), binary ? CV_8U : CV_32F) << name;
  if (name == "column-segments") {
    EXPECT_EQ(f.descriptors.cols, kColumnSegmentDims);
  }
  if (name == "sift" || name == "sift-upright") {
    EXPECT_EQ(f.descriptors.cols, 128);
  }
  if (!binary) {
    EXPECT_TRUE(cv::checkRange(f.descriptors)) << name << ": NaN or infinite descriptor";
  }
  EXPECT_EQ(f.extractor, named(name).key());
}

TEST(Extractor, EveryExtractorOnStripStaysInItsSubImages) {
  const View& v = strip();
  ASSERT_EQ(v.spec.strip.sub_images.size(), 5u);
  for (const std::string& name : extractorNames()) {
    const FeatureSet f = extractFeatures(v, named(name));
    expectShape(f, name);
    EXPECT_GE(f.size(), 50u) << name;
    EXPECT_LE(f.size(), 2000u) << name;
    std::vector<int> per_sub(5, 0);
    for (std::size_t i = 0; i < f.size(); ++i) {
      const int s = f.sub_image[i];
      ASSERT_GE(s, 0);
      ASSERT_LT(s, 5);
      ++per_sub[static_cast<std::size_t>(s)];
      // Sub-image s spans columns [160 s, 160 (s + 1)).
      EXPECT_GE(f.keypoints[i].pt.x, 160.0f * static_cast<float>(s) - 0.5f) << name;
      EXPECT_LT(f.keypoints[i].pt.x, 160.0f * static_cast<float>(s + 1) - 0.5f) << name;
      EXPECT_EQ(v.spec.subImageOf(f.keypoints[i].pt.x), s) << name;
    }
    // The lab has texture all round: every sub-image contributes.
    for (int s = 0; s < 5; ++s) EXPECT_GT(per_sub[static_cast<std::size_t>(s)], 0) << name << " sub-image " << s;
  }
}

TEST(Extractor, EveryExtractorOnPanoramaKeepsKeypointsInsideTheImage) {
  const View& v = pano();
  for (const std::string& name : extractorNames()) {
    const FeatureSet f = extractFeatures(v, named(name));
    expectShape(f, name);
    EXPECT_GE(f.size(), 50u) << name;
    for (const cv::KeyPoint& k : f.keypoints) {
      EXPECT_GE(k.pt.x, -0.5f) << name;
      EXPECT_LT(k.pt.x, static_cast<float>(v.image.cols) - 0.5f) << name;
    }
    for (int s : f.sub_image) EXPECT_EQ(s, 0);
  }
}

TEST(Extractor, GreyImagesWorkAndHaveNoColour) {
  ExtractorOptions o;
  o.colour = true;
  const FeatureSet f = extractFeatures(grey(strip()), o);
  EXPECT_GE(f.size(), 50u);
  EXPECT_TRUE(f.colour.empty());
  View mono = grey(strip());
  mono.spec = ViewSpec::makePinhole("mono", ViewKind::Mono, pinholeFromFov(800, 120, 1.0));
  EXPECT_GE(extractFeatures(mono, o).size(), 50u);
}

TEST(Extractor, TinyImagesGiveFewOrNoFeaturesWithoutError) {
  for (const cv::Size size : {cv::Size(1, 1), cv::Size(1, 60), cv::Size(60, 1), cv::Size(9, 9), cv::Size(62, 62)})
    for (const ViewKind kind : {ViewKind::Mono, ViewKind::Panorama})
      for (const std::string& name : extractorNames()) {
        View v;
        v.spec.kind = kind;
        v.image = cv::Mat(size, CV_8UC3);
        cv::randu(v.image, 0, 255);
        ExtractorOptions o = named(name);
        o.colour = true;
        FeatureSet f;
        ASSERT_NO_THROW(f = extractFeatures(v, o)) << name << " " << size;
        EXPECT_EQ(f.descriptors.rows, static_cast<int>(f.size()));
        EXPECT_EQ(f.colour.rows, static_cast<int>(f.size()));
        if (name == "orb") {
          EXPECT_EQ(f.size(), 0u) << "ORB keeps nothing within 31 px of a border";
        }
      }
}

TEST(Extractor, UprightSiftHasAngleZeroAndNoDuplicates) {
  const FeatureSet up = extractFeatures(pano(), named("sift-upright"));
  ASSERT_GT(up.size(), 0u);
  for (const cv::KeyPoint& k : up.keypoints) EXPECT_EQ(k.angle, 0.0f);
  for (std::size_t i = 0; i < up.size(); ++i)
    for (std::size_t j = i + 1; j < up.size(); ++j)
      EXPECT_FALSE(up.keypoints[i].pt == up.keypoints[j].pt && up.keypoints[i].size == up.keypoints[j].size &&
                   up.keypoints[i].octave == up.keypoints[j].octave)
          << "duplicate at " << up.keypoints[i].pt;
  // Plain SIFT does orient its keypoints, and finds some extrema more than once.
  const FeatureSet rot = extractFeatures(pano(), named("sift"));
  const auto oriented =
      std::count_if(rot.keypoints.begin(), rot.keypoints.end(), [](const cv::KeyPoint& k) { return k.angle != 0.0f; });
  EXPECT_GT(oriented, static_cast<long>(rot.size() / 2));
  EXPECT_GT(rot.size(), up.size());
}

TEST(Extractor, BudgetKeepsTheStrongestAndIsSharedBetweenSubImages) {
  const View& v = strip();
  ExtractorOptions all = named("sift");
  all.max_features = 0;
  ExtractorOptions some = all;
  some.max_features = 52;  // 11 + 11 + 10 + 10 + 10
  const FeatureSet fa = extractFeatures(v, all);
  const FeatureSet fs = extractFeatures(v, some);
  ASSERT_EQ(fs.size(), 52u);
  ASSERT_GT(fa.size(), fs.size());
  for (int s = 0; s < 5; ++s) {
    float weakest_kept = std::numeric_limits<float>::max(), strongest_dropped = 0.0f;
    int kept = 0;
    for (std::size_t i = 0; i < fs.size(); ++i)
      if (fs.sub_image[i] == s) weakest_kept = std::min(weakest_kept, fs.keypoints[i].response), ++kept;
    for (std::size_t i = 0; i < fa.size(); ++i) {
      if (fa.sub_image[i] != s) continue;
      const bool is_kept = std::any_of(fs.keypoints.begin(), fs.keypoints.end(),
                                       [&](const cv::KeyPoint& k) { return k.pt == fa.keypoints[i].pt; });
      if (!is_kept) strongest_dropped = std::max(strongest_dropped, fa.keypoints[i].response);
    }
    EXPECT_EQ(kept, s < 2 ? 11 : 10) << "sub-image " << s;
    EXPECT_GE(weakest_kept, strongest_dropped) << "sub-image " << s;
  }
  ExtractorOptions one = named("orb");
  one.max_features = 30;
  EXPECT_EQ(extractFeatures(pano(), one).size(), 30u);
}

TEST(Extractor, UprightDescriptorsDoNotDependOnTheBudget) {
  // Blurred, the strongest features are all coarse: describing only those, OpenCV would build
  // its pyramid without the doubled octave the detector used (and so describe them differently).
  cv::Mat blurred;
  cv::GaussianBlur(pano().image, blurred, cv::Size(), 1.5);
  const View v = withImage(pano(), blurred);
  ExtractorOptions all = named("sift-upright");
  all.max_features = 0;
  ExtractorOptions few = all;
  few.max_features = 40;
  const FeatureSet fa = extractFeatures(v, all);
  const FeatureSet ff = extractFeatures(v, few);
  ASSERT_EQ(ff.size(), 40u);
  auto doubled = [](const cv::KeyPoint& k) { return static_cast<signed char>(k.octave & 255) < 0; };
  ASSERT_TRUE(std::none_of(ff.keypoints.begin(), ff.keypoints.end(), doubled)) << "test premise: all kept are coarse";
  ASSERT_TRUE(std::any_of(fa.keypoints.begin(), fa.keypoints.end(), doubled)) << "test premise: some are fine";
  for (std::size_t i = 0; i < ff.size(); ++i) {
    bool same = false;
    for (std::size_t j = 0; j < fa.size() && !same; ++j)
      same = fa.keypoints[j].pt == ff.keypoints[i].pt && fa.keypoints[j].size == ff.keypoints[i].size &&
             cv::norm(fa.descriptors.row(static_cast<int>(j)), ff.descriptors.row(static_cast<int>(i)), cv::NORM_INF) ==
                 0.0;
    EXPECT_TRUE(same) << "keypoint " << ff.keypoints[i].pt << " has another descriptor under a budget";
  }
}

// Fraction of `a`'s features found in `b` at u + shift (mod width) with the same scale and a
// near-identical descriptor; `band` > 0 restricts to features within `band` px of a's seam,
// `level0` to features of the finest pyramid level.
double fractionFoundShifted(const FeatureSet& a, const FeatureSet& b, float shift, float width, float band, bool level0,
                            int* considered) {
  int total = 0, found = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const cv::KeyPoint& k = a.keypoints[i];
    if (band > 0 && k.pt.x > band && k.pt.x < width - band - 1) continue;
    if (level0 && k.octave != 0) continue;
    ++total;
    float u = k.pt.x + shift;
    if (u >= width - 0.5f) u -= width;
    for (std::size_t j = 0; j < b.size(); ++j) {
      const cv::KeyPoint& m = b.keypoints[j];
      if (std::abs(m.pt.x - u) > 0.05f || std::abs(m.pt.y - k.pt.y) > 0.05f || std::abs(m.size - k.size) > 0.05f)
        continue;
      const int norm = a.binary() ? cv::NORM_HAMMING : cv::NORM_L2;
      const double d = cv::norm(a.descriptors.row(static_cast<int>(i)), b.descriptors.row(static_cast<int>(j)), norm);
      const double scale = a.binary() ? 8.0 * a.descriptors.cols : cv::norm(a.descriptors.row(static_cast<int>(i)));
      if (d <= 0.05 * scale) {
        ++found;
        break;
      }
    }
  }
  *considered = total;
  return total == 0 ? 0.0 : static_cast<double>(found) / total;
}

TEST(Extractor, PanoramaSeamIsInvisible) {
  const View& v = pano();
  const View r = rolled(v);
  ASSERT_GT(cv::norm(v.image, r.image, cv::NORM_L1), 0.0) << "test premise: the panorama is not periodic";
  const float width = static_cast<float>(v.image.cols);
  for (const std::string& name : extractorNames()) {
    ExtractorOptions o = named(name);
    o.max_features = 0;  // a budget would cut differently where responses tie
    const FeatureSet a = extractFeatures(v, o);
    const FeatureSet b = extractFeatures(r, o);
    // ORB resamples its levels by 1.2, so coarser levels do not move by whole pixels when the
    // image is rolled (nothing to do with the seam): compare its finest level only.
    const bool level0 = name == "orb";
    int n[4] = {0, 0, 0, 0};
    // Every feature of the original reappears half a turn on, and vice versa; features near
    // the original seam sit mid-image once rolled: found there too, with the same descriptor;
    // and those near the rolled image's seam are the original's mid-image ones.
    const double found[4] = {fractionFoundShifted(a, b, width / 2, width, 0, level0, &n[0]),
                             fractionFoundShifted(b, a, width / 2, width, 0, level0, &n[1]),
                             fractionFoundShifted(a, b, width / 2, width, 16, level0, &n[2]),
                             fractionFoundShifted(b, a, width / 2, width, 16, level0, &n[3])};
    std::printf("[ measured ] %s: found shifted %.3f of %d, %.3f of %d; near the seam %.3f of %d, %.3f of %d\n",
                name.c_str(), found[0], n[0], found[1], n[1], found[2], n[2], found[3], n[3]);
    // Measured (this test): 0.999 or more of 570 to 1,644 features, every one of the 22 to 89
    // near a seam. Allowed: 0.5 % lost overall, one near a seam.
    EXPECT_GE(found[0], 0.995) << name;
    EXPECT_GE(found[1], 0.995) << name;
    EXPECT_GE(found[2] * n[2], n[2] - 1.5) << name;
    EXPECT_GE(found[3] * n[3], n[3] - 1.5) << name;
    EXPECT_GE(n[0], 500) << name;
    EXPECT_GE(n[2], 20) << name << ": too few features near the seam to test it";
    EXPECT_GE(n[3], 20) << name << ": too few features near the rolled seam to test it";
    // None found twice (once in the wrapped margin, once inside).
    for (std::size_t i = 0; i < a.size(); ++i)
      for (std::size_t j = i + 1; j < a.size(); ++j)
        if (a.keypoints[i].pt == a.keypoints[j].pt && a.keypoints[i].size == a.keypoints[j].size) {
          EXPECT_NE(a.keypoints[i].angle, a.keypoints[j].angle) << name << " duplicate at " << a.keypoints[i].pt;
        }
  }
}

TEST(Extractor, DeterministicAcrossRunsAndThreadCounts) {
  const int threads = cv::getNumThreads();
  for (const std::string& name : extractorNames()) {
    ExtractorOptions o = named(name);
    o.colour = true;
    const FeatureSet a = extractFeatures(pano(), o);
    const FeatureSet b = extractFeatures(pano(), o);
    cv::setNumThreads(1);
    const FeatureSet c = extractFeatures(pano(), o);
    const FeatureSet d = extractFeatures(strip(), o);
    cv::setNumThreads(threads);
    EXPECT_TRUE(a == b) << name;
    EXPECT_TRUE(a == c) << name << ": differs with one thread";
    EXPECT_TRUE(d == extractFeatures(strip(), o)) << name << ": strip differs with one thread";
  }
}

TEST(FeatureSet, EqualityIsExact) {
  const FeatureSet a = extractFeatures(strip(), ExtractorOptions{});
  ASSERT_GT(a.size(), 0u);
  FeatureSet b = a;
  b.descriptors = a.descriptors.clone();
  EXPECT_TRUE(a == b);
  b.descriptors.at<float>(0, 5) += 1e-3f;
  EXPECT_FALSE(a == b);
  b = a;
  b.keypoints[0].pt.x += 1e-3f;
  EXPECT_FALSE(a == b);
  b = a;
  b.sub_image.back() = 7;
  EXPECT_FALSE(a == b);
  b = a;
  b.colour = cv::Mat(static_cast<int>(a.size()), 3, CV_32F, cv::Scalar(0));
  EXPECT_FALSE(a == b);
}

TEST(Extractor, ErrorsNameTheProblem) {
  const View& v = strip();
  try {
    extractFeatures(v, named("surf"));
    FAIL() << "no exception for an unknown name";
  } catch (const std::invalid_argument& e) {
    for (const std::string& n : extractorNames()) EXPECT_NE(std::string(e.what()).find(n), std::string::npos) << n;
  }
  ExtractorOptions o;
  o.max_features = -5;
  try {
    extractFeatures(v, o);
    FAIL() << "no exception for bad options";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("max_features"), std::string::npos) << e.what();
  }
  const View empty = withImage(v, cv::Mat());
  EXPECT_THROW(extractFeatures(empty, ExtractorOptions{}), std::invalid_argument);
  cv::Mat float_image;
  v.image.convertTo(float_image, CV_32F);
  const View wrong = withImage(v, float_image);
  EXPECT_THROW(extractFeatures(wrong, ExtractorOptions{}), std::invalid_argument);
  const View narrow = withImage(v, v.image.colRange(0, 700).clone());  // the sub-images add up to 800 px
  EXPECT_THROW(extractFeatures(narrow, ExtractorOptions{}), std::invalid_argument);
}

}  // namespace
}  // namespace hl
