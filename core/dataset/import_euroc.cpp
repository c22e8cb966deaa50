#include "dataset/import_euroc.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "dataset/image_io.h"
#include "dataset/import_imu.h"
#include "dataset/import_side_yaml.h"
#include "dataset/import_text.h"
#include "util/csv.h"
#include "util/errors.h"

namespace hl {

namespace fs = std::filesystem;

bool isEurocDataset(const fs::path& dir) {
  std::error_code ec;
  return fs::is_regular_file(dir / "cam0" / "data.csv", ec) && fs::is_regular_file(dir / "imu0" / "data.csv", ec);
}

namespace {

Dataset loadEuroc(const fs::path& dir, const LoadOptions& opt) {
  const fs::path cam_file = dir / "cam0" / "data.csv", imu_file = dir / "imu0" / "data.csv",
                 sensor = dir / "cam0" / "sensor.yaml";
  const auto rows = parseTextTable(readTextFile(cam_file), cam_file, 2, 2, true);
  if (rows.empty()) throw DatasetError(cam_file, 0, "", "the camera list has no images");
  const auto imu = parseEurocImu(readTextFile(imu_file), imu_file);
  Eigen::Matrix3d axes;
  try {
    axes = parseImuAxes(opt.imu_axes.empty() ? "z,-y,x" : opt.imu_axes);
  } catch (const std::invalid_argument& e) {
    throw DatasetError(imu_file, 0, "--imu-axes", e.what());
  }
  PinholeIntrinsics k;
  std::error_code ec;
  if (fs::exists(sensor, ec)) {
    const YamlCtx y{sensor};
    const YAML::Node root = readSideYaml(y);
    const auto in = y.numbers(y.required(root, "intrinsics", "intrinsics"), "intrinsics", 4, 4);
    const YAML::Node res = y.required(root, "resolution", "resolution");
    if (!res.IsSequence() || res.size() != 2) y.fail(res, "resolution", "expected [width, height]");
    k.fx = in[0];
    k.fy = in[1];
    k.cx = in[2];
    k.cy = in[3];
    k.width = y.integer(res[0], "resolution[0]", 1, 16384);
    k.height = y.integer(res[1], "resolution[1]", 1, 16384);
  } else if (!opt.intrinsics) {
    throw DatasetError(sensor, 0, "intrinsics", "camera intrinsics unknown: add cam0/sensor.yaml or pass --intrinsics");
  }
  if (opt.intrinsics) {
    k.fx = opt.intrinsics->fx;
    k.fy = opt.intrinsics->fy;
    k.cx = opt.intrinsics->cx;
    k.cy = opt.intrinsics->cy;
  }
  Dataset ds;
  ds.root = dir;
  ds.table = cam_file;
  const std::string folder = fs::absolute(dir).lexically_normal().filename().string();
  ds.name = folder.empty() ? "euroc" : folder;
  if (k.width == 0) {
    const fs::path first = dir / "cam0" / "data" / rows.front().fields[1];
    const ImageHeader h = probeImage(first);
    k.width = h.width;
    k.height = h.height;
  }
  ds.views.push_back(ViewSpec::makePinhole("cam0", ViewKind::Mono, k));
  std::map<long long, int> seen;
  for (const TextRow& r : rows) {
    const auto ns = parseInteger(r.fields[0]);
    if (!ns || *ns < 0)
      throw DatasetError(cam_file, r.line, "timestamp [ns]", "expected an integer, got '" + r.fields[0] + "'");
    if (auto [it, fresh] = seen.emplace(*ns, r.line); !fresh)
      throw DatasetError(cam_file, r.line, "timestamp [ns]",
                         "duplicate timestamp (first on line " + std::to_string(it->second) + ")");
    if (r.fields[1].empty()) throw DatasetError(cam_file, r.line, "filename", "file name is empty");
    Snapshot s;
    s.id = std::to_string(*ns);
    s.set = ds.name;
    s.line = r.line;
    s.timestamp = static_cast<double>(*ns) * 1e-9;
    s.imu = tiltAt(imu, *s.timestamp, opt.max_time_gap_s, axes);
    if (s.imu && (std::abs(s.imu->roll) > (kPi / 2) || std::abs(s.imu->pitch) > (kPi / 2))) s.imu.reset();
    s.views.push_back({"cam0/data/" + r.fields[1], ""});
    ds.snapshots.push_back(std::move(s));
  }
  int with_imu = 0;
  for (const auto& s : ds.snapshots) with_imu += s.imu.has_value();
  ds.description = "EuRoC/ASL camera with IMU tilt (" + std::to_string(with_imu) + " of " +
                   std::to_string(ds.snapshots.size()) + " images)";
  return ds;
}

}  // namespace

Dataset loadEurocDataset(const fs::path& dir, const LoadOptions& opt) {
  return catchYaml(YamlCtx{dir / "cam0" / "sensor.yaml"}, [&] { return loadEuroc(dir, opt); });
}

}  // namespace hl
