// holistic-sweep at small size: the light changes themselves, and the known trade-off (the
// correspondence methods keep their field under a global light change, the image-difference
// methods lose theirs), option checks, the CSV round trip and thread-count independence.
#include <gtest/gtest.h>

#include <cmath>

#include "experiments/experiments.h"
#include "experiments/holistic/holistic_sweep.h"
#include "geometry/angles.h"
#include "sim/illumination.h"
#include "sim/views.h"

namespace hl {
namespace {

TEST(Illumination, GainGammaAndSideLight) {
  View v;
  v.spec = simPanoramaSpec(8, 2);
  v.image = cv::Mat(2, 8, CV_8UC1, cv::Scalar(100));
  View dim = v;
  dim.image = v.image.clone();
  relight(dim, *illuminationByName("dim"));
  EXPECT_EQ(dim.image.at<uchar>(0, 0), 60);
  View gamma = v;
  gamma.image = v.image.clone();
  relight(gamma, *illuminationByName("gamma"));
  EXPECT_EQ(gamma.image.at<uchar>(1, 3), static_cast<int>(std::lround(255 * std::pow(100 / 255.0, 1.8))));
  // The side light: brightest at bearing 0 (the panorama's middle columns), darkest behind.
  View side = v;
  side.image = v.image.clone();
  relight(side, *illuminationByName("side"));
  int hi = 0, lo = 255;
  for (int u = 0; u < 8; ++u) {
    hi = std::max<int>(hi, side.image.at<uchar>(0, u));
    lo = std::min<int>(lo, side.image.at<uchar>(0, u));
  }
  EXPECT_GE(hi, 135);
  EXPECT_LE(lo, 65);
  EXPECT_FALSE(illuminationByName("moon"));
  View wrong = v;
  wrong.image = cv::Mat(2, 8, CV_32FC1, cv::Scalar(0.5));
  EXPECT_THROW(relight(wrong, Illumination{}), std::invalid_argument);
}

TEST(HolisticSweep, FeaturesKeepTheirFieldUnderDimLightImageDifferencesDoNot) {
  HolisticSweepOptions o;
  o.widths = {288};
  o.lights = {"none", "dim"};
  o.methods = {"argyros", "warping"};
  o.cell_stride = 3;
  const std::vector<SweepRow> none = runHolisticSweepUnit(o, 0, {}), dim = runHolisticSweepUnit(o, 1, {});
  ASSERT_EQ(none.size(), 2u);
  ASSERT_EQ(dim.size(), 2u);
  EXPECT_EQ(none[0].method, "argyros");
  EXPECT_EQ(dim[1].light, "dim");
  EXPECT_LT(rad2deg(none[1].aae), 25.0);  // warping in the same light
  EXPECT_GT(rad2deg(dim[1].aae), rad2deg(none[1].aae) + 25.0);
  EXPECT_LT(std::abs(rad2deg(dim[0].aae - none[0].aae)), 10.0);  // argyros hardly notices
  EXPECT_GE(dim[0].return_ratio, none[0].return_ratio - 0.15);
  // The rows survive their CSV text, bit for bit.
  const std::string csv = sweepRowsCsv(dim, false);
  EXPECT_EQ(sweepRowsCsv(parseSweepRows(csv), false), csv);
  EXPECT_THROW(parseSweepRows("1,2,3\n"), std::invalid_argument);
}

TEST(HolisticSweep, OptionsAreCheckedAndUnitsRunAlikeAtAnyThreadCount) {
  HolisticSweepOptions o;
  o.widths = {100};
  EXPECT_NE(o.check().find("multiples of 72"), std::string::npos);
  o = {};
  o.lights = {"moon"};
  EXPECT_NE(o.check().find("moon"), std::string::npos);
  o = {};
  o.methods = {"ridf"};
  EXPECT_NE(o.check().find("no direction"), std::string::npos);
  EXPECT_EQ(HolisticSweepOptions{}.units(), 15);
  const Experiment* e = findExperiment("holistic-sweep");
  ASSERT_TRUE(e);
  ExperimentArgs a = defaultArgs(*e);
  a.values["widths"] = "72";
  a.values["lights"] = "none,side";
  a.values["methods"] = "warping,minwarping";
  a.values["cell-stride"] = "4";
  a.threads = 1;
  const ExperimentOutput one = runExperiment(*e, a, nullptr, {});
  a.threads = 2;
  const ExperimentOutput two = runExperiment(*e, a, nullptr, {});
  ASSERT_EQ(one.files.size(), 2u);
  EXPECT_EQ(one.files[0].content, two.files[0].content);
  EXPECT_NE(one.summary.find("minwarping"), std::string::npos);
  a.values["widths"] = "70";
  EXPECT_THROW(e->units(a), std::invalid_argument);
}

}  // namespace
}  // namespace hl
