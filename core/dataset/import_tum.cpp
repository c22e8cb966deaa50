#include "dataset/import_tum.h"

#include <algorithm>
#include <cmath>

#include "dataset/image_io.h"
#include "dataset/import_camera_pose.h"
#include "dataset/import_imu.h"
#include "dataset/import_rgbd_poses.h"
#include "dataset/import_text.h"
#include "dataset/safe_path.h"
#include "util/errors.h"

namespace hl {

namespace fs = std::filesystem;

namespace {

double timeOf(const TimedFile& v) { return v.t; }
double timeOf(const PoseRow& v) { return *v.timestamp; }

}  // namespace

template <class T>
long nearestInTime(const std::vector<T>& v, double t, double gap) {
  auto it = std::lower_bound(v.begin(), v.end(), t, [](const T& a, double x) { return timeOf(a) < x; });
  long best = -1;
  double best_d = gap;
  for (auto c : {it, it == v.begin() ? v.end() : it - 1}) {
    if (c == v.end()) continue;
    const double d = std::abs(timeOf(*c) - t);
    if (d <= best_d) {
      best_d = d;
      best = static_cast<long>(c - v.begin());
    }
  }
  return best;
}

std::vector<TimedFile> parseTumFileList(const std::string& text, const fs::path& file) {
  std::vector<TimedFile> out;
  for (const TextRow& r : parseTextTable(text, file, 2, 2)) {
    TimedFile f;
    f.line = r.line;
    f.t = rowNumber(file, r, 0, "timestamp");
    if (f.t < 0) throw DatasetError(file, r.line, "timestamp", "timestamp must not be negative");
    f.t_text = r.fields[0];
    f.file = r.fields[1];
    out.push_back(std::move(f));
  }
  std::stable_sort(out.begin(), out.end(), [](const TimedFile& a, const TimedFile& b) { return a.t < b.t; });
  for (size_t i = 1; i < out.size(); ++i)
    if (out[i].t == out[i - 1].t)
      throw DatasetError(file, std::max(out[i].line, out[i - 1].line), "timestamp",
                         "duplicate timestamp " + out[i].t_text + " (also on line " +
                             std::to_string(std::min(out[i].line, out[i - 1].line)) + ")");
  return out;
}

bool isTumDataset(const fs::path& dir) {
  std::error_code ec;
  return fs::is_regular_file(dir / "rgb.txt", ec) && fs::is_regular_file(dir / "depth.txt", ec);
}

Dataset loadTumDataset(const fs::path& dir, const LoadOptions& opt) {
  const fs::path rgb_file = dir / "rgb.txt", depth_file = dir / "depth.txt", gt_file = dir / "groundtruth.txt",
                 acc_file = dir / "accelerometer.txt";
  const auto rgb = parseTumFileList(readTextFile(rgb_file), rgb_file);
  const auto depth = parseTumFileList(readTextFile(depth_file), depth_file);
  if (rgb.empty()) throw DatasetError(rgb_file, 0, "", "the list has no frames");
  if (depth.empty()) throw DatasetError(depth_file, 0, "", "the list has no frames");
  std::error_code ec;
  std::vector<PoseRow> gt;
  if (fs::exists(gt_file, ec)) {
    gt = parsePoseRows(readTextFile(gt_file), gt_file, true);
    std::stable_sort(gt.begin(), gt.end(),
                     [](const PoseRow& a, const PoseRow& b) { return *a.timestamp < *b.timestamp; });
    for (size_t i = 1; i < gt.size(); ++i)
      if (*gt[i].timestamp == *gt[i - 1].timestamp)
        throw DatasetError(gt_file, std::max(gt[i].line, gt[i - 1].line), "timestamp", "duplicate timestamp");
  }
  std::vector<AccelSample> acc;
  if (fs::exists(acc_file, ec)) acc = parseTumAccelerometer(readTextFile(acc_file), acc_file);
  Eigen::Matrix3d axes;
  try {
    axes = parseImuAxes(opt.imu_axes.empty() ? "z,-x,-y" : opt.imu_axes);
  } catch (const std::invalid_argument& e) {
    throw DatasetError(acc_file, 0, "--imu-axes", e.what());
  }
  const RgbdCamera cam =
      readRgbdCamera(dir, opt, RgbdCamera{{525.0, 525.0, 319.5, 239.5}, 1.0 / 5000.0, PoseWorld::ZUp});

  Dataset ds;
  ds.root = dir;
  ds.table = rgb_file;
  const std::string folder = fs::absolute(dir).lexically_normal().filename().string();
  ds.name = folder.empty() ? "tum" : folder;
  const fs::path first = resolveInside(dir, rgb.front().file, rgb_file, rgb.front().line, "filename");
  ImageHeader h;
  try {
    h = probeImage(first);
  } catch (const DatasetError& e) {
    throw DatasetError(rgb_file, rgb.front().line, "filename", e.what());
  }
  ds.views.push_back(rgbdView(cam, h.width, h.height));
  for (const TimedFile& f : rgb) {
    const long d = nearestInTime(depth, f.t, opt.max_time_gap_s);
    if (d < 0) continue;
    Snapshot s;
    s.id = f.t_text;
    s.set = ds.name;
    s.line = f.line;
    s.timestamp = f.t;
    s.views.push_back({f.file, depth[static_cast<size_t>(d)].file});
    if (const long g = nearestInTime(gt, f.t, opt.max_time_gap_s); g >= 0)
      s.ground_truth = robotPoseFromCamera(gt[static_cast<size_t>(g)].q, gt[static_cast<size_t>(g)].t, cam.world);
    if (!acc.empty()) s.imu = tiltAt(acc, f.t, opt.max_time_gap_s, axes);
    ds.snapshots.push_back(std::move(s));
  }
  if (ds.snapshots.empty())
    throw DatasetError(depth_file, 0, "timestamp",
                       "no rgb frame has a depth frame within " + std::to_string(opt.max_time_gap_s) + " s");
  ds.description = "TUM RGB-D sequence, " + std::to_string(ds.snapshots.size()) + " of " + std::to_string(rgb.size()) +
                   " rgb frames paired with depth";
  return ds;
}

template long nearestInTime(const std::vector<TimedFile>&, double, double);
template long nearestInTime(const std::vector<PoseRow>&, double, double);

}  // namespace hl
