#include "dataset/view_spec.h"

#include <cmath>
#include <sstream>

#include "geometry/angles.h"
#include "geometry/rotation.h"

namespace hl {

std::string toString(ViewKind k) {
  switch (k) {
    case ViewKind::Panorama: return "panorama";
    case ViewKind::StereoStrip: return "stereo-strip";
    case ViewKind::Rgbd: return "rgbd";
    case ViewKind::Mono: return "mono";
    case ViewKind::OmniRaw: return "omni-raw";
  }
  return "unknown";
}

std::optional<ViewKind> viewKindFromString(const std::string& s) {
  for (ViewKind k : {ViewKind::Panorama, ViewKind::StereoStrip, ViewKind::Rgbd, ViewKind::Mono, ViewKind::OmniRaw})
    if (toString(k) == s) return k;
  return std::nullopt;
}

double PinholeIntrinsics::hfov() const { return 2.0 * std::atan2(width / 2.0, fx); }

double ElevationModel::operator()(double t) const {
  double r = 0.0;  // Horner
  for (auto it = coeffs.rbegin(); it != coeffs.rend(); ++it) r = r * t + *it;
  return r;
}

ElevationModel ElevationModel::linear(double top, double bottom, int rows) {
  const double slope = (bottom - top) / rows;  // per row
  return ElevationModel{{top + 0.5 * slope, slope}};
}

int StereoStripModel::width() const {
  int w = 0;
  for (const auto& s : sub_images) w += s.width;
  return w;
}
int StereoStripModel::height() const { return sub_images.empty() ? 0 : sub_images.front().height; }

namespace {

Eigen::Matrix3d cameraToRobot(const CameraMount& m, double pan) {
  return rotZ(m.pan + pan) * rotY(m.tilt) * opticalToRobot();
}

bool inside(cv::Point2d px, cv::Size size) {
  return std::isfinite(px.x) && std::isfinite(px.y) && px.x >= -0.5 && px.y >= -0.5 && px.x < size.width - 0.5 &&
         px.y < size.height - 0.5;
}

// Sub-image index and column within it.
std::pair<int, double> locate(const StereoStripModel& s, double u) {
  double left = 0;
  for (size_t i = 0; i < s.sub_images.size(); ++i) {
    const double w = s.sub_images[i].width;
    if (u + 0.5 < left + w || i + 1 == s.sub_images.size()) return {static_cast<int>(i), u - left};
    left += w;
  }
  return {0, u};
}

Eigen::Vector3d pinholeRay(const PinholeIntrinsics& k, double u, double v) {
  return Eigen::Vector3d((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0);
}

}  // namespace

cv::Size ViewSpec::imageSize() const {
  switch (kind) {
    case ViewKind::Panorama: return {panorama.width, panorama.height};
    case ViewKind::StereoStrip: return {strip.width(), strip.height()};
    case ViewKind::Rgbd:
    case ViewKind::Mono: return {pinhole.width, pinhole.height};
    case ViewKind::OmniRaw: return {omni.width, omni.height};
  }
  return {};
}

int ViewSpec::subImageOf(double u) const { return kind == ViewKind::StereoStrip ? locate(strip, u).first : 0; }

std::optional<Eigen::Vector3d> ViewSpec::ray(cv::Point2d px) const {
  if (!inside(px, imageSize())) return std::nullopt;
  switch (kind) {
    case ViewKind::Panorama: {
      if (!panorama.elevation.defined()) return std::nullopt;
      const double step = kTwoPi / panorama.width;
      const double az = panorama.azimuth_left + (panorama.clockwise ? -1.0 : 1.0) * (px.x + 0.5) * step;
      const double el = panorama.elevation(px.y);
      const Eigen::Vector3d d(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
      return rotZ(mount.pan) * rotY(mount.tilt) * d;
    }
    case ViewKind::StereoStrip: {
      const auto [i, lu] = locate(strip, px.x);
      const auto& k = strip.sub_images[static_cast<size_t>(i)];
      return (cameraToRobot(mount, strip.pans[static_cast<size_t>(i)]) * pinholeRay(k, lu, px.y)).normalized();
    }
    case ViewKind::Rgbd:
    case ViewKind::Mono: return (cameraToRobot(mount, 0.0) * pinholeRay(pinhole, px.x, px.y)).normalized();
    case ViewKind::OmniRaw: {
      const double du = px.x - omni.cx, dv = px.y - omni.cy;
      const double r = std::hypot(du, dv);
      if (r < omni.r_inner || r > omni.r_outer || !omni.elevation.defined()) return std::nullopt;
      const double az = std::atan2(-du, -dv);
      const double el = omni.elevation(r);
      const Eigen::Vector3d d(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
      return rotZ(mount.pan) * rotY(mount.tilt) * d;
    }
  }
  return std::nullopt;
}

std::optional<double> ViewSpec::bearing(cv::Point2d px) const {
  if (kind == ViewKind::Panorama) {  // bearing needs no elevation model
    if (!inside(px, imageSize())) return std::nullopt;
    const double step = kTwoPi / panorama.width;
    return wrap(mount.pan + panorama.azimuth_left + (panorama.clockwise ? -1.0 : 1.0) * (px.x + 0.5) * step);
  }
  if (kind == ViewKind::OmniRaw) {
    const double du = px.x - omni.cx, dv = px.y - omni.cy;
    const double r = std::hypot(du, dv);
    if (!inside(px, imageSize()) || r < omni.r_inner || r > omni.r_outer) return std::nullopt;
    return wrap(mount.pan + std::atan2(-du, -dv));
  }
  const auto d = ray(px);
  if (!d) return std::nullopt;
  return std::atan2(d->y(), d->x());
}

std::optional<double> ViewSpec::elevation(cv::Point2d px) const {
  const auto d = ray(px);
  if (!d) return std::nullopt;
  return std::asin(std::clamp(d->z(), -1.0, 1.0));
}

std::optional<Eigen::Vector3d> ViewSpec::point(cv::Point2d px, float depth_m) const {
  if (!(depth_m > 0.0f) || !std::isfinite(depth_m)) return std::nullopt;
  if (kind == ViewKind::StereoStrip || kind == ViewKind::Rgbd || kind == ViewKind::Mono) {
    if (!inside(px, imageSize())) return std::nullopt;
    const PinholeIntrinsics* k = &pinhole;
    double pan = 0.0, u = px.x;
    if (kind == ViewKind::StereoStrip) {
      const auto [i, lu] = locate(strip, px.x);
      k = &strip.sub_images[static_cast<size_t>(i)];
      pan = strip.pans[static_cast<size_t>(i)];
      u = lu;
    }
    // Depth is along the optical axis.
    return mount.position + cameraToRobot(mount, pan) * (pinholeRay(*k, u, px.y) * double(depth_m));
  }
  const auto d = ray(px);  // panorama and omni-raw: range along the ray
  if (!d) return std::nullopt;
  return mount.position + *d * double(depth_m);
}

std::string ViewSpec::check() const {
  std::ostringstream err;
  const cv::Size s = imageSize();
  if (name.empty()) err << "view name is empty; ";
  if (s.width <= 0 || s.height <= 0) err << "image size must be positive; ";
  auto checkPinhole = [&](const PinholeIntrinsics& k, const std::string& what) {
    // A negative fy: image rows run upwards (ICL-NUIM); pixelRay and projection stay consistent.
    if (!(k.fx > 0) || !std::isfinite(k.fx) || !std::isfinite(k.fy) || k.fy == 0 || !std::isfinite(k.cx) ||
        !std::isfinite(k.cy))
      err << what << ": fx must be positive, fy non-zero and cx, cy finite; ";
    if (k.width <= 0 || k.height <= 0) err << what << ": width and height must be positive; ";
  };
  switch (kind) {
    case ViewKind::Panorama: break;
    case ViewKind::StereoStrip:
      if (strip.sub_images.empty()) err << "a stereo strip needs at least one sub-image; ";
      if (strip.pans.size() != strip.sub_images.size()) err << "one pan angle per sub-image is needed; ";
      for (size_t i = 0; i < strip.sub_images.size(); ++i) {
        checkPinhole(strip.sub_images[i], "sub-image " + std::to_string(i));
        if (strip.sub_images[i].height != strip.sub_images.front().height) err << "sub-images must share one height; ";
      }
      break;
    case ViewKind::Rgbd:
    case ViewKind::Mono: checkPinhole(pinhole, "intrinsics"); break;
    case ViewKind::OmniRaw:
      if (!(omni.r_inner >= 0) || !(omni.r_outer > omni.r_inner)) err << "need 0 <= r_inner < r_outer; ";
      break;
  }
  if (kind == ViewKind::Rgbd && !has_depth()) err << "an rgbd view needs a depth encoding; ";
  if (kind == ViewKind::StereoStrip && !has_depth()) err << "a stereo strip needs a depth encoding; ";
  if (kind == ViewKind::Mono && has_depth()) err << "a mono view has no depth; ";
  if (depth.kind == DepthEncoding::Kind::Depth16 && !(depth.scale > 0)) err << "depth scale must be positive; ";
  if (depth.kind == DepthEncoding::Kind::Disparity16 &&
      (!(depth.scale > 0) || !(depth.baseline > 0) || !(depth.focal > 0)))
    err << "disparity needs positive scale, baseline and focal; ";
  if (!mount.position.allFinite() || !std::isfinite(mount.pan) || !std::isfinite(mount.tilt))
    err << "mount must be finite; ";
  std::string r = err.str();
  if (r.size() >= 2) r.resize(r.size() - 2);
  return r;
}

ViewSpec ViewSpec::makePanorama(std::string name, int width, int height, ElevationModel elevation) {
  ViewSpec v;
  v.name = std::move(name);
  v.kind = ViewKind::Panorama;
  v.panorama.width = width;
  v.panorama.height = height;
  v.panorama.elevation = std::move(elevation);
  return v;
}

ViewSpec ViewSpec::makeStereoStrip(std::string name, PinholeIntrinsics sub, std::vector<double> pans) {
  ViewSpec v;
  v.name = std::move(name);
  v.kind = ViewKind::StereoStrip;
  v.strip.sub_images.assign(pans.size(), sub);
  v.strip.pans = std::move(pans);
  v.depth.kind = DepthEncoding::Kind::Depth16;
  return v;
}

ViewSpec ViewSpec::makePinhole(std::string name, ViewKind kind, PinholeIntrinsics intr) {
  ViewSpec v;
  v.name = std::move(name);
  v.kind = kind;
  v.pinhole = intr;
  if (kind == ViewKind::Rgbd) v.depth.kind = DepthEncoding::Kind::Depth16;
  return v;
}

PinholeIntrinsics pinholeFromFov(int width, int height, double hfov) {
  PinholeIntrinsics k;
  k.width = width;
  k.height = height;
  k.fx = k.fy = (width / 2.0) / std::tan(hfov / 2.0);
  k.cx = (width - 1) / 2.0;
  k.cy = (height - 1) / 2.0;
  return k;
}

std::vector<double> fangLyonsStripPans() {
  const double step = deg2rad(66.0 - 15.0);
  return {2 * step, step, 0.0, -step, -2 * step};
}

}  // namespace hl
