#include "sim/render.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <vector>

#include <opencv2/core.hpp>

#include "jobs/parallel.h"
#include "sim/raycast.h"

namespace hl {

namespace {

constexpr double kFallbackPixelAngle = 0.003;  // rad, when a pixel has no valid neighbour ray

struct Frame {
  const World& world;
  const ViewSpec& spec;
  Eigen::Matrix3d robot_to_world;
  Eigen::Vector3d camera;  // world
  int n = 2;               // supersample
  std::vector<double> offsets;
};

using RayRow = std::vector<std::optional<Eigen::Vector3d>>;

void centreRays(const ViewSpec& spec, int row, RayRow& out) {
  for (size_t u = 0; u < out.size(); ++u) out[u] = spec.ray({static_cast<double>(u), static_cast<double>(row)});
}

// Angle one pixel spans, from the chords to neighbouring centre rays (used when there is
// one sample per pixel). Horizontally the smaller of left and right, so strip seams (where
// the next column belongs to another sub-image) do not count.
double pixelAngle(const RayRow& row, const RayRow& other, size_t u) {
  if (!row[u]) return kFallbackPixelAngle;
  const Eigen::Vector3d& c = *row[u];
  double h = -1.0;
  if (u > 0 && row[u - 1]) h = (c - *row[u - 1]).norm();
  if (u + 1 < row.size() && row[u + 1]) {
    const double r = (c - *row[u + 1]).norm();
    h = h < 0 ? r : std::min(h, r);
  }
  const double v = other[u] ? (c - *other[u]).norm() : -1.0;
  const double a = std::max(h, v);
  return a > 0 ? a : kFallbackPixelAngle;
}

// Angle between neighbouring samples of one pixel (n >= 2): the larger of the horizontal
// and vertical spacing, from the first pair of valid neighbours found.
double sampleAngle(const std::optional<Eigen::Vector3d>* rays, int n) {
  double h = -1.0, v = -1.0;
  for (int j = 0; j < n && (h < 0 || v < 0); ++j) {
    for (int i = 0; i < n && (h < 0 || v < 0); ++i) {
      const auto& a = rays[j * n + i];
      if (!a) continue;
      if (h < 0 && i + 1 < n && rays[j * n + i + 1]) h = (*a - *rays[j * n + i + 1]).norm();
      if (v < 0 && j + 1 < n && rays[(j + 1) * n + i]) v = (*a - *rays[(j + 1) * n + i]).norm();
    }
  }
  const double s = std::max(h, v);
  return s > 0 ? s : kFallbackPixelAngle / n;
}

constexpr int kMaxSupersample = 16;

void renderRow(const Frame& f, int row, cv::Mat& image, cv::Mat& depth) {
  const int width = image.cols;
  const auto uw = static_cast<size_t>(width);
  const bool centre_is_sample = f.n % 2 == 1;
  RayRow centre, neighbour;
  if (!centre_is_sample || f.n == 1) {  // odd n >= 3: the centre is one of the samples
    centre.resize(uw);
    centreRays(f.spec, row, centre);
  }
  if (f.n == 1) {
    neighbour.resize(uw);
    centreRays(f.spec, row + 1 < image.rows ? row + 1 : row - 1, neighbour);
  }
  auto* img = image.ptr<cv::Vec3b>(row);
  float* dep = depth.empty() ? nullptr : depth.ptr<float>(row);
  const int centre_index = (f.n / 2) * f.n + f.n / 2;
  const float inv_samples = 1.0f / static_cast<float>(f.n * f.n);
  std::optional<Eigen::Vector3d> rays[kMaxSupersample * kMaxSupersample];

  for (int u = 0; u < width; ++u) {
    const auto uu = static_cast<size_t>(u);
    for (int j = 0; j < f.n; ++j)
      for (int i = 0; i < f.n; ++i)
        rays[j * f.n + i] =
            f.spec.ray({u + f.offsets[static_cast<size_t>(i)], row + f.offsets[static_cast<size_t>(j)]});
    const double angle = f.n == 1 ? pixelAngle(centre, neighbour, uu) : sampleAngle(rays, f.n);
    cv::Vec3f sum(0, 0, 0);
    double centre_distance = 0.0;
    for (int k = 0; k < f.n * f.n; ++k) {
      if (!rays[k]) continue;  // outside the omni ring: black
      const TraceResult t = traceRay(f.world, f.camera, f.robot_to_world * *rays[k], angle);
      sum += t.colour;
      if (centre_is_sample && k == centre_index) centre_distance = t.distance;
    }
    sum *= inv_samples;
    img[u] =
        cv::Vec3b(cv::saturate_cast<uchar>(sum[0]), cv::saturate_cast<uchar>(sum[1]), cv::saturate_cast<uchar>(sum[2]));
    if (!dep) continue;
    dep[u] = 0.0f;
    const std::optional<Eigen::Vector3d>& c = centre_is_sample ? rays[centre_index] : centre[uu];
    if (!c) continue;
    if (!centre_is_sample) {
      const auto hit = castRay(f.world, f.camera, f.robot_to_world * *c);
      centre_distance = hit ? hit->distance : 0.0;
    }
    if (centre_distance <= 0) continue;
    // Convert range along the unit ray to the stored depth: ViewSpec::point(px, d) moves
    // d * L from the camera centre (L = 1 for range kinds, 1 / cos(off-axis) for pinholes).
    const auto p1 = f.spec.point(cv::Point2d(u, row), 1.0f);
    const double len = p1 ? (*p1 - f.spec.mount.position).norm() : 1.0;
    dep[u] = static_cast<float>(centre_distance / len);
  }
}

}  // namespace

View render(const World& w, const ViewSpec& spec, const Pose& pose, const RenderOptions& opt) {
  if (const std::string err = spec.check(); !err.empty()) throw std::invalid_argument("render: " + err);
  if (opt.supersample < 1 || opt.supersample > kMaxSupersample)
    throw std::invalid_argument("render: supersample must be 1..16");
  if (!std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.z) || !std::isfinite(pose.heading) ||
      !std::isfinite(pose.tilt.roll) || !std::isfinite(pose.tilt.pitch))
    throw std::invalid_argument("render: pose must be finite");

  Frame f{w, spec, pose.rotation(), pose.robotToWorld(spec.mount.position), opt.supersample, {}};
  for (int i = 0; i < f.n; ++i) f.offsets.push_back((i + 0.5) / f.n - 0.5);

  View v;
  v.spec = spec;
  const cv::Size size = spec.imageSize();
  v.image = cv::Mat(size, CV_8UC3, cv::Scalar::all(0));
  if (spec.has_depth()) v.depth = cv::Mat(size, CV_32FC1, cv::Scalar::all(0));
  parallelFor(size.height, opt.threads, [&](int row) { renderRow(f, row, v.image, v.depth); });
  return v;
}

}  // namespace hl
