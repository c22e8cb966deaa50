// The whole-image methods through the method table: what they need from HomingInput, what
// they return, and how their options are checked.
#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "geometry/angles.h"
#include "homing/comparison.h"
#include "homing/preset_fields.h"
#include "homing/registry.h"
#include "sim/render.h"
#include "sim/views.h"
#include "sim/world.h"

namespace hl {
namespace {

HomingInput panoramaInput(const Pose& home, const Pose& cur) {
  const World w = makeWorld("room-grid");
  HomingInput in;
  in.home_panorama = render(w, simPanoramaSpec(288, 60), home, {.supersample = 1, .threads = 2});
  in.current_panorama = render(w, simPanoramaSpec(288, 60), cur, {.supersample = 1, .threads = 2});
  return in;
}

TEST(HolisticMethods, NeedPanoramas) {
  for (const char* name : {"ridf", "mfdid", "warping", "minwarping"}) {
    const HomingVector v = makeMethod(name)->compute(HomingInput{});
    EXPECT_EQ(v.status, HomingStatus::Degenerate) << name;
    EXPECT_NE(v.reason.find("panorama"), std::string::npos) << v.reason;
  }
}

TEST(HolisticMethods, FlatOrMismatchedImagesAreDegenerateNotArbitrary) {
  HomingInput flat;
  View v;
  v.spec = simPanoramaSpec(96, 20);
  v.image = cv::Mat(20, 96, CV_8UC3, cv::Scalar(90, 100, 110));
  flat.home_panorama = flat.current_panorama = v;
  for (const char* name : {"ridf", "mfdid", "warping", "minwarping"})
    EXPECT_EQ(makeMethod(name)->compute(flat).status, HomingStatus::Degenerate) << name;
  HomingInput turned = flat;  // the same size, another orientation of column 0
  turned.current_panorama->spec.panorama.azimuth_left += 0.1;
  const HomingVector t = makeMethod("minwarping")->compute(turned);
  EXPECT_NE(t.reason.find("orientation"), std::string::npos) << t.reason;
  HomingInput odd = flat;  // two channels: refused, not read as grey
  odd.home_panorama->image = cv::Mat(20, 96, CV_8UC2, cv::Scalar(1, 2));
  EXPECT_NE(makeMethod("ridf")->compute(odd).reason.find("grey or BGR"), std::string::npos);
}

TEST(HolisticMethods, GiveDirectionAndHeadingAgainstTruth) {
  const Pose home{.x = 0.3, .y = -0.6, .heading = 0.0}, cur{.x = -0.3, .y = 0.3, .heading = 0.8};
  HomingInput in = panoramaInput(home, cur);
  in.home_compass = home.heading;  // mfdid aligns by the compass when both views have one
  in.current_compass = cur.heading;
  const HomingTruth truth = homingTruth(cur, home);
  const auto rows = runMethods(in, {"ridf", "mfdid", "minwarping", "warping"}, {}, truth);
  ASSERT_EQ(rows.size(), 4u);
  for (const auto& r : rows) ASSERT_TRUE(r.vector.ok()) << r.method << ": " << r.vector.reason;
  // ridf: a visual compass, no direction and so no direction error.
  EXPECT_FALSE(rows[0].vector.has_direction);
  EXPECT_FALSE(rows[0].errors->direction);
  ASSERT_TRUE(rows[0].errors->heading_change);  // 1.1 m from home in a room: the RIDF compass is off (below)
  EXPECT_LT(rad2deg(*rows[1].errors->direction), 30.0);
  EXPECT_LT(rad2deg(*rows[1].errors->heading_change), 1e-9);  // the compass it was given
  EXPECT_LT(rad2deg(*rows[2].errors->direction), 20.0);
  EXPECT_LT(rad2deg(*rows[2].errors->heading_change), 8.0);
  EXPECT_LT(rad2deg(*rows[3].errors->direction), 30.0);  // warping: equal distances assumed, in a room
  EXPECT_LT(rad2deg(*rows[3].errors->heading_change), 10.0);
}

TEST(HolisticMethods, RidfIsACompassNearHome) {
  const Pose home{.x = 0.3, .y = -0.6, .heading = 0.0};
  for (const Pose& cur : {Pose{.x = 0.4, .y = -0.6, .heading = 2.0}, Pose{.x = 0.3, .y = -0.45, .heading = -1.0}}) {
    const auto rows = runMethods(panoramaInput(home, cur), {"ridf"}, {}, homingTruth(cur, home));
    ASSERT_TRUE(rows[0].vector.ok());
    EXPECT_LT(rad2deg(*rows[0].errors->heading_change), 5.0);
  }
}

TEST(HolisticMethods, MfdidWithoutCompassAlignsByTheRidf) {
  const Pose home{.x = 0.0, .y = 0.0, .heading = 1.0}, cur{.x = 0.25, .y = 0.2, .heading = -0.5};
  const HomingInput in = panoramaInput(home, cur);
  const auto rows = runMethods(in, {"mfdid"}, {}, homingTruth(cur, home));
  ASSERT_TRUE(rows[0].vector.ok()) << rows[0].vector.reason;
  EXPECT_NE(rows[0].vector.reason.find("RIDF"), std::string::npos);
  EXPECT_LT(rad2deg(*rows[0].errors->heading_change), 10.0);
  EXPECT_LT(rad2deg(*rows[0].errors->direction), 45.0);
}

TEST(HolisticMethods, OptionsAreInTheTableAndChecked) {
  HomingOptions o;
  setPresetValue(o, "minwarping.width", "100");
  EXPECT_NE(checkMethodOptions("minwarping", o).find("multiple of direction_steps"), std::string::npos);
  EXPECT_THROW(makeMethod("minwarping", o), std::invalid_argument);
  setPresetValue(o, "minwarping.direction_steps", "50");
  setPresetValue(o, "minwarping.compass_steps", "25");
  EXPECT_EQ(checkMethodOptions("minwarping", o), "");
  setPresetValue(o, "ridf.metric", "correlation");
  EXPECT_EQ(o.ridf.metric, IdfMetric::Correlation);
  EXPECT_THROW(setPresetValue(o, "ridf.metric", "l2"), std::exception);
  EXPECT_THROW(setPresetValue(o, "mfdid.sky_rows", "1.5"), std::exception);
  EXPECT_EQ(methodInfo("ridf").motion, MotionKind::HeadingOnly);
}

}  // namespace
}  // namespace hl
