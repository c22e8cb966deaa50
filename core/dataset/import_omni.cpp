#include "dataset/import_omni.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "dataset/image_io.h"
#include "dataset/import_registry.h"
#include "dataset/import_side_yaml.h"
#include "geometry/angles.h"
#include "util/errors.h"

namespace hl {

namespace fs = std::filesystem;

namespace {

constexpr const char* kOmniSide = "omni.yaml";

// Radius in [r_inner, r_outer] where the (monotonic) elevation equals `el`.
double radiusOf(const OmniRawModel& m, double el, bool rising) {
  double lo = m.r_inner, hi = m.r_outer;
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    if ((m.elevation(mid) < el) == rising)
      lo = mid;
    else
      hi = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

PanoramaModel omniPanoramaModel(const OmniRawModel& m, int width, int height) {
  if (!m.elevation.defined()) throw std::invalid_argument("the omni view has no elevation polynomial");
  if (!(m.r_outer > m.r_inner) || !(m.r_inner >= 0)) throw std::invalid_argument("need 0 <= r_inner < r_outer");
  // Monotonic over the ring (sampled), so that each elevation has one radius.
  const double e0 = m.elevation(m.r_inner), e1 = m.elevation(m.r_outer);
  const bool rising = e1 > e0;
  double prev = e0;
  for (int k = 1; k <= 256; ++k) {
    const double e = m.elevation(m.r_inner + (m.r_outer - m.r_inner) * k / 256.0);
    if (!std::isfinite(e) || (rising ? e <= prev : e >= prev) || std::abs(e) > kPi / 2)
      throw std::invalid_argument(
          "the elevation polynomial must be finite, within +-90 degrees and monotonic over the ring");
    prev = e;
  }
  PanoramaModel p;
  p.width = width > 0 ? width : std::max(8, static_cast<int>(std::lround(kTwoPi * m.r_outer / 8.0)) * 8);
  p.height = height > 0 ? height : std::max(1, static_cast<int>(std::lround(m.r_outer - m.r_inner)));
  if (p.width > 16384 || p.height > 16384) throw std::invalid_argument("the panorama would exceed 16384 pixels a side");
  p.azimuth_left = kPi;
  p.clockwise = true;
  p.elevation = ElevationModel::linear(std::max(e0, e1), std::min(e0, e1), p.height);
  return p;
}

cv::Mat unwrapOmni(const cv::Mat& raw, const OmniRawModel& m, const PanoramaModel& p) {
  const bool rising = m.elevation(m.r_outer) > m.elevation(m.r_inner);
  cv::Mat mx(p.height, p.width, CV_32FC1), my(p.height, p.width, CV_32FC1);
  std::vector<double> s(static_cast<size_t>(p.width)), c(static_cast<size_t>(p.width));
  for (int u = 0; u < p.width; ++u) {
    const double az = p.azimuth_left - (u + 0.5) * kTwoPi / p.width;
    s[static_cast<size_t>(u)] = std::sin(az);
    c[static_cast<size_t>(u)] = std::cos(az);
  }
  for (int v = 0; v < p.height; ++v) {
    const double r = radiusOf(m, p.elevation(v), rising);
    float* px = mx.ptr<float>(v);
    float* py = my.ptr<float>(v);
    for (int u = 0; u < p.width; ++u) {  // OmniRawModel: bearing = atan2(-(x - cx), -(y - cy))
      px[u] = static_cast<float>(m.cx - r * s[static_cast<size_t>(u)]);
      py[u] = static_cast<float>(m.cy - r * c[static_cast<size_t>(u)]);
    }
  }
  cv::Mat out;
  cv::remap(raw, out, mx, my, cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar::all(0));
  return out;
}

bool isOmniDataset(const fs::path& dir) {
  std::error_code ec;
  return fs::is_regular_file(dir / kOmniSide, ec);
}

namespace {

Dataset loadOmni(const fs::path& dir, const LoadOptions&) {
  const fs::path side = dir / kOmniSide;
  const YamlCtx y{side};
  const YAML::Node root = readSideYaml(y);
  y.onlyKeys(root, {"centre_px", "r_inner_px", "r_outer_px", "elevation_deg", "mount", "panorama"}, "");
  if (const YAML::Node m = root["mount"]) y.onlyKeys(m, {"position_m"}, "mount");
  if (const YAML::Node p = root["panorama"]) y.onlyKeys(p, {"width", "height"}, "panorama");
  std::vector<std::string> files;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string n = e.path().filename().string();
    const auto dot = n.rfind('.');
    if (dot == std::string::npos || n[0] == '.') continue;
    const std::string ext = n.substr(dot);
    if (ext == ".png" || ext == ".pgm" || ext == ".jpg" || ext == ".jpeg") files.push_back(n);
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) throw DatasetError(dir, 0, "", "no raw images (.png, .pgm, .jpg) beside omni.yaml");
  ImageHeader h;
  try {
    h = probeImage(dir / files.front());
  } catch (const DatasetError& e) {
    throw DatasetError(dir / files.front(), 0, e.field(), e.message());
  }
  ViewSpec omni;
  omni.name = "omni";
  omni.kind = ViewKind::OmniRaw;
  omni.omni.width = h.width;
  omni.omni.height = h.height;
  const auto c = y.numbers(y.required(root, "centre_px", "centre_px"), "centre_px", 2, 2);
  omni.omni.cx = c[0];
  omni.omni.cy = c[1];
  omni.omni.r_inner = y.number(y.required(root, "r_inner_px", "r_inner_px"), "r_inner_px");
  omni.omni.r_outer = positive(y, y.required(root, "r_outer_px", "r_outer_px"), "r_outer_px");
  if (!(omni.omni.r_inner >= 0) || !(omni.omni.r_outer > omni.omni.r_inner))
    y.fail(root["r_inner_px"], "r_inner_px", "need 0 <= r_inner_px < r_outer_px");
  if (omni.omni.r_outer > 4.0 * std::max(h.width, h.height))
    y.fail(root["r_outer_px"], "r_outer_px", "far outside the image");
  auto coeffs = y.numbers(y.required(root, "elevation_deg", "elevation_deg"), "elevation_deg", 1, 12);
  for (double& v : coeffs) v = deg2rad(v);
  omni.omni.elevation.coeffs = coeffs;
  if (const YAML::Node m = root["mount"]; m && m.IsMap() && m["position_m"]) {
    const auto p = y.numbers(m["position_m"], "mount.position_m", 3, 3);
    omni.mount.position = {p[0], p[1], p[2]};
  }
  int pw = 0, ph = 0;
  if (const YAML::Node p = root["panorama"]) {
    pw = y.integer(y.required(p, "width", "panorama.width"), "panorama.width", 8, 16384);
    ph = y.integer(y.required(p, "height", "panorama.height"), "panorama.height", 1, 16384);
  }
  ViewSpec pano;
  pano.name = "pano";
  pano.kind = ViewKind::Panorama;
  pano.mount = omni.mount;
  try {
    pano.panorama = omniPanoramaModel(omni.omni, pw, ph);
  } catch (const std::invalid_argument& e) {
    y.fail(root["elevation_deg"], "elevation_deg", e.what());
  }
  Dataset ds;
  ds.root = dir;
  ds.table = side;
  const std::string folder = fs::absolute(dir).lexically_normal().filename().string();
  ds.name = folder.empty() ? "omni" : folder;
  ds.description = "raw catadioptric images, unwrapped to panoramas on loading";
  ds.views = {omni, pano};
  for (const auto& f : files) {
    Snapshot s;
    s.id = f.substr(0, f.rfind('.'));
    for (char& ch : s.id)
      if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '-' || ch == '_' || ch == '.')) ch = '_';
    for (const auto& other : ds.snapshots)
      if (other.id == s.id) throw DatasetError(dir / f, 0, "", "two images share the name stem '" + s.id + "'");
    s.set = kSetCurrent;
    s.views = {{f, ""}, {f, ""}};
    ds.snapshots.push_back(std::move(s));
  }
  return ds;
}

}  // namespace

Dataset loadOmniDataset(const fs::path& dir, const LoadOptions& opt) {
  return catchYaml(YamlCtx{dir / kOmniSide}, [&] { return loadOmni(dir, opt); });
}

void checkOmniFiles(const Dataset& ds, const Snapshot& s) { checkPlainView(ds, s, 0); }

std::vector<View> decodeOmni(const Dataset& ds, const Snapshot& s) {
  View raw = loadPlainView(ds, s, 0);
  View pano;
  pano.spec = ds.views[1];
  pano.image = unwrapOmni(raw.image, raw.spec.omni, pano.spec.panorama);
  return {raw, pano};
}

}  // namespace hl
