// RGB-D frames with poses (the real rgbd-office-5 sample and written ones), TUM RGB-D and
// EuRoC IMU files, and the frame conventions behind them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "cli_runner.h"
#include "dataset/image_io.h"
#include "dataset/import_camera_pose.h"
#include "dataset/import_imu.h"
#include "dataset/import_rgbd_poses.h"
#include "dataset/import_tum.h"
#include "dataset/load.h"
#include "dataset/view.h"
#include "geometry/angles.h"
#include "import_fixtures.h"
#include "sim/render.h"
#include "sim/views.h"
#include "sim/world.h"
#include "testing.h"
#include "util/errors.h"

namespace hl {
namespace {

namespace fs = std::filesystem;

TEST(CameraPose, LevelForwardCameraIsZeroHeadingAndTilt) {
  // Y-down world, identity rotation: the camera looks along the world's forward axis.
  Pose p = robotPoseFromCamera(Eigen::Quaterniond::Identity(), {1, -2, 3}, PoseWorld::YDown);
  EXPECT_NEAR(p.heading, 0, 1e-12);
  EXPECT_NEAR(p.tilt.roll, 0, 1e-12);
  EXPECT_NEAR(p.tilt.pitch, 0, 1e-12);
  EXPECT_NEAR(p.x, 3, 1e-12);   // forward
  EXPECT_NEAR(p.y, -1, 1e-12);  // camera x right -> robot y left
  EXPECT_NEAR(p.z, 2, 1e-12);   // camera y down -> up
  // Turning left (about the camera's -y, which is world up) is positive heading.
  const Eigen::Quaterniond left(Eigen::AngleAxisd(deg2rad(30), -Eigen::Vector3d::UnitY()));
  EXPECT_NEAR(robotPoseFromCamera(left, {0, 0, 0}, PoseWorld::YDown).heading, deg2rad(30), 1e-12);
  // Nose down: about the camera's x axis by -10 degrees the optical axis gains +y (down).
  const Eigen::Quaterniond down(Eigen::AngleAxisd(deg2rad(-10), Eigen::Vector3d::UnitX()));
  p = robotPoseFromCamera(down, {0, 0, 0}, PoseWorld::YDown);
  EXPECT_NEAR(p.tilt.pitch, deg2rad(10), 1e-12);
  EXPECT_NEAR(p.tilt.roll, 0, 1e-12);
}

TEST(CameraPose, PixelDepthAndPoseGiveTheWorldPointForAnyRotation) {
  // The whole chain a depth method relies on: a world point seen by a camera with pose T_wc,
  // back-projected by the rgbd ViewSpec (robot frame) and mapped by Pose::robotToWorld (the
  // heading/roll/pitch decomposition of the importer), is that world point in our frame.
  const ViewSpec spec = rgbdView(RgbdCamera{{518.0, 519.0, 325.5, 253.5}, 0.001, PoseWorld::YDown}, 640, 480);
  const Eigen::Quaterniond qs[] = {
      Eigen::Quaterniond(0.966741, -0.02707, -0.250946, -0.0412848).normalized(),  // rgbd-office-5 frame 5
      Eigen::Quaterniond(Eigen::AngleAxisd(deg2rad(70), Eigen::Vector3d(0.3, -1, 0.2).normalized())),
      Eigen::Quaterniond(Eigen::AngleAxisd(deg2rad(-150), Eigen::Vector3d(-0.1, 1, 0.4).normalized()))};
  const Eigen::Vector3d t_wc(-1.5, -0.3, 1.6);
  for (const PoseWorld world : {PoseWorld::YDown, PoseWorld::ZUp})
    for (const auto& q : qs) {
      const Pose pose = robotPoseFromCamera(q, t_wc, world);
      const Eigen::Matrix3d m = world == PoseWorld::YDown ? opticalToRobot() : Eigen::Matrix3d::Identity();
      for (const Eigen::Vector3d& cam : {Eigen::Vector3d(0.4, -0.3, 2.0), Eigen::Vector3d(-1.1, 0.6, 6.5)}) {
        const Eigen::Vector3d file_world = q * cam + t_wc;
        const cv::Point2d px(518.0 * cam.x() / cam.z() + 325.5, 519.0 * cam.y() / cam.z() + 253.5);
        const auto robot = spec.point(px, static_cast<float>(cam.z()));
        ASSERT_TRUE(robot);
        // float depth: 1e-7 relative
        EXPECT_LT((pose.robotToWorld(*robot) - m * file_world).norm(), 1e-5) << cam.transpose();
      }
    }
}

TEST(ImportRgbdPoses, OfficeDepthOfOneFrameReappearsInTheNextThroughTheTruthPoses) {
  // Numerical check of the conventions on the real sample: pixels of frame A with depth, taken
  // to the world with A's pose and into frame B with B's, land where B measures the same depth.
  HL_REQUIRE_SHARED(dir, "rgbd-office-5");
  const Dataset ds = loadDataset(dir);
  ASSERT_EQ(ds.snapshots.size(), 5u);
  const PinholeIntrinsics& k = ds.views[0].pinhole;
  for (const auto& [a, b] : {std::pair{3, 4}, std::pair{1, 2}}) {
    const View va = loadViews(ds, ds.snapshots[static_cast<size_t>(a)])[0];
    const View vb = loadViews(ds, ds.snapshots[static_cast<size_t>(b)])[0];
    const Pose& pa = *ds.snapshots[static_cast<size_t>(a)].ground_truth;
    const Pose& pb = *ds.snapshots[static_cast<size_t>(b)].ground_truth;
    std::vector<double> rel;
    for (int v = 20; v < 460; v += 10)
      for (int u = 20; u < 620; u += 10) {
        const auto p = va.point(cv::Point2d(u, v));
        if (!p || p->norm() > 4.5) continue;  // the Kinect's accurate range
        const Eigen::Vector3d o = opticalToRobot().transpose() * pb.worldToRobot(pa.robotToWorld(*p));
        if (o.z() < 0.5) continue;
        const auto d = vb.depthAt(cv::Point2d(k.fx * o.x() / o.z() + k.cx, k.fy * o.y() / o.z() + k.cy));
        if (d) rel.push_back(std::abs(*d - o.z()) / o.z());
      }
    ASSERT_GT(rel.size(), 500u) << a << " -> " << b;
    std::nth_element(rel.begin(), rel.begin() + static_cast<long>(rel.size() / 2), rel.end());
    std::printf("[ measured ] frame %d -> %d: median depth disagreement %.2f %% over %zu pixels\n", a + 1, b + 1,
                100 * rel[rel.size() / 2], rel.size());
    // Measured (this test): 0.75 and 1.32 %; with the two poses swapped 14 and 41 %.
    EXPECT_LT(rel[rel.size() / 2], 0.015) << a << " -> " << b;
  }
}

TEST(Imu, TiltFromAccelerationFollowsTheRobotConvention) {
  // The specific force of a robot at rest with roll r, pitch p is R^T (0, 0, g).
  const Tilt t{deg2rad(7), deg2rad(-12)};
  const Eigen::Vector3d a = tiltToLevel(t).transpose() * Eigen::Vector3d(0, 0, 9.81);
  const Tilt got = tiltFromAccel(a);
  EXPECT_NEAR(got.roll, t.roll, 1e-12);
  EXPECT_NEAR(got.pitch, t.pitch, 1e-12);
  EXPECT_EQ(parseImuAxes("z,-x,-y") * Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(3, -1, -2));
  EXPECT_THROW(parseImuAxes("x,x,z"), std::invalid_argument);
  EXPECT_THROW(parseImuAxes("x,y,-z"), std::invalid_argument);  // left-handed
  EXPECT_THROW(parseImuAxes("x,y"), std::invalid_argument);
}

TEST(ImportRgbdPoses, OfficeSample) {
  HL_REQUIRE_SHARED(dir, "rgbd-office-5");
  const auto before = test::snapshotFiles(dir);
  const Dataset ds = loadDataset(dir);
  EXPECT_EQ(ds.format, "rgbd-poses");
  ASSERT_EQ(ds.snapshots.size(), 5u);
  const ViewSpec& v = ds.views[0];
  EXPECT_EQ(v.kind, ViewKind::Rgbd);
  EXPECT_DOUBLE_EQ(v.pinhole.fx, 518.0);
  EXPECT_DOUBLE_EQ(v.pinhole.cy, 253.5);
  EXPECT_EQ(v.imageSize(), cv::Size(640, 480));
  // Frame 1: t = (-0.229, 0.006, 0.029), a turn of about 13 degrees about the vertical.
  const Pose p = *ds.snapshots[0].ground_truth;
  EXPECT_NEAR(p.x, 0.0287837, 1e-9);
  EXPECT_NEAR(p.y, 0.228993, 1e-9);
  EXPECT_NEAR(p.z, -0.00645704, 1e-9);
  // Measured (this test): heading 12.983, roll -3.716 and pitch 0.473 degrees.
  EXPECT_NEAR(rad2deg(p.heading), 12.983, 1e-3);
  EXPECT_NEAR(rad2deg(p.tilt.roll), -3.716, 1e-3);
  EXPECT_NEAR(rad2deg(p.tilt.pitch), 0.473, 1e-3);
  const auto views = loadViews(ds, ds.snapshots[2]);
  ASSERT_EQ(views[0].depth.type(), CV_32FC1);
  double mn, mx;
  cv::minMaxLoc(views[0].depth, &mn, &mx);
  EXPECT_GE(mn, 0.0);
  EXPECT_GT(mx, 0.5);  // millimetres decoded to metres, big-endian PGM
  EXPECT_LT(mx, 10.0);
  EXPECT_TRUE(validateDataset(ds).ok());
  EXPECT_EQ(test::snapshotFiles(dir), before);
}

TEST(ImportRgbdPoses, SideFileAndOptions) {
  test::TempDir tmp;
  const auto dir = test::writeRgbdPoses(tmp.path() / "frames", 3);
  Dataset ds = loadDataset(dir);
  EXPECT_DOUBLE_EQ(ds.views[0].pinhole.fx, 14.0);
  EXPECT_NEAR(ds.snapshots[2].ground_truth->y, -0.3, 1e-12);  // camera x right = robot -y
  LoadOptions o;
  o.intrinsics = LoadIntrinsics{20, 21, 8, 6};
  o.depth_scale_m = 0.0002;
  ds = loadDataset(dir, o);
  EXPECT_DOUBLE_EQ(ds.views[0].pinhole.fy, 21.0);
  EXPECT_DOUBLE_EQ(ds.views[0].depth.scale, 0.0002);
}

// ICL-NUIM publishes fy = -480: its image rows run upwards. The same frame rendered with fy and
// with -fy (and cy mirrored) is the same image upside down, and both load to the same 3D points.
TEST(ImportRgbdPoses, NegativeFyIsAnImageWithRowsRunningUpwards) {
  const World lab = makeWorld("lab");
  ViewSpec down = simRgbdSpec(80, 60), up = down;
  up.pinhole.fy = -down.pinhole.fy;
  up.pinhole.cy = (down.pinhole.height - 1) - down.pinhole.cy;
  const Pose pose{.x = -0.5, .y = 0.3, .heading = 0.4};
  const View a = render(lab, down, pose, {.supersample = 1, .threads = 1});
  const View b = render(lab, up, pose, {.supersample = 1, .threads = 1});
  cv::Mat flipped;
  cv::flip(a.image, flipped, 0);
  EXPECT_LE(cv::norm(flipped, b.image, cv::NORM_INF), 1.0);  // rendered both ways: the same pixels (+-1: rounding)
  cv::flip(a.depth, flipped, 0);
  EXPECT_LT(cv::norm(flipped, b.depth, cv::NORM_INF), 1e-6);

  test::TempDir tmp;
  const DepthEncoding mm{DepthEncoding::Kind::Depth16, 0.001};
  const auto write = [&](const std::string& name, const View& v) {
    const fs::path dir = tmp.path() / name;
    fs::create_directories(dir / "color");
    cv::imwrite((dir / "color" / "1.png").string(), v.image);
    test::writePgm(dir / "depth" / "1.pgm", encodeDepth(v.depth, mm));
    test::writeText(dir / "pose.txt", "0 0 0 0 0 0 1\n");
    return dir;
  };
  const auto k = [](const PinholeIntrinsics& p) { return LoadIntrinsics{p.fx, p.fy, p.cx, p.cy}; };
  LoadOptions oa, ob;
  oa.intrinsics = k(down.pinhole);
  ob.intrinsics = k(up.pinhole);  // was refused: "--intrinsics needs positive fx, fy"
  oa.depth_scale_m = ob.depth_scale_m = 0.001;
  const Dataset da = loadDataset(write("down", a), oa), db = loadDataset(write("up", b), ob);
  ASSERT_LT(db.views[0].pinhole.fy, 0);
  const View va = loadViews(da, da.snapshots[0])[0], vb = loadViews(db, db.snapshots[0])[0];
  int compared = 0;
  for (int v = 0; v < 60; v += 7)
    for (int u = 0; u < 80; u += 9) {
      const auto pa = va.point({double(u), double(59 - v)}), pb = vb.point({double(u), double(v)});
      ASSERT_EQ(pa.has_value(), pb.has_value()) << u << ", " << v;
      if (!pa) continue;
      EXPECT_LT((*pa - *pb).norm(), 1e-9) << u << ", " << v;
      ++compared;
    }
  EXPECT_GT(compared, 60);  // of 90 sampled pixels, the rest see no depth (none here: the lab is closed)
  // The issue's own flag: ICL-NUIM's published intrinsics, accepted as given.
  const auto r = test::runCli({"info", "--quick", (tmp.path() / "up").string(), "--intrinsics",
                               "481.2,-480,319.5,239.5", "--depth-scale", "0.001"});
  EXPECT_EQ(r.code, 0) << r.err;
}

// A zero fy is no camera: refused from the flag and from camera.yaml, naming the field.
TEST(ImportRgbdPoses, ZeroFyIsRefused) {
  test::TempDir tmp;
  const auto dir = test::writeRgbdPoses(tmp.path() / "frames", 2);
  auto r = test::runCli({"info", "--quick", dir.string(), "--intrinsics", "14,0,7.5,5.5"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--intrinsics"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("non-zero FY"), std::string::npos) << r.err;
  test::writeText(dir / "camera.yaml", "intrinsics: {fx: 14, fy: 0, cx: 7.5, cy: 5.5}\ndepth_scale_m: 0.001\n");
  try {
    (void)loadDataset(dir);
    FAIL() << "fy = 0 was accepted";
  } catch (const DatasetError& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("camera.yaml"), std::string::npos) << w;
    EXPECT_NE(w.find("intrinsics.fy"), std::string::npos) << w;
    EXPECT_NE(w.find("must not be 0"), std::string::npos) << w;
  }
}

TEST(ImportTum, AssociatesByNearestTimestamp) {
  test::TempDir tmp;
  const auto dir = test::writeTum(tmp.path() / "tum", 4);
  // One more rgb frame whose depth is too far away in time: left out.
  test::writeText(dir / "rgb.txt", test::readText(dir / "rgb.txt") + "100.900000 rgb/100.000000.png\n");
  const auto before = test::snapshotFiles(dir);
  const Dataset ds = loadDataset(dir);
  EXPECT_EQ(ds.format, "tum-rgbd");
  ASSERT_EQ(ds.snapshots.size(), 4u);
  EXPECT_NE(ds.description.find("4 of 5"), std::string::npos) << ds.description;
  EXPECT_DOUBLE_EQ(ds.views[0].depth.scale, 1.0 / 5000);
  EXPECT_DOUBLE_EQ(ds.views[0].pinhole.fx, 525.0);
  const Snapshot& s = ds.snapshots[1];
  EXPECT_EQ(s.id, "100.100000");
  EXPECT_EQ(s.views[0].depth, "depth/100.105000.png");
  ASSERT_TRUE(s.ground_truth);
  EXPECT_NEAR(s.ground_truth->x, 0.1, 1e-9);
  EXPECT_NEAR(s.ground_truth->heading, 0.0, 1e-6);  // camera along world +X, Z-up world
  EXPECT_NEAR(s.ground_truth->z, 1.5, 1e-9);
  ASSERT_TRUE(s.imu);
  EXPECT_NEAR(rad2deg(s.imu->pitch), 10.0, 1e-4);  // camera pitched 10 degrees down
  EXPECT_NEAR(rad2deg(s.imu->roll), 0.0, 1e-4);
  EXPECT_TRUE(validateDataset(ds).ok());
  EXPECT_EQ(test::snapshotFiles(dir), before);
}

TEST(ImportTum, MaxGapOption) {
  test::TempDir tmp;
  const auto dir = test::writeTum(tmp.path() / "tum", 3);
  LoadOptions o;
  o.max_time_gap_s = 0.001;  // depth is 5 ms after rgb
  EXPECT_THROW(loadDataset(dir, o), DatasetError);
}

TEST(ImportEuroc, ImuGivesRollAndPitch) {
  test::TempDir tmp;
  const auto dir = test::writeEuroc(tmp.path() / "mav0", 3);
  const Dataset ds = loadDataset(dir);
  EXPECT_EQ(ds.format, "euroc");
  ASSERT_EQ(ds.snapshots.size(), 3u);
  EXPECT_EQ(ds.views[0].kind, ViewKind::Mono);
  EXPECT_DOUBLE_EQ(ds.views[0].pinhole.fx, 15.0);
  ASSERT_TRUE(ds.snapshots[0].imu);
  EXPECT_NEAR(rad2deg(ds.snapshots[0].imu->roll), 5.0, 1e-4);
  EXPECT_NEAR(rad2deg(ds.snapshots[0].imu->pitch), 0.0, 1e-4);
  EXPECT_NEAR(*ds.snapshots[1].timestamp, 1403636579.808555392, 1e-6);
  EXPECT_TRUE(validateDataset(ds).ok());
}

}  // namespace
}  // namespace hl
