// Rectified stereo pairs: SGBM depth checked against the simulator's true depth, and the
// real KITTI pair.
#include <gtest/gtest.h>

#include <cstdio>

#include <algorithm>

#include "dataset/import_stereo.h"
#include "dataset/load.h"
#include "import_fixtures.h"
#include "testing.h"
#include "util/errors.h"

namespace hl {
namespace {

// Median |d - t| / t over pixels where both the matcher and the simulator have depth.
double medianRelativeError(const cv::Mat& depth, const cv::Mat& truth, double* valid_fraction) {
  std::vector<double> rel;
  int total = 0;
  for (int r = 0; r < truth.rows; ++r)
    for (int c = 0; c < truth.cols; ++c) {
      const float t = truth.at<float>(r, c), d = depth.at<float>(r, c);
      if (t <= 0) continue;
      ++total;
      if (d > 0) rel.push_back(std::abs(d - t) / t);
    }
  if (valid_fraction) *valid_fraction = total ? double(rel.size()) / total : 0.0;
  if (rel.empty()) return 1e9;
  std::nth_element(rel.begin(), rel.begin() + static_cast<long>(rel.size() / 2), rel.end());
  return rel[rel.size() / 2];
}

TEST(ImportStereo, SgbmDepthMatchesSimulatorTruth) {
  test::TempDir tmp;
  cv::Mat truth;
  double fx = 0;
  const auto dir = test::writeStereoPair(tmp.path() / "pair", 320, 240, 0.12, &truth, &fx);
  const auto before = test::snapshotFiles(dir);
  const Dataset ds = loadDataset(dir);
  EXPECT_EQ(ds.format, "stereo-pair");
  ASSERT_EQ(ds.snapshots.size(), 1u);
  const auto views = loadViews(ds, ds.snapshots[0]);
  ASSERT_EQ(views[0].depth.size(), truth.size());
  double valid = 0;
  const double err = medianRelativeError(views[0].depth, truth, &valid);
  std::cout << "[ measured ] SGBM on simulated stereo (320x240, baseline 0.12 m): median relative depth error " << err
            << ", valid fraction " << valid << "\n";
  EXPECT_LT(err, 0.02);   // measured (this test): 0.0178
  EXPECT_GT(valid, 0.8);  // measured (this test): 0.849
  double mn;
  cv::minMaxLoc(views[0].depth, &mn);
  EXPECT_GE(mn, 0.0);  // invalid disparities are 0, never negative or NaN
  EXPECT_TRUE(validateDataset(ds).ok());
  EXPECT_EQ(test::snapshotFiles(dir), before);
}

TEST(ImportStereo, KittiPair) {
  HL_REQUIRE_SHARED(dir, "kitti-stereo-pair");
  EXPECT_THROW(loadDataset(dir), DatasetError);  // no calibration
  LoadOptions o;
  o.intrinsics = LoadIntrinsics{718.856, 718.856, 607.1928, 185.2157};
  o.baseline_m = 0.573;
  const Dataset ds = loadDataset(dir, o);
  EXPECT_EQ(ds.views[0].imageSize(), cv::Size(1241, 376));
  EXPECT_EQ(stereoDisparities(1241), 160);
  const auto v = loadViews(ds, ds.snapshots[0]);
  const int valid = cv::countNonZero(v[0].depth > 0);
  EXPECT_GT(valid, 0.7 * static_cast<double>(v[0].depth.total()));  // measured (this test): 335,777 of 466,616
  double mn, mx;
  cv::minMaxLoc(v[0].depth, &mn, &mx, nullptr, nullptr, v[0].depth > 0);
  EXPECT_GE(mn, 718.856 * 0.573 / 160 - 1e-3);  // nothing nearer than the search range allows
  EXPECT_LT(mx, 718.856 * 0.573 / 0.0625 + 1);
}

}  // namespace
}  // namespace hl
