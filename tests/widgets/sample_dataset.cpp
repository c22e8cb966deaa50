#include "sample_dataset.h"

#include "dataset/native_format.h"
#include "geometry/angles.h"

namespace hl::test {

Dataset sampleMeta() {
  Dataset meta;
  meta.name = "sample-lab";
  meta.description = "written by widgets_test";
  GridLayout grid;
  grid.spacing = {0.5, 0.5};
  grid.nx = 4;
  grid.ny = 8;
  meta.grid = grid;
  ViewSpec pano = ViewSpec::makePanorama("pano", kPanoWidth, kPanoHeight, ElevationModel::linear(0.35, -0.35, 16));
  meta.views.push_back(pano);
  ViewSpec strip = ViewSpec::makeStereoStrip("strip", pinholeFromFov(24, 18, deg2rad(66)), fangLyonsStripPans());
  strip.depth.kind = DepthEncoding::Kind::Depth16;
  strip.depth.scale = 0.001;
  meta.views.push_back(strip);
  return meta;
}

std::vector<View> sampleViews(const Dataset& meta, int k) {
  std::vector<View> out;
  for (const ViewSpec& spec : meta.views) {
    View v;
    v.spec = spec;
    const cv::Size s = spec.imageSize();
    if (spec.kind == ViewKind::Panorama) {
      v.image = cv::Mat(s, CV_8UC3);
      for (int r = 0; r < s.height; ++r)
        for (int c = 0; c < s.width; ++c)
          v.image.at<cv::Vec3b>(r, c) =
              cv::Vec3b(static_cast<uchar>(3 * c), static_cast<uchar>(10 * r), static_cast<uchar>(40 * k));
    } else {
      v.image = cv::Mat(s, CV_8UC1);
      for (int r = 0; r < s.height; ++r)
        for (int c = 0; c < s.width; ++c) v.image.at<uchar>(r, c) = static_cast<uchar>((c * 2 + r + 50 * k) % 256);
      v.depth = cv::Mat(s, CV_32FC1);
      for (int r = 0; r < s.height; ++r)
        for (int c = 0; c < s.width; ++c) v.depth.at<float>(r, c) = r < 3 ? 0.0f : 1.0f + 0.05f * static_cast<float>(c);
    }
    out.push_back(v);
  }
  return out;
}

Snapshot sampleSnapshot(int k) {
  Snapshot s;
  s.id = "s" + std::to_string(k);
  s.set = k == 0 ? kSetHome : kSetCurrent;
  Pose gt;
  gt.x = 0.5 * k;
  gt.y = 1.0 * k;  // at its cell (k, 2k): Dataset::warnings stays empty
  gt.heading = deg2rad(10.0 * k);
  s.ground_truth = gt;
  if (k != 1) {
    s.timestamp = 100.0 + k;
    s.cell = GridCell{k, 2 * k};
  }
  if (k == 0) {
    s.imu = Tilt{deg2rad(2.5), deg2rad(-1.5)};
    s.compass = deg2rad(30.0);
    SonarRanges r{};
    for (int i = 0; i < kSonarCount; ++i) r[static_cast<size_t>(i)] = 0.5 + 0.25 * i;
    s.sonar = r;
  }
  return s;
}

std::filesystem::path writeSampleDataset(const std::filesystem::path& dest, int snapshots) {
  const Dataset meta = sampleMeta();
  NativeWriter w(dest, meta);
  for (int k = 0; k < snapshots; ++k) w.add(sampleSnapshot(k), sampleViews(meta, k));
  w.commit();
  return dest;
}

}  // namespace hl::test
