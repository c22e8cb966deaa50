#include "dataset/import_rgbd_poses.h"

#include <set>

#include "dataset/image_io.h"
#include "dataset/import_side_yaml.h"
#include "dataset/import_text.h"
#include "util/errors.h"

namespace hl {

namespace fs = std::filesystem;

namespace {

RgbdCamera readCamera(const fs::path& dir, const LoadOptions& opt, RgbdCamera cam) {
  std::error_code ec;
  const fs::path side = dir / "camera.yaml";
  if (fs::exists(side, ec)) {
    const YamlCtx y{side};
    const YAML::Node root = readSideYaml(y);
    y.onlyKeys(root, {"intrinsics", "depth_scale_m", "world"}, "");
    if (root["intrinsics"]) {
      const PinholeIntrinsics k = sideIntrinsics(y, root["intrinsics"], "intrinsics", false);
      cam.k = {k.fx, k.fy, k.cx, k.cy};
    }
    if (root["depth_scale_m"]) cam.depth_scale_m = positive(y, root["depth_scale_m"], "depth_scale_m");
    if (root["world"]) {
      const std::string w = y.text(root["world"], "world");
      if (w != "y-down" && w != "z-up") y.fail(root["world"], "world", "expected y-down or z-up, got '" + w + "'");
      cam.world = w == "z-up" ? PoseWorld::ZUp : PoseWorld::YDown;
    }
  }
  if (opt.intrinsics) cam.k = *opt.intrinsics;
  if (opt.depth_scale_m) cam.depth_scale_m = *opt.depth_scale_m;
  return cam;
}

}  // namespace

RgbdCamera readRgbdCamera(const fs::path& dir, const LoadOptions& opt, RgbdCamera cam) {
  return catchYaml(YamlCtx{dir / "camera.yaml"}, [&] { return readCamera(dir, opt, cam); });
}

ViewSpec rgbdView(const RgbdCamera& cam, int width, int height) {
  PinholeIntrinsics k;
  k.width = width;
  k.height = height;
  k.fx = cam.k.fx;
  k.fy = cam.k.fy;
  k.cx = cam.k.cx;
  k.cy = cam.k.cy;
  ViewSpec v = ViewSpec::makePinhole("rgbd", ViewKind::Rgbd, k);
  v.depth.scale = cam.depth_scale_m;
  return v;
}

bool isRgbdPosesDataset(const fs::path& dir) {
  std::error_code ec;
  return fs::is_regular_file(dir / "pose.txt", ec) && fs::is_directory(dir / "color", ec) &&
         fs::is_directory(dir / "depth", ec);
}

Dataset loadRgbdPosesDataset(const fs::path& dir, const LoadOptions& opt) {
  const fs::path pose_file = dir / "pose.txt";
  const auto rows = parsePoseRows(readTextFile(pose_file), pose_file, false);
  if (rows.empty()) throw DatasetError(pose_file, 0, "", "the pose file has no poses");
  // No calibration is assumed: another recording's (a Kinect's 518/519/325.5/253.5 and
  // millimetres) would give plausible-looking nonsense. camera.yaml or the options must say.
  const RgbdCamera cam = readRgbdCamera(dir, opt, RgbdCamera{{0.0, 0.0, 0.0, 0.0}, 0.0, PoseWorld::YDown});
  const std::string how = ": write camera.yaml (intrinsics: {fx, fy, cx, cy}, depth_scale_m) or pass ";
  if (!(cam.k.fx > 0))
    throw DatasetError(dir / "camera.yaml", 0, "intrinsics",
                       "the camera's intrinsics are unknown" + how + "--intrinsics FX,FY,CX,CY");
  if (!(cam.depth_scale_m > 0))
    throw DatasetError(dir / "camera.yaml", 0, "depth_scale_m",
                       "the depth scale is unknown" + how + "--depth-scale METRES_PER_UNIT (0.001 for millimetres)");
  Dataset ds;
  ds.root = dir;
  ds.table = pose_file;
  const std::string folder = fs::absolute(dir).lexically_normal().filename().string();
  ds.name = folder.empty() ? "rgbd" : folder;
  ds.description = "RGB-D frames with a pose file";
  const fs::path first = dir / "color" / "1.png";
  ImageHeader h;
  try {
    h = probeImage(first);
  } catch (const DatasetError& e) {
    throw DatasetError(first, 0, e.field(), e.message());
  }
  ds.views.push_back(rgbdView(cam, h.width, h.height));
  std::error_code ec;
  // Every frame color/N.png needs its pose line N (and each line its frame): a frame without a
  // pose must not be dropped silently, nor a pose shift onto the wrong frame.
  std::set<long> frames;
  for (const auto& e : fs::directory_iterator(dir / "color", ec)) {
    const std::string name = e.path().filename().string();
    if (e.path().extension() != ".png" || name.size() > 14) continue;
    const std::string stem = e.path().stem().string();
    if (stem.empty() || stem.find_first_not_of("0123456789") != std::string::npos || stem[0] == '0') continue;
    frames.insert(std::stol(stem));
  }
  for (long f : frames)
    if (f > static_cast<long>(rows.size()))
      throw DatasetError(dir / "color" / (std::to_string(f) + ".png"), 0, "",
                         "frame " + std::to_string(f) + " has no pose: " + pose_file.string() + " has " +
                             std::to_string(rows.size()) + " poses (the k-th pose is frame k)");
  for (size_t i = 0; i < rows.size(); ++i)
    if (!frames.count(static_cast<long>(i) + 1))
      throw DatasetError(pose_file, rows[i].line, "",
                         "pose line " + std::to_string(i + 1) + " has no frame " +
                             (dir / "color" / (std::to_string(i + 1) + ".png")).string());
  for (size_t i = 0; i < rows.size(); ++i) {
    const std::string n = std::to_string(i + 1);
    Snapshot s;
    s.id = "f_" + n;
    s.set = ds.name;
    s.line = rows[i].line;
    s.ground_truth = robotPoseFromCamera(rows[i].q, rows[i].t, cam.world);
    const std::string depth =
        fs::exists(dir / "depth" / (n + ".pgm"), ec) ? "depth/" + n + ".pgm" : "depth/" + n + ".png";
    s.views.push_back({"color/" + n + ".png", depth});
    ds.snapshots.push_back(std::move(s));
  }
  return ds;
}

}  // namespace hl
