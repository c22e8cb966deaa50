// The bad-input corpus of FORMATS.md for every importer, generated here: each broken
// recording must give a DatasetError naming the file and the line or field (never a crash,
// a hang or a partial load), and loading must not touch the files.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "dataset/errors.h"
#include "dataset/image_io.h"
#include "dataset/load.h"
#include "import_fixtures.h"
#include "testing.h"

namespace hl {
namespace {

namespace fs = std::filesystem;

// Loading (and, if that passes, full validation) must fail with a message containing all `parts`.
void expectError(const fs::path& dir, const std::vector<std::string>& parts, const LoadOptions& opt = {}) {
  const auto before = test::snapshotFiles(dir);
  std::string message;
  try {
    const Dataset ds = loadDataset(dir, opt);
    const ValidationReport r = validateDataset(ds);
    ASSERT_FALSE(r.ok()) << "no error reported for " << dir;
    message = r.errors.front();
  } catch (const DatasetError& e) {
    message = e.what();
  }
  for (const auto& p : parts) EXPECT_NE(message.find(p), std::string::npos) << "'" << p << "' not in: " << message;
  EXPECT_EQ(test::snapshotFiles(dir), before) << "loading changed files in " << dir;
}

std::string be32(uint32_t v) {
  return {static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8), static_cast<char>(v)};
}

void truncate(const fs::path& p) {
  const std::string b = test::readText(p);
  test::writeText(p, b.substr(0, b.size() / 2));
}

// A PNG whose header claims 100000 x 100000 pixels.
void hugePng(const fs::path& p) {
  std::string png = test::readText(p);
  png.replace(16, 8, be32(100000) + be32(100000));
  test::writeText(p, png);
}

void replaceIn(const fs::path& p, const std::string& from, const std::string& to) {
  std::string t = test::readText(p);
  const auto at = t.find(from);
  ASSERT_NE(at, std::string::npos) << from << " in " << p;
  test::writeText(p, t.replace(at, from.size(), to));
}

// ---- BoB ----------------------------------------------------------------------------

fs::path writeBob(const fs::path& dir) {
  fs::create_directories(dir);
  test::writeText(dir / "database_metadata.yaml",
                  "%YAML:1.0\n---\nmetadata:\n   type: grid\n   grid:\n      beginAtMM: [ 0., 0., 10. ]\n"
                  "      separationMM: [ 500., 500., 0. ]\n      size: [ 2, 1, 1 ]\n   camera:\n      name: t\n"
                  "      resolution: [ 72, 15 ]\n      isPanoramic: 1\n   needsUnwrapping: 0\n   isGreyscale: 0\n");
  std::string csv = "X [mm], Y [mm], Z [mm], Heading [degrees], Filename, Grid X, Grid Y, Grid Z\n";
  for (int i = 0; i < 2; ++i) {
    const std::string f = "image_" + std::to_string(i) + ".png";
    cv::Mat m(15, 72, CV_8UC3);
    cv::randu(m, 0, 255);
    writePng(dir / f, m);
    csv += std::to_string(500 * i) + ", 0, 10, 0, " + f + ", " + std::to_string(i) + ", 0, 0\n";
  }
  test::writeText(dir / "database_entries.csv", csv);
  return dir;
}

class BadBob : public ::testing::Test {
 protected:
  void SetUp() override { dir = writeBob(tmp.path() / "bob"); }
  fs::path csv() const { return dir / "database_entries.csv"; }
  fs::path yaml() const { return dir / "database_metadata.yaml"; }
  test::TempDir tmp;
  fs::path dir;
};

TEST_F(BadBob, ValidFixtureLoads) { EXPECT_TRUE(validateDataset(loadDataset(dir)).ok()); }
TEST_F(BadBob, TruncatedPng) {
  truncate(dir / "image_1.png");
  expectError(dir, {"database_entries.csv:3", "pano_image", "image_1.png", "truncated"});
}
TEST_F(BadBob, CorruptPngData) {
  std::string b = test::readText(dir / "image_0.png");
  for (size_t i = 40; i + 20 < b.size(); ++i) b[i] = static_cast<char>(b[i] ^ 0x5a);
  test::writeText(dir / "image_0.png", b);
  expectError(dir, {"image_0.png"});
}
TEST_F(BadBob, WrongImageSize) {
  writePng(dir / "image_1.png", cv::Mat(15, 70, CV_8UC3, cv::Scalar(1, 2, 3)));
  expectError(dir, {"database_entries.csv:3", "70 x 15", "72 x 15"});
}
TEST_F(BadBob, AbsurdHeader) {
  hugePng(dir / "image_0.png");
  expectError(dir, {"image_0.png", "100000 x 100000", "limit"});
}
TEST_F(BadBob, TextNanAndInfInNumbers) {
  replaceIn(csv(), "500, 0, 10", "5OO, 0, 10");
  expectError(dir, {"database_entries.csv:3", "X [mm]", "'5OO'"});
  replaceIn(csv(), "5OO, 0, 10", "inf, 0, 10");
  expectError(dir, {"database_entries.csv:3", "X [mm]"});
  replaceIn(csv(), "inf, 0, 10", "500, nan, 10");  // half a pose
  expectError(dir, {"database_entries.csv:3", "Y [mm]", "together"});
}
TEST_F(BadBob, WrongColumnCount) {
  replaceIn(csv(), "image_1.png, 1, 0, 0", "image_1.png, 1, 0");
  expectError(dir, {"database_entries.csv:3", "columns"});
}
TEST_F(BadBob, DuplicateFilesAndCells) {
  replaceIn(csv(), "image_1.png", "image_0.png");
  expectError(dir, {"database_entries.csv:3", "Filename", "duplicate", "line 2"});
  replaceIn(csv(), "image_0.png, 1", "image_1.png, 0");
  expectError(dir, {"database_entries.csv:3", "duplicate grid cell"});
}
TEST_F(BadBob, CellOutsideGridAndNegativeIndex) {
  replaceIn(csv(), "image_1.png, 1, 0", "image_1.png, 7, 0");
  expectError(dir, {"database_entries.csv:3", "Grid X", "outside"});
  replaceIn(csv(), "image_1.png, 7, 0", "image_1.png, -1, 0");
  expectError(dir, {"database_entries.csv:3", "Grid X", "negative"});
}
TEST_F(BadBob, EmptyDatabase) {
  const std::string t = test::readText(csv());
  test::writeText(csv(), t.substr(0, t.find('\n') + 1));
  expectError(dir, {"database_entries.csv", "no entries"});
  test::writeText(csv(), "");
  expectError(dir, {"database_entries.csv", "empty"});
}
TEST_F(BadBob, PathsLeadingOut) {
  replaceIn(csv(), "image_1.png", "../image_1.png");
  expectError(dir, {"database_entries.csv:3", "out of the dataset folder"});
  replaceIn(csv(), "../image_1.png", (dir / "image_1.png").string());
  expectError(dir, {"database_entries.csv:3", "absolute path"});
  fs::copy_file(dir / "image_1.png", tmp.path() / "outside.png");
  fs::create_symlink(tmp.path() / "outside.png", dir / "link.png");
  replaceIn(csv(), (dir / "image_1.png").string(), "link.png");
  expectError(dir, {"database_entries.csv:3", "outside the dataset folder"});
}
TEST_F(BadBob, MetadataErrors) {
  replaceIn(yaml(), "type: grid", "type: maze");
  expectError(dir, {"database_metadata.yaml:4", "metadata.type", "maze"});
  replaceIn(yaml(), "type: maze", "type: grid");
  replaceIn(yaml(), "resolution: [ 72, 15 ]", "resolution: [ wide, 15 ]");
  expectError(dir, {"database_metadata.yaml:", "camera.resolution[0]", "wide"});
  replaceIn(yaml(), "[ wide, 15 ]", "[ 100000, 100000 ]");
  expectError(dir, {"database_metadata.yaml:", "camera.resolution[0]", "between"});
  replaceIn(yaml(), "[ 100000, 100000 ]", "[ 72, 15 ]");
  replaceIn(yaml(), "separationMM: [ 500.", "separationMM: [ -500.");
  expectError(dir, {"database_metadata.yaml:", "separationMM", "negative"});
  test::writeText(yaml(), "%YAML:1.0\nmetadata: [unclosed\n");
  expectError(dir, {"database_metadata.yaml", "YAML syntax error"});
  test::writeText(yaml(),
                  "%YAML:1.0\n---\nmetadata:\n   type: route\n   camera:\n      resolution: [ 72, 15 ]\n"
                  "   needsUnwrapping: 1\n");
  expectError(dir, {"database_metadata.yaml", "needsUnwrapping"});
}

// ---- Bielefeld ----------------------------------------------------------------------

class BadBielefeld : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = tmp.path() / "grid";
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 3; ++i) {
        cv::Mat m(6, 24, CV_8UC1);
        cv::randu(m, 0, 255);
        test::writePgm(dir / (std::to_string(i) + "_" + std::to_string(j) + ".pgm"), m);
      }
    test::writeText(dir / "grid.yaml", "spacing_m: 0.3\n");
  }
  test::TempDir tmp;
  fs::path dir;
};

TEST_F(BadBielefeld, ValidFixtureLoads) { EXPECT_TRUE(validateDataset(loadDataset(dir)).ok()); }
TEST_F(BadBielefeld, TruncatedPgm) {
  truncate(dir / "2_1.pgm");
  expectError(dir, {"2_1.pgm", "truncated"});
  truncate(dir / "0_0.pgm");  // the one whose header gives the size
  expectError(dir, {"0_0.pgm", "truncated"});
}
TEST_F(BadBielefeld, SizesDisagree) {
  test::writePgm(dir / "1_1.pgm", cv::Mat(6, 20, CV_8UC1, cv::Scalar(3)));
  expectError(dir, {"1_1.pgm", "20 x 6", "24 x 6"});
}
TEST_F(BadBielefeld, AbsurdHeader) {
  test::writeText(dir / "1_0.pgm", "P5\n100000 100000\n255\n" + std::string(100, 'x'));
  expectError(dir, {"1_0.pgm", "100000 x 100000", "limit"});
}
TEST_F(BadBielefeld, SpacingFileErrors) {
  test::writeText(dir / "grid.yaml", "spacing_m: -0.3\n");
  expectError(dir, {"grid.yaml:1", "spacing_m", "positive"});
  test::writeText(dir / "grid.yaml", "spacing_m: nan\n");
  expectError(dir, {"grid.yaml:1", "spacing_m", "finite"});
  test::writeText(dir / "grid.yaml", "spacing_m: thirty\n");
  expectError(dir, {"grid.yaml:1", "spacing_m", "'thirty'"});
  test::writeText(dir / "grid.yaml", "spacing_m: [0.3]\n");
  expectError(dir, {"grid.yaml:1", "spacing_m", "2 numbers"});
}
TEST_F(BadBielefeld, LinkOutAndEmptyFolder) {
  test::writePgm(tmp.path() / "outside.pgm", cv::Mat(6, 24, CV_8UC1, cv::Scalar(3)));
  fs::create_symlink(tmp.path() / "outside.pgm", dir / "5_0.pgm");
  expectError(dir, {"5_0.pgm", "outside the dataset folder"});
  const fs::path empty = tmp.path() / "empty";
  fs::create_directories(empty);
  LoadOptions o;
  o.format = "bielefeld";
  expectError(empty, {"no <i>_<j>.pgm"}, o);
  o.format = "auto";
  expectError(empty, {"no supported dataset"}, o);
}

// ---- pan stack ----------------------------------------------------------------------

class BadPanStack : public ::testing::Test {
 protected:
  void SetUp() override {
    test::PanStackLayout l;
    l.nx = 2;
    l.ny = 1;
    l.w = 16;
    l.h = 12;
    dir = test::writePanStack(tmp.path() / "stack", l);
  }
  fs::path side() const { return dir / "panstack.yaml"; }
  test::TempDir tmp;
  fs::path dir;
};

TEST_F(BadPanStack, ValidFixtureLoads) { EXPECT_TRUE(validateDataset(loadDataset(dir)).ok()); }
TEST_F(BadPanStack, PatternsLeadingOut) {
  replaceIn(side(), "image: img_", "image: ../img_");
  expectError(dir, {"panstack.yaml:1", "image", "plain file name"});
  replaceIn(side(), "image: ../img_", "image: /tmp/img_");
  expectError(dir, {"panstack.yaml:1", "image", "plain file name"});
  replaceIn(side(), "image: /tmp/img_", "image: img_{z}_");
  expectError(dir, {"panstack.yaml:1", "image", "{z}", "unknown"});
}
TEST_F(BadPanStack, DepthOfWrongTypeAndSize) {
  writePng(dir / "depth_1_0_0.png", cv::Mat(12, 16, CV_8UC1, cv::Scalar(9)));
  expectError(dir, {"depth_1_0_0.png", "16-bit"});
  writePng(dir / "depth_1_0_0.png", cv::Mat(11, 16, CV_16UC1, cv::Scalar(9)));
  expectError(dir, {"depth_1_0_0.png", "16 x 11", "16 x 12"});
}
TEST_F(BadPanStack, TruncatedAndMissingFiles) {
  truncate(dir / "img_0_0_60.png");
  expectError(dir, {"img_0_0_60.png", "truncated"});
  fs::copy_file(dir / "img_1_0_60.png", dir / "img_0_0_60.png", fs::copy_options::overwrite_existing);
  fs::remove(dir / "depth_1_0_-60.png");
  expectError(dir, {"depth_1_0_-60.png", "does not exist"});
}
TEST_F(BadPanStack, SideFileNumbers) {
  replaceIn(side(), "scale_m: 0.001", "scale_m: -0.001");
  expectError(dir, {"panstack.yaml:", "depth_encoding.scale_m", "positive"});
  replaceIn(side(), "scale_m: -0.001", "scale_m: .nan");
  expectError(dir, {"panstack.yaml:", "depth_encoding.scale_m"});
  replaceIn(side(), "scale_m: .nan", "scale_m: 0.001");
  replaceIn(side(), "pans_deg: [60, 0, -60]", "pans_deg: [60, 60, -60]");
  expectError(dir, {"panstack.yaml:", "pans_deg", "distinct"});
  replaceIn(side(), "pans_deg: [60, 60, -60]", "pans_deg: [60, 0, -60, 30]");
  expectError(dir, {"img_0_0_30.png", "no image at pan 30"});
  replaceIn(side(), "pans_deg: [60, 0, -60, 30]", "pans_deg: [60, 0]");
  expectError(dir, {"img_", "not one of pans_deg"});
}

TEST_F(BadPanStack, AbsurdHeaderLinkOutAndNoMatch) {
  hugePng(dir / "img_1_0_0.png");
  expectError(dir, {"img_1_0_0.png", "100000 x 100000", "limit"});
  fs::rename(dir / "img_1_0_0.png", tmp.path() / "img_1_0_0.png");
  fs::create_symlink(tmp.path() / "img_1_0_0.png", dir / "img_1_0_0.png");
  expectError(dir, {"img_1_0_0.png", "outside the dataset folder"});
  replaceIn(side(), "image: img_", "image: picture_");
  expectError(dir, {"panstack.yaml", "no file matches"});
  replaceIn(side(), "mount: {position_m: [0, 0, 0.4]}", "mount: 5");
  replaceIn(side(), "image: picture_", "image: img_");
  expectError(dir, {"panstack.yaml:", "mount", "mapping"});
}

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
  fs::remove(dir / "camera.yaml");
  fs::rename(dir / "depth" / "3.pgm", tmp.path() / "3.pgm");
  fs::create_symlink(tmp.path() / "3.pgm", dir / "depth" / "3.pgm");
  expectError(dir, {"pose.txt:3", "rgbd_depth", "outside the dataset folder"});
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
