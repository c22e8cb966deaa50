// convert: every importer's dataset written natively, loaded back, and compared.
#include <gtest/gtest.h>

#include <sstream>

#include "cli_runner.h"
#include "dataset/import_convert.h"
#include "dataset/load.h"
#include "geometry/angles.h"
#include "import_fixtures.h"
#include "testing.h"
#include "util/errors.h"

namespace hl {
namespace {

namespace fs = std::filesystem;

// The native copy holds the same snapshots, poses, sensors, views and pixels.
void expectSame(const Dataset& a, const Dataset& b) {
  EXPECT_EQ(b.format, "native");
  ASSERT_EQ(a.views.size(), b.views.size());
  for (size_t i = 0; i < a.views.size(); ++i) {
    EXPECT_EQ(a.views[i].kind, b.views[i].kind);
    EXPECT_EQ(a.views[i].imageSize(), b.views[i].imageSize());
    EXPECT_EQ(a.views[i].has_depth(), b.views[i].has_depth());
  }
  EXPECT_EQ(a.grid.has_value(), b.grid.has_value());
  ASSERT_EQ(a.snapshots.size(), b.snapshots.size());
  for (size_t k = 0; k < a.snapshots.size(); ++k) {
    const Snapshot &s = a.snapshots[k], &t = b.snapshots[k];
    EXPECT_EQ(s.id, t.id);
    EXPECT_EQ(s.set, t.set);
    ASSERT_EQ(s.ground_truth.has_value(), t.ground_truth.has_value());
    if (s.ground_truth) {
      EXPECT_NEAR(s.ground_truth->x, t.ground_truth->x, 1e-9);
      EXPECT_NEAR(s.ground_truth->y, t.ground_truth->y, 1e-9);
      EXPECT_NEAR(angleDiff(s.ground_truth->heading, t.ground_truth->heading), 0.0, 1e-9);
    }
    EXPECT_EQ(s.imu.has_value(), t.imu.has_value());
    EXPECT_EQ(s.timestamp.has_value(), t.timestamp.has_value());
    if (k > 2 && k + 2 < a.snapshots.size()) continue;  // pixels: the first and last few
    const auto va = loadViews(a, s), vb = loadViews(b, t);
    for (size_t i = 0; i < va.size(); ++i) {
      EXPECT_EQ(cv::norm(va[i].image, vb[i].image, cv::NORM_INF), 0.0) << s.id << " " << va[i].spec.name;
      if (va[i].depth.empty()) continue;
      cv::Mat rel;
      cv::absdiff(va[i].depth, vb[i].depth, rel);
      cv::Mat tol = va[i].depth * 0.002 + 0.0011;  // 1 mm (or 1/16 px) quantisation
      EXPECT_EQ(cv::countNonZero(rel > tol), 0) << s.id;
      EXPECT_EQ(cv::countNonZero((va[i].depth > 0) != (vb[i].depth > 0)), 0) << s.id;
    }
  }
}

void roundTrip(const fs::path& src, const LoadOptions& opt = {}) {
  test::TempDir out;
  const Dataset a = loadDataset(src, opt);
  convertToNative(a, out.path() / "native", false);
  const Dataset b = loadDataset(out.path() / "native");
  expectSame(a, b);
}

TEST(Convert, BobSamples) {
  HL_REQUIRE_SHARED(grid, "bob-example_grid");
  roundTrip(grid);
  roundTrip(test::sharedDataset("bob-example_route"));
}

TEST(Convert, RgbdSampleAndKitti) {
  HL_REQUIRE_SHARED(dir, "rgbd-office-5");
  roundTrip(dir);
  LoadOptions o;
  o.intrinsics = LoadIntrinsics{718.856, 718.856, 607.1928, 185.2157};
  o.baseline_m = 0.573;
  roundTrip(test::sharedDataset("kitti-stereo-pair"), o);
}

TEST(Convert, WrittenLayouts) {
  test::TempDir tmp;
  roundTrip(test::writeBielefeldGrid(tmp.path() / "bielefeld", 36, 8));
  roundTrip(test::writePanStack(tmp.path() / "stack"));
  roundTrip(test::writeOmniFolder(tmp.path() / "omni", 160, {Pose{}}, 180, 30));
  roundTrip(test::writeTum(tmp.path() / "tum", 3));
  roundTrip(test::writeEuroc(tmp.path() / "euroc", 3));
  roundTrip(test::writeRgbdPoses(tmp.path() / "rgbd", 3));
  roundTrip(test::writeStereoPair(tmp.path() / "stereo", 96, 64, 0.1, nullptr, nullptr));
}

TEST(Convert, CancelledOrFailingLeavesNothing) {
  test::TempDir tmp;
  const Dataset src = loadDataset(test::writeRgbdPoses(tmp.path() / "rgbd", 3));
  CancelFlag stop{false};
  int reports = 0;
  const JobContext ctx(&stop, [&](double, std::string_view) {
    if (++reports == 2) stop = true;
  });
  EXPECT_THROW(convertToNative(src, tmp.path() / "out", false, ctx), Cancelled);
  EXPECT_FALSE(fs::exists(tmp.path() / "out"));
  // A file broken after loading: the conversion fails at it and writes nothing.
  test::writeText(tmp.path() / "rgbd" / "color" / "3.png", "not a png");
  EXPECT_THROW(convertToNative(src, tmp.path() / "out", false), DatasetError);
  EXPECT_FALSE(fs::exists(tmp.path() / "out"));
  for (const auto& e : fs::directory_iterator(tmp.path()))
    EXPECT_EQ(e.path().filename().string().find(".out.partial"), std::string::npos) << e.path();
}

using Result = test::CliResult;
Result cli(std::vector<std::string> args) { return test::runCli(std::move(args)); }

TEST(Convert, CommandLine) {
  test::TempDir tmp;
  const auto src = test::writeBielefeldGrid(tmp.path() / "g", 36, 8, {}, false);
  const auto dst = tmp.path() / "native";
  auto r = cli({"convert", src.string(), dst.string(), "-q"});
  EXPECT_EQ(r.code, 2) << r.err;  // no spacing
  EXPECT_NE(r.err.find("--spacing"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dst));
  r = cli({"convert", src.string(), dst.string(), "--format", "bielefeld", "--spacing", "0.3", "-q"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("wrote 170 snapshots (bielefeld)"), std::string::npos) << r.out;
  r = cli({"convert", src.string(), dst.string(), "--spacing", "0.3", "-q"});
  EXPECT_EQ(r.code, 1);  // exists: a runtime error, as for simulate
  EXPECT_NE(r.err.find("--force"), std::string::npos) << r.err;
  r = cli({"convert", src.string(), dst.string(), "--spacing", "0.3", "-q", "--force"});
  EXPECT_EQ(r.code, 0) << r.err;
  r = cli({"convert", dst.string(), dst.string(), "-q", "--force"});
  EXPECT_EQ(r.code, 2);  // onto itself
  r = cli({"info", src.string(), "--spacing", "0.3", "--quick"});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("bielefeld"), std::string::npos);
  r = cli({"info", src.string(), "--format", "bob"});
  EXPECT_EQ(r.code, 2);
  r = cli({"info", src.string(), "--format", "nonsense"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--format: expected one of auto, native, bob"), std::string::npos) << r.err;
  r = cli({"info", src.string(), "--intrinsics", "1,2,x,4"});
  EXPECT_EQ(r.code, 2);
  r = cli({"convert", "--help"});
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("pan-stack"), std::string::npos);
  const Dataset back = loadDataset(dst);
  EXPECT_EQ(back.snapshots.size(), 170u);
  EXPECT_NE(back.description.find("converted from format 'bielefeld'"), std::string::npos);
}

}  // namespace
}  // namespace hl
