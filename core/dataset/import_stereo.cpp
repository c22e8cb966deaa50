#include "dataset/import_stereo.h"

#include <algorithm>
#include <cmath>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "dataset/image_io.h"
#include "dataset/import_side_yaml.h"
#include "dataset/safe_path.h"
#include "util/errors.h"

namespace hl {

namespace fs = std::filesystem;

namespace {

std::string singleFile(const fs::path& dir, const std::string& stem) {
  std::error_code ec;
  for (const char* ext : {".png", ".pgm"})
    if (fs::is_regular_file(dir / (stem + ext), ec)) return stem + ext;
  return "";
}

bool imageName(const std::string& n) {
  const auto dot = n.rfind('.');
  if (dot == std::string::npos) return false;
  const std::string e = n.substr(dot);
  return e == ".png" || e == ".pgm" || e == ".jpg" || e == ".jpeg";
}

}  // namespace

int stereoDisparities(int width) { return std::max(16, ((width / 8 + 15) / 16) * 16); }

cv::Mat stereoDepth(const cv::Mat& left, const cv::Mat& right, double fx, double baseline_m) {
  CV_Assert(left.size() == right.size() && left.depth() == CV_8U && right.depth() == CV_8U);
  cv::Mat l = left, r = right;
  if (l.channels() == 3) cv::cvtColor(l, l, cv::COLOR_BGR2GRAY);
  if (r.channels() == 3) cv::cvtColor(r, r, cv::COLOR_BGR2GRAY);
  const int block = 5;
  auto sgbm = cv::StereoSGBM::create(0, stereoDisparities(left.cols), block, 8 * block * block, 32 * block * block, 1,
                                     63, 10, 100, 2, cv::StereoSGBM::MODE_SGBM);
  cv::Mat disp16;
  sgbm->compute(l, r, disp16);  // CV_16S, disparity * 16; negative = no match
  cv::Mat depth(left.size(), CV_32FC1, cv::Scalar(0));
  for (int y = 0; y < disp16.rows; ++y) {
    const int16_t* d = disp16.ptr<int16_t>(y);
    float* o = depth.ptr<float>(y);
    for (int x = 0; x < disp16.cols; ++x)
      if (d[x] > 0) o[x] = static_cast<float>(fx * baseline_m * 16.0 / d[x]);
  }
  return depth;
}

bool isStereoPairDataset(const fs::path& dir) {
  std::error_code ec;
  if (fs::is_directory(dir / "left", ec) && fs::is_directory(dir / "right", ec)) return true;
  return !singleFile(dir, "left").empty() && !singleFile(dir, "right").empty();
}

namespace {

Dataset loadStereo(const fs::path& dir, const LoadOptions& opt) {
  const fs::path side = dir / "stereo.yaml";
  std::error_code ec;
  std::optional<LoadIntrinsics> k = opt.intrinsics;
  std::optional<double> baseline = opt.baseline_m;
  if (fs::exists(side, ec)) {
    const YamlCtx y{side};
    const YAML::Node root = readSideYaml(y);
    y.onlyKeys(root, {"fx", "fy", "cx", "cy", "baseline_m"}, "");
    LoadIntrinsics s;
    s.fx = positive(y, y.required(root, "fx", "fx"), "fx");
    s.fy = root["fy"] ? positive(y, root["fy"], "fy") : s.fx;
    s.cx = y.number(y.required(root, "cx", "cx"), "cx");
    s.cy = y.number(y.required(root, "cy", "cy"), "cy");
    if (!k) k = s;
    if (!baseline) baseline = positive(y, y.required(root, "baseline_m", "baseline_m"), "baseline_m");
  }
  if (!k || !baseline)
    throw DatasetError(side, 0, !k ? "fx" : "baseline_m",
                       "stereo calibration unknown: write stereo.yaml (fx, cx, cy, baseline_m) or pass --intrinsics "
                       "FX,FY,CX,CY and --baseline METRES");
  Dataset ds;
  ds.root = dir;
  ds.table = fs::exists(side, ec) ? side : dir;
  const std::string folder = fs::absolute(dir).lexically_normal().filename().string();
  ds.name = folder.empty() ? "stereo" : folder;
  std::vector<std::pair<std::string, std::string>> pairs;  // id, file name (left/right share it)
  if (fs::is_directory(dir / "left", ec)) {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir / "left", ec)) {
      const std::string n = e.path().filename().string();
      if (imageName(n)) names.push_back(n);
    }
    std::sort(names.begin(), names.end());
    for (const auto& n : names) {
      if (!fs::exists(dir / "right" / n, ec))
        throw DatasetError(dir / "right" / n, 0, "", "file does not exist (left/" + n + " has no partner)");
      std::string id = n.substr(0, n.rfind('.'));
      for (char& c : id)
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.')) c = '_';
      if (id.empty() || id[0] == '.') id = "p" + id;
      pairs.push_back({id, n});
    }
    if (pairs.empty()) throw DatasetError(dir / "left", 0, "", "no images in the folder");
  }
  const std::string l = singleFile(dir, "left"), r = singleFile(dir, "right");
  PinholeIntrinsics pk;
  pk.fx = k->fx;
  pk.fy = k->fy;
  pk.cx = k->cx;
  pk.cy = k->cy;
  const fs::path first = pairs.empty() ? dir / l : dir / "left" / pairs.front().second;
  ImageHeader h;
  try {
    h = probeImage(first);
  } catch (const DatasetError& e) {
    throw DatasetError(first, 0, e.field(), e.message());
  }
  pk.width = h.width;
  pk.height = h.height;
  ViewSpec v = ViewSpec::makePinhole("left", ViewKind::Rgbd, pk);
  v.depth.kind = DepthEncoding::Kind::Disparity16;
  v.depth.scale = 1.0 / 16.0;
  v.depth.baseline = *baseline;
  v.depth.focal = pk.fx;
  ds.views.push_back(v);
  ds.description =
      "rectified stereo pairs, depth by semi-global block matching (baseline " + std::to_string(*baseline) + " m)";
  if (pairs.empty()) {
    Snapshot s;
    s.id = "pair";
    s.set = kSetCurrent;
    s.views.push_back({l, r});
    ds.snapshots.push_back(s);
  } else {
    for (const auto& [id, n] : pairs) {
      Snapshot s;
      s.id = id;
      s.set = ds.name;
      s.views.push_back({"left/" + n, "right/" + n});
      ds.snapshots.push_back(s);
    }
  }
  return ds;
}

}  // namespace

Dataset loadStereoPairDataset(const fs::path& dir, const LoadOptions& opt) {
  return catchYaml(YamlCtx{dir / "stereo.yaml"}, [&] { return loadStereo(dir, opt); });
}

void checkStereoPairFiles(const Dataset& ds, const Snapshot& s) {
  const cv::Size want = ds.views.front().imageSize();
  for (const std::string& name : {s.views[0].image, s.views[0].depth}) {
    const fs::path p = resolveInside(ds.root, name, ds.table, 0, "image");
    ImageHeader h;
    try {
      h = probeImage(p);
    } catch (const DatasetError& e) {
      throw DatasetError(p, 0, e.field(), e.message());
    }
    if (h.width != want.width || h.height != want.height)
      throw DatasetError(p, 0, "size",
                         std::to_string(h.width) + " x " + std::to_string(h.height) + ", the pair's left image is " +
                             std::to_string(want.width) + " x " + std::to_string(want.height));
  }
}

std::vector<View> decodeStereoPair(const Dataset& ds, const Snapshot& s) {
  View v;
  v.spec = ds.views.front();
  const fs::path lp = resolveInside(ds.root, s.views[0].image, ds.table, 0, "image");
  const fs::path rp = resolveInside(ds.root, s.views[0].depth, ds.table, 0, "image");
  v.image = readImage(lp);
  const cv::Mat right = readImage(rp);
  if (v.image.size() != v.spec.imageSize()) throw DatasetError(lp, 0, "size", "image size changed since loading");
  if (right.size() != v.image.size()) throw DatasetError(rp, 0, "size", "right image size differs from the left");
  v.depth = stereoDepth(v.image, right, v.spec.depth.focal, v.spec.depth.baseline);
  return {v};
}

}  // namespace hl
