// The importers' text parsers on their own: file-name patterns, OpenCV YAML, whitespace
// tables, TUM lists. Inputs that fuzzing found are kept here as regression tests.
#include <gtest/gtest.h>

#include "dataset/import_bob.h"
#include "dataset/import_camera_pose.h"
#include "dataset/import_opencv_yaml.h"
#include "dataset/import_pattern.h"
#include "dataset/import_side_yaml.h"
#include "dataset/import_text.h"
#include "dataset/import_tum.h"
#include "dataset/native_format.h"
#include "util/errors.h"

namespace hl {
namespace {

const std::set<std::string> kFields = {"x", "y", "pan", "k"};

TEST(FilePattern, FormatsAndMatches) {
  const FilePattern p = parseFilePattern("img_{x:03}_{y}_{pan}.png", kFields, "image");
  EXPECT_EQ(p.format({{"x", "3"}, {"y", "0"}, {"pan", "-51"}}), "img_003_0_-51.png");
  const auto m = p.match("img_003_0_-51.png");
  ASSERT_TRUE(m);
  EXPECT_EQ(m->at("x"), "003");
  EXPECT_EQ(m->at("pan"), "-51");
  EXPECT_FALSE(p.match("img_003_0_-51.jpg"));
  EXPECT_FALSE(p.match("img_a_0_1.png"));
  // A decimal pan before ".png": the field must stop where the literal can match.
  const FilePattern q = parseFilePattern("{x}_{y}_{pan}.png", kFields, "image");
  const auto n = q.match("1_2_25.5.png");
  ASSERT_TRUE(n);
  EXPECT_EQ(n->at("pan"), "25.5");
}

TEST(FilePattern, RefusesBadPatterns) {
  for (const char* bad :
       {"", "../{x}", "a/{x}", "{x}{y}", "{q}", "{x", "x}", "{x}_{x}", "{x:abc}", "a|{x}", "/abs/{x}.png"})
    EXPECT_THROW(parseFilePattern(bad, kFields, "image"), std::invalid_argument) << bad;
}

TEST(FilePattern, LongNumericNamesDoNotBacktrackForever) {
  const FilePattern p = parseFilePattern("{x}1{y}1{k}1{pan}1.png", kFields, "image");
  const std::string name(1000, '1');
  EXPECT_FALSE(p.match(name));  // memoised: returns at once
}

TEST(OpenCvYaml, DirectiveTagsAndLineNumbers) {
  const YamlCtx y{"m.yaml"};
  const YAML::Node n = parseOpenCvYaml(
      "%YAML:1.0\n---\nK: !!opencv-matrix\n   rows: 2\n   cols: 2\n   dt: d\n   data: [ 1., 0., 0., 1. ]\nbad: x\n", y);
  EXPECT_EQ(openCvMatrix(y, n["K"], "K", 2, 2), (std::vector<double>{1, 0, 0, 1}));
  try {
    (void)y.number(n["bad"], "bad");
    FAIL();
  } catch (const DatasetError& e) {
    EXPECT_EQ(e.line(), 8);  // the directive was blanked, not removed
  }
  EXPECT_THROW(openCvMatrix(y, n["K"], "K", 3, 3), DatasetError);
  EXPECT_THROW(parseOpenCvYaml(std::string("a: 1\n\0", 6), y), DatasetError);
}

TEST(TextTable, FieldsCommentsAndCounts) {
  const auto rows = parseTextTable("# c\n\n1 2\t3\r\n  4 5 6  \n", "t.txt", 3, 3);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1].line, 4);
  EXPECT_EQ(rows[1].fields[2], "6");
  EXPECT_THROW(parseTextTable("1 2\n", "t.txt", 3, 3), DatasetError);
  const auto csv = parseTextTable("#h\n1, ,3\n", "t.csv", 3, 3, true);
  EXPECT_EQ(csv[0].fields[1], "");
  EXPECT_THROW(parseTextTable(std::string("1 2 3\0\n", 7), "t.txt", 3, 3), DatasetError);
}

TEST(TumLists, SortedAndNearest) {
  const auto l = parseTumFileList("2.0 b.png\n1.0 a.png\n", "rgb.txt");
  ASSERT_EQ(l.size(), 2u);
  EXPECT_EQ(l[0].file, "a.png");
  EXPECT_EQ(nearestInTime(l, 1.015, 0.02), 0);
  EXPECT_EQ(nearestInTime(l, 1.5, 0.02), -1);
  EXPECT_EQ(nearestInTime(l, 1.99, 0.02), 1);
  EXPECT_THROW(parseTumFileList("1.0 a.png\n1.0 b.png\n", "rgb.txt"), DatasetError);
  EXPECT_THROW(parseTumFileList("-1.0 a.png\n", "rgb.txt"), DatasetError);
}

TEST(PoseRows, TimestampedAndNot) {
  const auto r = parsePoseRows("1 2 3 0 0 0 1\n", "pose.txt", false);
  EXPECT_EQ(r[0].t.z(), 3.0);
  const auto g = parsePoseRows("# gt\n5.5 1 2 3 0 0 0.7071068 0.7071068\n", "gt.txt", true);
  EXPECT_EQ(*g[0].timestamp, 5.5);
  EXPECT_THROW(parsePoseRows("1 2 3 0 0 0 0\n", "pose.txt", false), DatasetError);  // zero quaternion
}

}  // namespace
}  // namespace hl

namespace hl {
namespace {

// Found by fuzz_yaml: yaml-cpp throws its own exceptions when a key is looked up in a
// scalar or the type of a missing key's node is asked; they must come out as DatasetError.
TEST(FuzzRegression, YamlStructureErrorsAreDatasetErrors) {
  const YamlCtx y{"side.yaml"};
  const YAML::Node root = parseOpenCvYaml("%YAML:1.0\n---\nmetadata: 1\n", y);
  const YAML::Node& r = root;
  EXPECT_THROW(sideIntrinsics(y, r["intrinsics"], "intrinsics", true), DatasetError);
  EXPECT_THROW(sideDepth(y, r["depth_encoding"], "depth_encoding"), DatasetError);
  EXPECT_THROW(sideSpacing(y, r["spacing_m"], "spacing_m"), DatasetError);
  EXPECT_THROW(openCvMatrix(y, r["K"], "K", 3, 3), DatasetError);
  EXPECT_THROW(openCvBool(y, r["flag"], "flag"), DatasetError);
  EXPECT_THROW(parseBobMetadata("metadata:\n   type: grid\n   grid: 5\n", "m.yaml"), DatasetError);
  // A scalar where a mapping belongs, then a key looked up in it.
  EXPECT_THROW(catchYaml(y, [&] { return YAML::Node(root["metadata"]["x"]).IsMap(); }), DatasetError);
}

TEST(FuzzRegression, NativeYamlWithScalarMount) {
  const std::string text =
      "format: hominglab-dataset\nformat_version: 1\nname: x\nviews:\n  - name: a\n    kind: mono\n    mount: 5\n"
      "    intrinsics: {width: 8, height: 6, fx: 4, fy: 4, cx: 3.5, cy: 2.5}\n";
  EXPECT_THROW(parseNativeYaml(text, "dataset.yaml"), DatasetError);
}

}  // namespace
}  // namespace hl
