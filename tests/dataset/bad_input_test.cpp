// Every bad-input case of docs/formats.md that applies to the native format: each must give a
// DatasetError naming the file and the line or field, never a crash or a partial load.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "dataset/load.h"
#include "dataset_fixtures.h"
#include "testing.h"
#include "util/errors.h"

namespace hl {
namespace {

namespace fs = std::filesystem;

class BadInput : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::writeSmallDataset(tmp_.path()); }

  std::string csv() const { return test::readText(dir_ / "snapshots.csv"); }
  std::string yaml() const { return test::readText(dir_ / "dataset.yaml"); }
  void setCsv(const std::string& t) const { test::writeText(dir_ / "snapshots.csv", t); }
  void setYaml(const std::string& t) const { test::writeText(dir_ / "dataset.yaml", t); }
  // Replaces the first occurrence of `from` in snapshots.csv.
  void editCsv(const std::string& from, const std::string& to) const {
    std::string t = csv();
    const auto at = t.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    setCsv(t.replace(at, from.size(), to));
  }
  void editYaml(const std::string& from, const std::string& to) const {
    std::string t = yaml();
    const auto at = t.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    setYaml(t.replace(at, from.size(), to));
  }

  // Loading (and, if that passes, full validation) must fail with a message containing all `parts`.
  void expectError(const std::vector<std::string>& parts) const {
    std::string message;
    try {
      const Dataset ds = loadDataset(dir_);
      const ValidationReport r = validateDataset(ds);
      ASSERT_FALSE(r.ok()) << "no error reported";
      message = r.errors.front();
    } catch (const DatasetError& e) {
      message = e.what();
    }
    for (const auto& p : parts) EXPECT_NE(message.find(p), std::string::npos) << "'" << p << "' not in: " << message;
  }

  test::TempDir tmp_;
  fs::path dir_;
};

TEST_F(BadInput, MissingTables) {
  fs::remove(dir_ / "snapshots.csv");
  expectError({"snapshots.csv", "does not exist"});
  fs::remove(dir_ / "dataset.yaml");
  EXPECT_THROW(loadDataset(dir_), DatasetError);  // not recognised as a dataset at all
  EXPECT_THROW(loadDataset(dir_, "native"), DatasetError);
  EXPECT_THROW(loadDataset(tmp_.path() / "nowhere"), DatasetError);
}

TEST_F(BadInput, MissingImageNamesRowAndField) {
  fs::remove(dir_ / "s1_strip.png");
  expectError({"snapshots.csv:3", "strip_image", "does not exist"});
}

TEST_F(BadInput, TruncatedPng) {
  const auto p = dir_ / "s1_pano.png";
  const std::string bytes = test::readText(p);
  test::writeText(p, bytes.substr(0, bytes.size() / 2));
  expectError({"s1_pano.png", "truncated"});
}

TEST_F(BadInput, CorruptPngData) {
  const auto p = dir_ / "s1_cam.png";
  std::string bytes = test::readText(p);
  for (size_t i = 40; i < bytes.size() - 20; ++i) bytes[i] = static_cast<char>(bytes[i] ^ 0x5a);
  test::writeText(p, bytes);
  expectError({"s1_cam.png"});
}

TEST_F(BadInput, ImageSizeDisagreesWithMetadata) {
  cv::imwrite((dir_ / "s1_mono.png").string(), cv::Mat(7, 8, CV_8UC3, cv::Scalar(1, 2, 3)));
  expectError({"snapshots.csv:3", "mono_image", "8 x 7", "8 x 6"});
}

TEST_F(BadInput, DepthSizeDisagreesWithImage) {
  cv::imwrite((dir_ / "s1_cam_depth.png").string(), cv::Mat(9, 20, CV_16UC1, cv::Scalar(1000)));
  expectError({"snapshots.csv:3", "cam_depth", "20 x 9"});
}

TEST_F(BadInput, DepthOfWrongType) {
  cv::imwrite((dir_ / "s1_cam_depth.png").string(), cv::Mat(10, 20, CV_8UC1, cv::Scalar(10)));
  expectError({"cam_depth", "16-bit"});
}

TEST_F(BadInput, TextInNumbers) {
  editCsv("s1,current,0.5,", "s1,current,half,");
  expectError({"snapshots.csv:3", "gt_x_m", "'half'"});
}

TEST_F(BadInput, NanAndInfinityInNumbers) {
  editCsv("s1,current,0.5,", "s1,current,nan,");
  expectError({"snapshots.csv:3", "gt_x_m"});
  editCsv("s1,current,nan,", "s1,current,inf,");
  expectError({"snapshots.csv:3", "gt_x_m"});
}

TEST_F(BadInput, NegativeSonarRange) {
  editCsv(",0.5,0.6,", ",-0.5,0.6,");
  expectError({"snapshots.csv:2", "sonar", "negative"});
}

TEST_F(BadInput, WrongColumnCount) {
  std::string t = csv();
  t.insert(t.find('\n', t.find('\n') + 1), ",extra");
  setCsv(t);
  expectError({"snapshots.csv:2", "columns"});
}

TEST_F(BadInput, DuplicateIds) {
  editCsv("s1,current", "home,current");
  expectError({"snapshots.csv:3", "duplicate id 'home'", "line 2"});
}

TEST_F(BadInput, EmptyDataset) {
  const std::string t = csv();
  setCsv(t.substr(0, t.find('\n') + 1));
  expectError({"snapshots.csv", "no snapshots"});
  setCsv("");
  expectError({"snapshots.csv", "empty"});
}

TEST_F(BadInput, PathsLeadingOutOfTheFolder) {
  editCsv("s1_strip.png", "../s1_strip.png");
  expectError({"snapshots.csv:3", "strip_image", "out of the dataset folder"});
  editCsv("../s1_strip.png", (dir_ / "s1_strip.png").string());
  expectError({"snapshots.csv:3", "strip_image", "absolute path"});
  // A symbolic link whose target lies outside the dataset folder.
  fs::copy_file(dir_ / "s1_strip.png", tmp_.path() / "outside.png");
  fs::create_symlink(tmp_.path() / "outside.png", dir_ / "link.png");
  editCsv((dir_ / "s1_strip.png").string(), "link.png");
  expectError({"snapshots.csv:3", "strip_image", "outside the dataset folder"});
}

TEST_F(BadInput, LinksInsideTheFolderAreFine) {
  fs::create_symlink("s1_strip.png", dir_ / "alias.png");
  editCsv("s1_strip.png", "alias.png");
  EXPECT_NO_THROW(loadDataset(dir_));
}

TEST_F(BadInput, AbsurdImageDimensionsAreRefusedBeforeDecoding) {
  // A PNG whose header claims 100000 x 100000 pixels (the data would never fit).
  std::string png = test::readText(dir_ / "s1_mono.png");
  auto be32 = [](uint32_t v) {
    return std::string{static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8),
                       static_cast<char>(v)};
  };
  png.replace(16, 8, be32(100000) + be32(100000));
  test::writeText(dir_ / "s1_mono.png", png);
  expectError({"s1_mono.png", "100000 x 100000", "limit"});
}

TEST_F(BadInput, UnknownColumnIsATypoNotSilence) {
  editCsv("compass_deg", "compas_deg");
  expectError({"snapshots.csv:1", "compas_deg", "unknown column"});
}

// A UTF-8 byte-order mark (as spreadsheets save CSV) is not an unknown first column.
TEST_F(BadInput, ByteOrderMarkIsNotAColumnName) {
  setCsv("\xEF\xBB\xBF" + csv());
  const Dataset ds = loadDataset(dir_);
  EXPECT_TRUE(validateDataset(ds).ok());
  setYaml("\xEF\xBB\xBF" + yaml());
  EXPECT_TRUE(validateDataset(loadDataset(dir_)).ok());
}

// A long field is quoted in part: the error stays short (a 10 MB line came back whole).
TEST_F(BadInput, HugeFieldsAreQuotedShort) {
  const std::string t = csv();
  const size_t row = t.find('\n') + 1, comma = t.find(',', t.find(',', row) + 1);  // after id and set
  setCsv(t.substr(0, comma + 1) + std::string(60000, 'x') + t.substr(t.find(',', comma + 1)));
  try {
    (void)loadDataset(dir_);
    FAIL() << "a 60 kB non-number was accepted";
  } catch (const DatasetError& e) {
    const std::string m = e.what();
    EXPECT_LT(m.size(), 1500u);
    EXPECT_NE(m.find("snapshots.csv:2"), std::string::npos) << m.substr(0, 200);
    EXPECT_NE(m.find("more bytes not shown"), std::string::npos) << m.substr(0, 200);
  }
}

// Work per line is bounded: a line above 64 KiB is refused before any parser sees it (a 1 MB
// line kept the GUI busy for 10 to 15 s), in every text file an importer reads.
TEST_F(BadInput, OverlongLinesAreRefused) {
  const std::string t = csv();
  setCsv(t + std::string(70000, 'x') + "\n");
  expectError({"snapshots.csv:5", "line is 70000 bytes long", "65536"});
  setCsv(t);
  setYaml(yaml() + "# " + std::string(100000, '-') + "\n");
  expectError({"dataset.yaml:", "line is 100002 bytes long"});
}

// Cross-row consistency (dataset/consistency.h): two snapshots of a set in one cell is an
// error; a pose far from its cell and sonar beyond the sensor's range load with a warning.
TEST_F(BadInput, TwoSnapshotsOfASetInOneCell) {
  EXPECT_TRUE(loadDataset(dir_).warnings.empty());  // the fixture is consistent
  editCsv("s1,current,", "s1,home,");               // home is in (0, 1), s1 in (1, 1)
  editCsv(",1,1,", ",0,1,");
  expectError({"snapshots.csv:3", "cell", "'home' (line 2) and 's1' (line 3) of set 'home'", "grid cell (0, 1)"});
  editCsv("s1,home,", "s1,current,");  // the same cell in another set is a home taken on the grid
  EXPECT_NO_THROW(loadDataset(dir_));
}

TEST_F(BadInput, PoseFarFromItsCellWarns) {
  editCsv("s1,current,0.5,-0.25,", "s1,current,1.5,-0.25,");  // cell (1, 1) is at (0.5, -0.25)
  const Dataset ds = loadDataset(dir_);
  ASSERT_EQ(ds.warnings.size(), 1u);
  for (const char* part :
       {"snapshots.csv", "1 snapshot(s)", "half a grid spacing", "'s1' (line 3)", "(0.5, -0.25) m", "(1.5, -0.25) m"})
    EXPECT_NE(ds.warnings[0].find(part), std::string::npos) << part << " not in: " << ds.warnings[0];
}

TEST_F(BadInput, SonarBeyondItsRangeWarns) {
  editCsv(",0.5,0.6,0.7,", ",0.5,5.4,0.7,");  // 1.08 x the 5 m maximum: rounding, no warning
  EXPECT_TRUE(loadDataset(dir_).warnings.empty());
  editCsv(",0.5,5.4,0.7,", ",0.5,600,0.7,");
  Dataset ds = loadDataset(dir_);
  ASSERT_EQ(ds.warnings.size(), 1u);
  EXPECT_NE(ds.warnings[0].find("1 sonar reading(s) in 1 snapshot(s) exceed the stated maximum range of 5 m"),
            std::string::npos)
      << ds.warnings[0];
  EXPECT_NE(ds.warnings[0].find("largest 600 m, 'home' (line 2)"), std::string::npos) << ds.warnings[0];
  EXPECT_NE(ds.warnings[0].find("millimetres"), std::string::npos) << ds.warnings[0];
  EXPECT_TRUE(validateDataset(ds).ok());  // a warning, not an error: the images are fine
}

TEST_F(BadInput, PartialGroundTruthAndImu) {
  editCsv("s1,current,0.5,-0.25,", "s1,current,0.5,,");
  expectError({"snapshots.csv:3", "gt_y_m"});
}

TEST_F(BadInput, GridCellOutsideTheLayout) {
  editCsv(",1,1,", ",5,1,");
  expectError({"snapshots.csv:3", "grid_i", "outside"});
}

TEST_F(BadInput, YamlSyntaxError) {
  setYaml("format: hominglab-dataset\nformat_version: 1\nname: [unclosed\n");
  expectError({"dataset.yaml", "YAML syntax error"});
}

TEST_F(BadInput, YamlFieldErrorsNameLineAndField) {
  editYaml("scale_m: 0.001", "scale_m: lots");
  expectError({"dataset.yaml:", "views[0].depth.scale_m", "'lots'"});
  editYaml("scale_m: lots", "scale_m: -1");
  expectError({"dataset.yaml:", "scale_m", "positive"});
}

TEST_F(BadInput, NewerFormatVersionAndUnknownKind) {
  editYaml("format_version: 1", "format_version: 7");
  expectError({"dataset.yaml:", "format_version", "newer"});
  editYaml("format_version: 7", "format_version: 1");
  editYaml("kind: mono", "kind: fisheye");
  expectError({"dataset.yaml:", "kind", "fisheye"});
}

TEST_F(BadInput, DuplicateViewNames) {
  editYaml("name: mono", "name: cam");
  expectError({"dataset.yaml:", "appears twice"});
}

TEST_F(BadInput, AbsurdSizesInMetadata) {
  const std::string original = yaml();
  editYaml("width: 8, height: 6", "width: 100000, height: 100000");
  expectError({"dataset.yaml:", "width", "between"});
  // Memory follows the snapshots (cli_memory_follows_snapshots), but 100000 x 100000 cells for a
  // handful of snapshots is a typo: refused at load (field died of std::bad_alloc naming nothing).
  setYaml(original);
  const std::string y = yaml();
  const auto at = y.find("size: [");
  ASSERT_NE(at, std::string::npos) << y;
  setYaml(y.substr(0, at) + "size: [100000, 100000]" + y.substr(y.find(']', at) + 1));
  expectError({"dataset.yaml:", "layout.size", "100000 x 100000 cells is above the limit"});
}

// A typo must not load the dataset without what it meant (a grid, a depth scale), and a key
// given twice is not "the first one wins".
TEST_F(BadInput, UnknownYamlKeysAreTyposNotSilence) {
  const std::string original = yaml();
  ASSERT_NE(original.find("\nlayout:"), std::string::npos);
  editYaml("\nlayout:", "\nlayuot:");
  expectError({"dataset.yaml:", "layuot", "unknown key 'layuot' (did you mean 'layout'?)"});
  setYaml(original);
  editYaml("scale_m:", "scale:");
  expectError({"dataset.yaml:", "views[", "depth.scale", "unknown key 'scale' (did you mean 'scale_m'?)"});
  setYaml(original);
  editYaml("position_m:", "positon_m:");
  expectError({"mount.positon_m", "did you mean 'position_m'?"});
}

TEST_F(BadInput, DuplicateYamlKeys) {
  const std::string original = yaml();
  setYaml(original + "format_version: 1\n");
  expectError({"dataset.yaml:", "format_version", "appears twice"});
  setYaml(original);
  editYaml("scale_m:", "scale_m: 0.5, scale_m:");  // a flow mapping in the written file
  expectError({"depth.scale_m", "appears twice"});
}

TEST_F(BadInput, NotAFolder) { EXPECT_THROW(loadDataset(dir_ / "dataset.yaml"), DatasetError); }

}  // namespace
}  // namespace hl
