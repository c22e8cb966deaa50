// The bad-input corpus of docs/formats.md for RGB-D with poses, TUM, EuRoC, stereo, omni, load options.
// The rules are import_bad_input_test.cpp's: a DatasetError naming file and line or field, files untouched.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "dataset/image_io.h"
#include "dataset/load.h"
#include "import_bad_input_util.h"
#include "import_fixtures.h"
#include "testing.h"
#include "util/errors.h"

namespace hl {
namespace {

namespace fs = std::filesystem;

using test::expectError;
using test::hugePng;
using test::replaceIn;
using test::truncate;

// ---- RGB-D with poses ---------------------------------------------------------------

class BadRgbd : public ::testing::Test {
 protected:
  void SetUp() override { dir = test::writeRgbdPoses(tmp.path() / "frames", 3); }
  fs::path pose() const { return dir / "pose.txt"; }
  test::TempDir tmp;
  fs::path dir;
};

TEST_F(BadRgbd, ValidFixtureLoads) { EXPECT_TRUE(validateDataset(loadDataset(dir)).ok()); }
TEST_F(BadRgbd, PoseFileErrors) {
  replaceIn(pose(), "0.200000 0 0", "0.2OOOOO 0 0");
  expectError(dir, {"pose.txt:2", "tx", "'0.2OOOOO'"});
  replaceIn(pose(), "0.2OOOOO 0 0", "nan 0 0");
  expectError(dir, {"pose.txt:2", "tx"});
  replaceIn(pose(), "nan 0 0", "0.2 0");
  expectError(dir, {"pose.txt:2", "expected 7 fields, found 6"});
  test::writeText(pose(), "0.1 0 0 0 0 0 1\n0.2 0 0 0 0 0 2\n");
  expectError(dir, {"pose.txt:2", "qw", "unit quaternion"});
  test::writeText(pose(), "# nothing\n");
  expectError(dir, {"pose.txt", "no poses"});
}
TEST_F(BadRgbd, DepthErrors) {
  truncate(dir / "depth" / "2.pgm");
  expectError(dir, {"pose.txt:2", "rgbd_depth", "truncated"});
  test::writePgm(dir / "depth" / "2.pgm", cv::Mat(12, 16, CV_8UC1, cv::Scalar(4)));
  expectError(dir, {"pose.txt:2", "rgbd_depth", "16-bit"});
  test::writePgm(dir / "depth" / "2.pgm", cv::Mat(11, 16, CV_16UC1, cv::Scalar(4)));
  expectError(dir, {"pose.txt:2", "rgbd_depth", "16 x 11"});
  test::writeText(dir / "depth" / "2.pgm", "P5\n100000 100000\n65535\n");
  expectError(dir, {"2.pgm", "100000 x 100000", "limit"});
}
TEST_F(BadRgbd, ColourSizeSideFileAndLinks) {
  writePng(dir / "color" / "3.png", cv::Mat(12, 15, CV_8UC3, cv::Scalar(4)));
  expectError(dir, {"pose.txt:3", "rgbd_image", "15 x 12", "16 x 12"});
  writePng(dir / "color" / "3.png", cv::Mat(12, 16, CV_8UC3, cv::Scalar(4)));
  test::writeText(dir / "camera.yaml", "depth_scale_m: -1\n");
  expectError(dir, {"camera.yaml:1", "depth_scale_m", "positive"});
  test::writeText(dir / "camera.yaml", "intrinsics: {fx: 0, fy: 1, cx: 1, cy: 1}\n");
  expectError(dir, {"camera.yaml:1", "intrinsics.fx", "positive"});
  // Typos and repeated keys in side files are errors too.
  test::writeText(dir / "camera.yaml", "depth_scale: 0.001\n");
  expectError(dir, {"camera.yaml:1", "unknown key 'depth_scale' (did you mean 'depth_scale_m'?)"});
  test::writeText(dir / "camera.yaml", "intrinsics: {fx: 500, fy: 500, cx: 1, cy: 1, cz: 3}\n");
  expectError(dir, {"camera.yaml:1", "intrinsics.cz", "unknown key"});
  test::writeText(dir / "camera.yaml", "depth_scale_m: 0.001\ndepth_scale_m: 0.0002\n");
  expectError(dir, {"camera.yaml:2", "depth_scale_m", "appears twice"});
  test::writeText(dir / "camera.yaml", "intrinsics: {fx: 14, fy: 14, cx: 7.5, cy: 5.5}\ndepth_scale_m: 0.001\n");
  fs::rename(dir / "depth" / "3.pgm", tmp.path() / "3.pgm");
  fs::create_symlink(tmp.path() / "3.pgm", dir / "depth" / "3.pgm");
  expectError(dir, {"pose.txt:3", "rgbd_depth", "outside the dataset folder"});
}

// No calibration is borrowed from another recording: without camera.yaml the intrinsics and
// the depth scale must come from the options.
TEST_F(BadRgbd, CalibrationIsRequired) {
  fs::remove(dir / "camera.yaml");
  expectError(dir, {"camera.yaml", "intrinsics", "unknown", "--intrinsics"});
  LoadOptions o;
  o.intrinsics = LoadIntrinsics{14, 14, 7.5, 5.5};
  try {
    (void)loadDataset(dir, o);
    ADD_FAILURE() << "loaded without a depth scale";
  } catch (const DatasetError& e) {
    EXPECT_NE(std::string(e.what()).find("depth_scale_m: the depth scale is unknown"), std::string::npos) << e.what();
  }
  o.depth_scale_m = 0.001;
  EXPECT_TRUE(validateDataset(loadDataset(dir, o)).ok());
}

// A frame without its pose line, or a pose without its frame, names both.
TEST_F(BadRgbd, EveryFrameHasItsPose) {
  const std::string poses = test::readText(pose());
  test::writeText(pose(), poses.substr(0, poses.rfind('\n', poses.size() - 2) + 1));  // the last line dropped
  expectError(dir, {"color/3.png", "frame 3 has no pose", "pose.txt has 2 poses"});
  test::writeText(pose(), poses);
  fs::remove(dir / "color" / "2.png");
  expectError(dir, {"pose.txt:2", "pose line 2 has no frame", "color/2.png"});
}

// ---- TUM ----------------------------------------------------------------------------

class BadTum : public ::testing::Test {
 protected:
  void SetUp() override { dir = test::writeTum(tmp.path() / "tum", 3); }
  test::TempDir tmp;
  fs::path dir;
};

TEST_F(BadTum, ValidFixtureLoads) { EXPECT_TRUE(validateDataset(loadDataset(dir)).ok()); }
TEST_F(BadTum, Lists) {
  replaceIn(dir / "rgb.txt", "100.100000 rgb", "100.000000 rgb");
  expectError(dir, {"rgb.txt:5", "timestamp", "duplicate", "line 4"});
  replaceIn(dir / "rgb.txt", "100.000000 rgb/100.100000", "l00.1 rgb/100.100000");
  expectError(dir, {"rgb.txt:5", "timestamp", "'l00.1'"});
  replaceIn(dir / "rgb.txt", "l00.1 rgb/100.100000.png", "100.1 rgb/100.100000.png extra");
  expectError(dir, {"rgb.txt:5", "expected 2 fields"});
  replaceIn(dir / "rgb.txt", "100.1 rgb/100.100000.png extra", "100.1 ../rgb/100.100000.png");
  expectError(dir, {"rgb.txt:5", "out of the dataset folder"});
  replaceIn(dir / "rgb.txt", "100.1 ../rgb/100.100000.png", "100.1 /etc/passwd");
  expectError(dir, {"rgb.txt:5", "absolute path"});
  test::writeText(dir / "rgb.txt", "# empty\n");
  expectError(dir, {"rgb.txt", "no frames"});
}
TEST_F(BadTum, GroundTruthAndAccelerometer) {
  replaceIn(dir / "groundtruth.txt", "1.5 0.5", "1.5 nan");
  expectError(dir, {"groundtruth.txt:3", "qx"});
  replaceIn(dir / "groundtruth.txt", "1.5 nan", "1.5 0.5");
  replaceIn(dir / "accelerometer.txt", "-9.", "-0.0000");
  std::string a = test::readText(dir / "accelerometer.txt");
  test::writeText(dir / "accelerometer.txt", "# zero\n100.0 0 0 0\n");
  expectError(dir, {"accelerometer.txt:2", "cannot give a tilt"});
  test::writeText(dir / "accelerometer.txt", "100.0 0 -9.8 0\n100.0 0 -9.8 0\n");
  expectError(dir, {"accelerometer.txt:2", "duplicate timestamp"});
  LoadOptions o;
  o.imu_axes = "x,y,-z";
  test::writeText(dir / "accelerometer.txt", "100.0 0 -9.8 0\n");
  expectError(dir, {"--imu-axes", "right-handed"}, o);
}
TEST_F(BadTum, AbsurdHeaderAndLinkOut) {
  const std::string png = test::readText(dir / "rgb" / "100.100000.png");
  hugePng(dir / "rgb" / "100.100000.png");
  expectError(dir, {"rgb.txt:5", "rgbd_image", "100000 x 100000", "limit"});
  test::writeText(dir / "rgb" / "100.100000.png", png);
  fs::rename(dir / "depth" / "100.205000.png", tmp.path() / "d.png");
  fs::create_symlink(tmp.path() / "d.png", dir / "depth" / "100.205000.png");
  expectError(dir, {"rgbd_depth", "outside the dataset folder"});
}
TEST_F(BadTum, DepthOfWrongType) {
  writePng(dir / "depth" / "100.105000.png", cv::Mat(12, 16, CV_8UC3, cv::Scalar(4)));
  expectError(dir, {"rgb.txt:5", "rgbd_depth", "16-bit"});
}

// ---- EuRoC --------------------------------------------------------------------------

class BadEuroc : public ::testing::Test {
 protected:
  void SetUp() override { dir = test::writeEuroc(tmp.path() / "mav0", 3); }
  fs::path imu() const { return dir / "imu0" / "data.csv"; }
  fs::path cam() const { return dir / "cam0" / "data.csv"; }
  test::TempDir tmp;
  fs::path dir;
};

TEST_F(BadEuroc, ValidFixtureLoads) { EXPECT_TRUE(validateDataset(loadDataset(dir)).ok()); }
TEST_F(BadEuroc, ImuErrors) {
  replaceIn(imu(), ",0.01,-0.02,", ",O.01,-0.02,");
  expectError(dir, {"data.csv:2", "w", "'O.01'"});
  replaceIn(imu(), ",O.01,-0.02,", ",0.01,");
  expectError(dir, {"imu0/data.csv:2", "expected 7 fields, found 6"});
  replaceIn(imu(), ",0.01,", ",0.01,-0.02,");
  replaceIn(imu(), "1403636579748555392", "-5");
  expectError(dir, {"imu0/data.csv:2", "timestamp [ns]"});
}
TEST_F(BadEuroc, CameraListErrors) {
  std::string c = test::readText(cam());
  test::writeText(cam(), c + c.substr(c.find('\n') + 1, c.find('\n', c.find('\n') + 1) - c.find('\n')));
  expectError(dir, {"cam0/data.csv:5", "duplicate timestamp", "line 2"});
  test::writeText(cam(), "#timestamp [ns],filename\n");
  expectError(dir, {"cam0/data.csv", "no images"});
  test::writeText(cam(), "#timestamp [ns],filename\n1,../../x.png\n");
  expectError(dir, {"cam0/data.csv:2", "out of the dataset folder"});
  fs::remove(dir / "cam0" / "sensor.yaml");
  expectError(dir, {"sensor.yaml", "intrinsics"});
}

// ---- stereo pairs -------------------------------------------------------------------

class BadStereo : public ::testing::Test {
 protected:
  void SetUp() override { dir = test::writeStereoPair(tmp.path() / "pair", 64, 48, 0.1, nullptr, nullptr); }
  test::TempDir tmp;
  fs::path dir;
};

TEST_F(BadStereo, ValidFixtureLoads) { EXPECT_TRUE(validateDataset(loadDataset(dir)).ok()); }
TEST_F(BadStereo, Errors) {
  writePng(dir / "right.png", cv::Mat(48, 60, CV_8UC1, cv::Scalar(4)));
  expectError(dir, {"right.png", "60 x 48", "64 x 48"});
  const std::string left = test::readText(dir / "left.png");
  truncate(dir / "left.png");
  expectError(dir, {"left.png", "truncated"});
  test::writeText(dir / "left.png", left);
  hugePng(dir / "right.png");
  expectError(dir, {"right.png", "limit"});
  replaceIn(dir / "stereo.yaml", "baseline_m: 0.1", "baseline_m: -0.1");
  expectError(dir, {"stereo.yaml:5", "baseline_m", "positive"});
  fs::remove(dir / "stereo.yaml");
  expectError(dir, {"stereo.yaml", "calibration unknown"});
  // Folders of pairs: a left image without its right partner, and an empty left folder.
  fs::create_directories(dir / "left");
  fs::create_directories(dir / "right");
  LoadOptions o;
  o.intrinsics = LoadIntrinsics{50, 50, 32, 24};
  o.baseline_m = 0.1;
  expectError(dir, {"left", "no images"}, o);
  fs::copy_file(dir / "right.png", dir / "left" / "a.png");
  expectError(dir, {"right/a.png", "no partner"}, o);
}

// ---- raw catadioptric ---------------------------------------------------------------

class BadOmni : public ::testing::Test {
 protected:
  void SetUp() override { dir = test::writeOmniFolder(tmp.path() / "omni", 96, {Pose{}}, 96, 16); }
  fs::path side() const { return dir / "omni.yaml"; }
  test::TempDir tmp;
  fs::path dir;
};

TEST_F(BadOmni, ValidFixtureLoads) { EXPECT_TRUE(validateDataset(loadDataset(dir)).ok()); }
TEST_F(BadOmni, Errors) {
  replaceIn(side(), "r_inner_px: ", "r_inner_px: 1000 #");
  expectError(dir, {"omni.yaml:", "r_inner_px"});
  test::writeText(side(),
                  "centre_px: [47.5, 47.5]\nr_inner_px: 9\nr_outer_px: 46\nelevation_deg: [0, 0, 0.1, -0.003]\n");
  expectError(dir, {"omni.yaml:4", "elevation_deg", "monotonic"});
  test::writeText(side(), "centre_px: [47.5, nan]\nr_inner_px: 9\nr_outer_px: 46\nelevation_deg: [-40, 1]\n");
  expectError(dir, {"omni.yaml:1", "centre_px[1]"});
  test::writeText(side(), "centre_px: [47.5, 47.5]\nr_inner_px: 9\nr_outer_px: 46\nelevation_deg: [-40, 1]\n");
  const std::string raw = test::readText(dir / "raw_0.png");
  truncate(dir / "raw_0.png");
  expectError(dir, {"raw_0.png", "truncated"});
  hugePng(dir / "raw_0.png");
  expectError(dir, {"raw_0.png", "100000 x 100000", "limit"});
  test::writeText(dir / "raw_0.png", raw);
  test::writeText(dir / "raw_0.pgm", "P5\n96 96\n255\n" + std::string(96 * 96, 'x'));
  expectError(dir, {"raw_0.p", "share the name stem 'raw_0'"});
  fs::remove(dir / "raw_0.pgm");
  fs::remove(dir / "raw_0.png");
  expectError(dir, {"no raw images"});
}

// ---- options ------------------------------------------------------------------------

TEST(BadOptions, AreRefusedNamingTheOption) {
  test::TempDir tmp;
  LoadOptions o;
  o.max_time_gap_s = -1;
  expectError(tmp.path(), {"options", "--max-gap"}, o);
  o = {};
  o.intrinsics = LoadIntrinsics{0, 1, 0, 0};
  expectError(tmp.path(), {"--intrinsics"}, o);
  o = {};
  o.format = "vhs";
  expectError(tmp.path(), {"--format", "vhs"}, o);
}

}  // namespace
}  // namespace hl
