// A playback request set up in a world and on a grid database, and its run.json options read
// back: every option of every table, the world, view, noise and seeds survive.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "dataset/load.h"
#include "eval/playback_request.h"
#include "features/feature_option_tables.h"
#include "geometry/angles.h"
#include "homing/preset_fields.h"
#include "playback/playback_option_table.h"
#include "testing.h"
#include "util/errors.h"

namespace hl {
namespace {

template <class T>
void expectSameRows(const OptionTable<T>& t, const T& a, const T& b) {
  for (const auto& f : t) EXPECT_EQ(formatOptionValue(f, f.get(a)), formatOptionValue(f, f.get(b))) << f.name();
}

TEST(PlaybackRequest, WorldRequestRoundTripsThroughItsJson) {
  PlaybackRequest r;
  r.world = "lab";
  r.world_seed = 7;
  r.view = "pano";
  r.view_size = "180x40";
  r.world_options.noise.imu_sigma = deg2rad(0.5);
  r.world_options.noise.compass_sigma = deg2rad(2.0);
  r.world_options.noise.sonar_sigma = 0.03;
  r.world_options.robot_radius = 0.2;
  r.home = Pose{.x = 0.1, .y = -0.2, .heading = deg2rad(10.0)};
  r.start = Pose{.x = 1.5, .y = 0.3, .heading = deg2rad(-20.0)};
  r.options.method = "alv";
  r.options.max_steps = 12;
  r.options.motion.turn_bias_sigma = deg2rad(1.5);
  r.options.features.extractor.max_features = 300;
  r.options.features.match.ratio = 0.7;
  r.options.homing.hsv.g_a = 0.5;
  r.options.seed = 42;
  const PlaybackSetup s = setUpPlayback(r, nullptr);
  EXPECT_EQ(s.home_pose.x, 0.1);
  EXPECT_EQ(s.home.view.spec.imageSize().width, 180);
  const std::string json = playbackRequestJson(r, s, "test");
  const auto j = nlohmann::json::parse(json);
  EXPECT_EQ(j["world"], "lab");
  EXPECT_EQ(j["view_size"], "180x40");
  EXPECT_EQ(j["imu_noise_deg"], 0.5);
  EXPECT_EQ(j["turn_bias_deg"], 1.5);
  EXPECT_EQ(j["all"]["hsv"]["g_a"], 0.5);
  const PlaybackRequest back = playbackRequestFromJson(json, "run.json");
  EXPECT_EQ(back.world, "lab");
  EXPECT_EQ(back.world_seed, 7u);
  EXPECT_EQ(back.view, "pano");
  EXPECT_EQ(back.view_size, "180x40");
  EXPECT_EQ(back.world_options.noise.imu_sigma, r.world_options.noise.imu_sigma);
  EXPECT_EQ(back.world_options.noise.compass_sigma, r.world_options.noise.compass_sigma);
  EXPECT_EQ(back.world_options.noise.sonar_sigma, 0.03);
  EXPECT_EQ(back.world_options.robot_radius, 0.2);
  EXPECT_EQ(back.world_options.render.supersample, 1);
  EXPECT_DOUBLE_EQ(back.start.heading, r.start.heading);
  expectSameRows(playbackOptionTable(), back.options, r.options);
  expectSameRows(extractorOptionTable(), back.options.features.extractor, r.options.features.extractor);
  expectSameRows(matchOptionTable(), back.options.features.match, r.options.features.match);
  expectSameRows(presetFields(), back.options.homing, r.options.homing);
}

TEST(PlaybackRequest, BadRequestsNameTheField) {
  PlaybackRequest r;
  r.world = "lab";
  r.view = "fisheye";
  try {
    setUpPlayback(r, nullptr);
    FAIL() << "accepted an unknown view";
  } catch (const PlaybackRequestError& e) {
    EXPECT_EQ(e.field, "view");
  }
  r.view = "strip";
  r.view_size = "big";
  EXPECT_THROW(setUpPlayback(r, nullptr), PlaybackRequestError);
  r.view_size = "";
  r.world = "";
  try {
    setUpPlayback(r, nullptr);
    FAIL() << "accepted no world and no dataset";
  } catch (const PlaybackRequestError& e) {
    EXPECT_EQ(e.field, "world");
  }
  const auto ds = std::make_shared<const Dataset>(loadDataset(test::sourceRoot() / "datasets" / "room-panorama"));
  r.home_id = "nowhere";
  try {
    setUpPlayback(r, ds);
    FAIL() << "accepted an unknown home";
  } catch (const PlaybackRequestError& e) {
    EXPECT_EQ(e.field, "home");
  }
  r.home_id = "g_4_8";
  r.start = Pose{.x = 100.0, .y = 0.0, .heading = 0.0};
  try {
    setUpPlayback(r, ds);
    FAIL() << "accepted a start outside the grid";
  } catch (const PlaybackRequestError& e) {
    EXPECT_EQ(e.field, "start");
    EXPECT_NE(std::string(e.what()).find("outside the grid"), std::string::npos);
  }
  EXPECT_THROW(playbackRequestFromJson("{\"world\": 3}", "run.json"), DatasetError);
  EXPECT_THROW(playbackRequestFromJson("[1", "run.json"), DatasetError);
  // "all": an unknown section or option, or a value of the wrong kind, names the field.
  for (const auto& [text, field] :
       std::vector<std::pair<std::string, std::string>>{{R"({"all": {"hsvv": {"g_a": 0.5}}})", "options.all.hsvv"},
                                                        {R"({"all": {"hsv": {"gain": 0.5}}})", "hsv.gain"},
                                                        {R"({"all": {"match": {"ratio": "high"}}})", "match.ratio"}}) {
    try {
      playbackRequestFromJson(text, "run.json");
      ADD_FAILURE() << "accepted " << text;
    } catch (const DatasetError& e) {
      EXPECT_EQ(e.field(), field) << e.what();
      EXPECT_EQ(e.file(), "run.json");
    }
  }
}

}  // namespace
}  // namespace hl
