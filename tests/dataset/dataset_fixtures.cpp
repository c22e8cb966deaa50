#include "dataset_fixtures.h"

#include <opencv2/core.hpp>

#include "dataset/native_format.h"
#include "geometry/angles.h"

namespace hl::test {

Dataset smallDatasetMeta() {
  Dataset meta;
  meta.name = "small";
  meta.description = "test fixture";
  meta.views.push_back(ViewSpec::makePanorama("pano", 72, 15, ElevationModel::linear(deg2rad(20), deg2rad(-20), 15)));
  meta.views.back().depth.kind = DepthEncoding::Kind::Depth16;
  meta.views.push_back(ViewSpec::makeStereoStrip("strip", pinholeFromFov(16, 12, deg2rad(66)), fangLyonsStripPans()));
  meta.views.back().mount.position = {0.1, 0, 0.4};
  meta.views.push_back(ViewSpec::makePinhole("cam", ViewKind::Rgbd, pinholeFromFov(20, 10, deg2rad(60))));
  meta.views.push_back(ViewSpec::makePinhole("mono", ViewKind::Mono, pinholeFromFov(8, 6, deg2rad(90))));
  GridLayout g;
  g.nx = 2;
  g.ny = 2;
  g.spacing = {0.5, 0.5};
  g.origin = {0, -0.75};  // cells (0, 1) and (1, 1) where writeSmallDataset's home and s1 stand
  meta.grid = g;
  return meta;
}

std::filesystem::path writeSmallDataset(const std::filesystem::path& dir) {
  const Dataset meta = smallDatasetMeta();
  const auto out = dir / "ds";
  NativeWriter w(out, meta);
  for (int k = 0; k < 3; ++k) {
    Snapshot s;
    s.id = k == 0 ? "home" : "s" + std::to_string(k);
    s.set = k == 0 ? "home" : k == 1 ? "current" : "route-a";
    Pose p;
    p.x = 0.5 * k;
    p.y = -0.25 * k;
    p.heading = deg2rad(10.0 * k);
    p.tilt = {deg2rad(k == 0 ? 20.0 : 0.0), 0.0};
    s.ground_truth = p;
    s.imu = Tilt{deg2rad(1.0 * k), deg2rad(-0.5 * k)};
    s.compass = deg2rad(5.0 * k);
    if (k != 2) {
      SonarRanges r{};
      for (int i = 0; i < kSonarCount; ++i) r[static_cast<size_t>(i)] = 0.5 + 0.1 * i;
      s.sonar = r;
    }
    s.timestamp = 1.25 * k;
    if (k < 2) s.cell = GridCell{k, 1};
    std::vector<View> views;
    for (const auto& spec : meta.views) {
      View v;
      v.spec = spec;
      v.image = cv::Mat(spec.imageSize(), CV_8UC3);
      cv::randu(v.image, 0, 255);
      if (spec.has_depth()) {
        v.depth = cv::Mat(spec.imageSize(), CV_32FC1, cv::Scalar(1.0f + 0.5f * static_cast<float>(k)));
        v.depth.at<float>(0, 0) = 0.0f;  // a pixel without reading
      }
      views.push_back(v);
    }
    w.add(s, views);
  }
  w.commit();
  return out;
}

}  // namespace hl::test
