#include "import_fixtures.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "dataset/image_io.h"
#include "geometry/angles.h"
#include "sim/render.h"
#include "sim/views.h"
#include "sim/world.h"
#include "testing.h"
#include "util/yaml_util.h"

namespace hl::test {

namespace fs = std::filesystem;

std::map<std::string, std::pair<std::string, fs::file_time_type>> snapshotFiles(const fs::path& dir) {
  std::map<std::string, std::pair<std::string, fs::file_time_type>> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) out[e.path().string()] = {readText(e.path()), e.last_write_time()};
  return out;
}

void writePgm(const fs::path& p, const cv::Mat& img) {
  CV_Assert(img.channels() == 1 && (img.depth() == CV_8U || img.depth() == CV_16U));
  fs::create_directories(p.parent_path());
  std::ofstream f(p, std::ios::binary);
  f << "P5\n" << img.cols << " " << img.rows << "\n" << (img.depth() == CV_8U ? 255 : 65535) << "\n";
  for (int r = 0; r < img.rows; ++r)
    for (int c = 0; c < img.cols; ++c) {
      if (img.depth() == CV_8U) {
        f.put(static_cast<char>(img.at<uint8_t>(r, c)));
      } else {
        const uint16_t v = img.at<uint16_t>(r, c);
        f.put(static_cast<char>(v >> 8));
        f.put(static_cast<char>(v & 0xff));
      }
    }
}

fs::path writeBielefeldGrid(const fs::path& dir, int w, int h, const std::vector<std::string>& suffixes,
                            bool side_file) {
  fs::create_directories(dir);
  const World world = makeWorld("room-grid");
  const GridLayout g = *world.grid;
  ViewSpec spec = simPanoramaSpec(w, h);
  spec.depth.kind = DepthEncoding::Kind::None;
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      const Eigen::Vector2d xy = g.position({i, j});
      const View v = render(world, spec, Pose{.x = xy.x(), .y = xy.y(), .heading = 0.0}, {1, 1});
      cv::Mat grey;
      cv::cvtColor(v.image, grey, cv::COLOR_BGR2GRAY);
      writePgm(dir / (std::to_string(i) + "_" + std::to_string(j) + ".pgm"), grey);
      for (const auto& s : suffixes) {
        cv::Mat dim = grey / 2;  // a darker variant, as under other lighting
        writePgm(dir / ("cv_" + std::to_string(i) + "_" + std::to_string(j) + "_" + s + ".pgm"), dim);
      }
    }
  if (side_file)
    writeText(dir / "grid.yaml",
              "spacing_m: 0.3\norigin_m: [-1.35, -2.4]\nheading_deg: 0\n"
              "elevation: {top_deg: 30, bottom_deg: -30}\n");
  return dir;
}

Pose panStackPose(int x, int y) { return Pose{.x = -0.5 + 0.5 * x, .y = -0.5 + 0.5 * y, .heading = 0.0}; }

fs::path writePanStack(const fs::path& dir, const PanStackLayout& l) {
  fs::create_directories(dir);
  const World world = makeWorld("lab");
  const ViewSpec base = simRgbdSpec(l.w, l.h);
  const PinholeIntrinsics& k = base.pinhole;
  const double baseline = 0.1;
  for (int y = 0; y < l.ny; ++y)
    for (int x = 0; x < l.nx; ++x)
      for (double pan : l.pans_deg) {
        ViewSpec spec = base;
        spec.mount.pan = deg2rad(pan);
        const View v = render(world, spec, panStackPose(x, y), {1, 1});
        const std::string tag = std::to_string(x) + "_" + std::to_string(y) + "_" + formatNumber(pan);
        writePng(dir / ("img_" + tag + ".png"), v.image);
        DepthEncoding enc;
        if (l.disparity) {
          enc.kind = DepthEncoding::Kind::Disparity16;
          enc.scale = 1.0 / 16;
          enc.baseline = baseline;
          enc.focal = k.fx;
        } else {
          enc.kind = DepthEncoding::Kind::Depth16;
          enc.scale = 0.001;
        }
        writePng(dir / ("depth_" + tag + ".png"), encodeDepth(v.depth, enc));
      }
  std::string pans;
  for (double p : l.pans_deg) pans += (pans.empty() ? "" : ", ") + formatNumber(p);
  std::ostringstream y;
  y.precision(17);
  y << "image: img_{x}_{y}_{pan}.png\ndepth: depth_{x}_{y}_{pan}.png\npans_deg: [" << pans << "]\n"
    << "intrinsics: {width: " << k.width << ", height: " << k.height << ", fx: " << k.fx << ", fy: " << k.fy
    << ", cx: " << k.cx << ", cy: " << k.cy << "}\n";
  if (l.disparity)
    y << "depth_encoding: {encoding: disparity16, scale_px: 0.0625, baseline_m: " << baseline << ", focal_px: " << k.fx
      << "}\n";
  else
    y << "depth_encoding: {encoding: depth16, scale_m: 0.001}\n";
  y << "grid: {spacing_m: 0.5, origin_m: [-0.5, -0.5], heading_deg: 0}\nmount: {position_m: [0, 0, 0.4]}\n";
  writeText(dir / "panstack.yaml", y.str());
  return dir;
}

fs::path writeStereoPair(const fs::path& dir, int w, int h, double baseline, cv::Mat* true_depth, double* fx) {
  fs::create_directories(dir);
  const World world = makeWorld("lab");
  ViewSpec spec = simRgbdSpec(w, h);
  const Pose left{.x = -0.8, .y = 0.3, .heading = deg2rad(20)};
  Pose right = left;  // the right camera sits `baseline` to the robot's right (-y)
  right.x += baseline * std::sin(left.heading);
  right.y -= baseline * std::cos(left.heading);
  const View l = render(world, spec, left, {2, 1}), r = render(world, spec, right, {2, 1});
  cv::Mat lg, rg;
  cv::cvtColor(l.image, lg, cv::COLOR_BGR2GRAY);
  cv::cvtColor(r.image, rg, cv::COLOR_BGR2GRAY);
  writePng(dir / "left.png", lg);
  writePng(dir / "right.png", rg);
  const auto& k = spec.pinhole;
  std::ostringstream y;
  y.precision(17);
  y << "fx: " << k.fx << "\nfy: " << k.fy << "\ncx: " << k.cx << "\ncy: " << k.cy << "\nbaseline_m: " << baseline
    << "\n";
  writeText(dir / "stereo.yaml", y.str());
  if (true_depth) *true_depth = l.depth;
  if (fx) *fx = k.fx;
  return dir;
}

fs::path writeOmniFolder(const fs::path& dir, int size, const std::vector<Pose>& poses, int pano_w, int pano_h) {
  fs::create_directories(dir);
  const World world = makeWorld("lab");
  const ViewSpec spec = simOmniRawSpec(size);
  for (size_t i = 0; i < poses.size(); ++i)
    writePng(dir / ("raw_" + std::to_string(i) + ".png"), render(world, spec, poses[i], {2, 1}).image);
  std::ostringstream y;
  y.precision(17);
  y << "centre_px: [" << spec.omni.cx << ", " << spec.omni.cy << "]\nr_inner_px: " << spec.omni.r_inner
    << "\nr_outer_px: " << spec.omni.r_outer << "\nelevation_deg: [";
  for (size_t i = 0; i < spec.omni.elevation.coeffs.size(); ++i)
    y << (i ? ", " : "") << rad2deg(spec.omni.elevation.coeffs[i]);
  y << "]\npanorama: {width: " << pano_w << ", height: " << pano_h << "}\nmount: {position_m: [0, 0, 0.4]}\n";
  writeText(dir / "omni.yaml", y.str());
  return dir;
}

namespace {

cv::Mat noise(int w, int h, int type, int seed) {
  cv::Mat m(h, w, type);
  cv::RNG rng(static_cast<uint64_t>(seed));
  rng.fill(m, cv::RNG::UNIFORM, 1, type == CV_16UC1 ? 5000 : 255);
  return m;
}

}  // namespace

fs::path writeTum(const fs::path& dir, int frames) {
  fs::create_directories(dir / "rgb");
  fs::create_directories(dir / "depth");
  std::string rgb = "# color images\n# file: 'test'\n# timestamp filename\n", depth = rgb, gt, acc;
  gt = "# ground truth trajectory\n# timestamp tx ty tz qx qy qz qw\n";
  acc = "# accelerometer data\n# timestamp ax ay az\n";
  for (int i = 0; i < frames; ++i) {
    const double t = 100.0 + 0.1 * i;
    char ts[32], td[32];
    std::snprintf(ts, sizeof ts, "%.6f", t);
    std::snprintf(td, sizeof td, "%.6f", t + 0.005);
    writePng(dir / "rgb" / (std::string(ts) + ".png"), noise(16, 12, CV_8UC3, i));
    writePng(dir / "depth" / (std::string(td) + ".png"), noise(16, 12, CV_16UC1, i + 100));
    rgb += std::string(ts) + " rgb/" + ts + ".png\n";
    depth += std::string(td) + " depth/" + td + ".png\n";
    // Camera looking along world +X (optical z = world X, optical x = -Y, optical y = -Z), 1.5 m up.
    char line[256];
    std::snprintf(line, sizeof line, "%.4f %.4f 0.0 1.5 0.5 -0.5 0.5 -0.5\n", t + 0.002, 0.1 * i);
    gt += line;
    // Camera level but pitched down 10 deg: gravity reaction in optical axes (x right, y down, z forward).
    const double p = deg2rad(10.0), g = 9.81;
    std::snprintf(line, sizeof line, "%.4f %.6f %.6f %.6f\n", t - 0.003, 0.0, -g * std::cos(p), -g * std::sin(p));
    acc += line;
  }
  writeText(dir / "rgb.txt", rgb);
  writeText(dir / "depth.txt", depth);
  writeText(dir / "groundtruth.txt", gt);
  writeText(dir / "accelerometer.txt", acc);
  return dir;
}

fs::path writeEuroc(const fs::path& dir, int frames) {
  fs::create_directories(dir / "cam0" / "data");
  fs::create_directories(dir / "imu0");
  std::string cam = "#timestamp [ns],filename\n";
  std::string imu =
      "#timestamp [ns],w_x [rad s^-1],w_y [rad s^-1],w_z [rad s^-1],a_x [m s^-2],a_y [m s^-2],a_z [m s^-2]\n";
  const long long t0 = 1403636579758555392LL;
  for (int i = 0; i < frames; ++i) {
    const long long t = t0 + 50000000LL * i;
    writePng(dir / "cam0" / "data" / (std::to_string(t) + ".png"), noise(20, 10, CV_8UC1, i));
    cam += std::to_string(t) + "," + std::to_string(t) + ".png\n";
    // Robot rolled 5 deg (left side up); EuRoC axes: x up, y right, z forward -> a = (g cos r, -g sin r, 0)...
    const double r = deg2rad(5.0), g = 9.81;
    for (int k = -2; k <= 2; ++k) {
      char line[256];
      std::snprintf(line, sizeof line, "%lld,0.01,-0.02,0.0,%.6f,%.6f,%.6f\n", t + 5000000LL * k, g * std::cos(r),
                    -g * std::sin(r), 0.0);
      imu += line;
    }
  }
  writeText(dir / "cam0" / "data.csv", cam);
  writeText(dir / "imu0" / "data.csv", imu);
  writeText(dir / "cam0" / "sensor.yaml",
            "%YAML:1.0\nsensor_type: camera\nresolution: [20, 10]\ncamera_model: pinhole\n"
            "intrinsics: [15.0, 15.0, 9.5, 4.5] #fu, fv, cu, cv\n");
  return dir;
}

fs::path writeRgbdPoses(const fs::path& dir, int frames) {
  std::string poses;
  fs::create_directories(dir / "color");
  for (int i = 1; i <= frames; ++i) {
    writePng(dir / "color" / (std::to_string(i) + ".png"), noise(16, 12, CV_8UC3, i));
    writePgm(dir / "depth" / (std::to_string(i) + ".pgm"), noise(16, 12, CV_16UC1, i));
    poses += std::to_string(0.1 * i) + " 0 0 0 0 0 1\n";
  }
  fs::create_directories(dir);
  writeText(dir / "pose.txt", poses);
  writeText(dir / "camera.yaml", "intrinsics: {fx: 14, fy: 14, cx: 7.5, cy: 5.5}\ndepth_scale_m: 0.001\n");
  return dir;
}

}  // namespace hl::test
