#pragma once
// Recordings in the importers' layouts, written by the tests themselves: rendered with the
// simulator where the content matters (Bielefeld grid, pan stacks, stereo, omni) and
// synthetic otherwise (TUM, EuRoC, RGB-D poses).
//
//   auto dir = hl::test::writeBielefeldGrid(tmp.path() / "grid", 72, 12);   // 10 x 17 PGMs of room-grid

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "dataset/dataset.h"
#include "geometry/pose.h"

namespace hl::test {

// Every file under `dir` with its bytes and modification time (to check loaders never write).
std::map<std::string, std::pair<std::string, std::filesystem::file_time_type>> snapshotFiles(
    const std::filesystem::path& dir);

// Writes a binary PGM (8- or 16-bit; 16-bit big-endian as the format says).
void writePgm(const std::filesystem::path& p, const cv::Mat& img);

// room-grid's full 10 x 17 grid at 0.3 m as <i>_<j>.pgm grey panoramas (w x h, no depth), plus
// cv_<i>_<j>_<suffix>.pgm for each suffix. With `side_file`, grid.yaml gives spacing and origin.
std::filesystem::path writeBielefeldGrid(const std::filesystem::path& dir, int w, int h,
                                         const std::vector<std::string>& suffixes = {}, bool side_file = true);

// A pan stack: nx x ny cells at 0.5 m in "lab", at pans {60, 0, -60} deg, rgbd views w x h,
// img_{x}_{y}_{pan}.png and depth_{x}_{y}_{pan}.png (mm), panstack.yaml.
struct PanStackLayout {
  int nx = 2, ny = 2, w = 48, h = 36;
  std::vector<double> pans_deg = {60, 0, -60};
  bool disparity = false;  // write disparity16 (1/16 px, baseline 0.1 m) instead of depth16
};
std::filesystem::path writePanStack(const std::filesystem::path& dir, const PanStackLayout& layout = {});
Pose panStackPose(int x, int y);  // the pose of cell (x, y)

// A rectified stereo pair rendered in "lab": left and right pinhole views (w x h) offset by
// `baseline` along the robot's -y axis; also returns the true depth of the left view.
std::filesystem::path writeStereoPair(const std::filesystem::path& dir, int w, int h, double baseline,
                                      cv::Mat* true_depth, double* fx);

// Raw catadioptric images (size x size) of "lab" at `poses`, with omni.yaml for simOmniRawSpec.
std::filesystem::path writeOmniFolder(const std::filesystem::path& dir, int size, const std::vector<Pose>& poses,
                                      int pano_w, int pano_h);

// Small synthetic sequences (images of noise; the metadata is what is tested).
std::filesystem::path writeTum(const std::filesystem::path& dir, int frames);
std::filesystem::path writeEuroc(const std::filesystem::path& dir, int frames);
std::filesystem::path writeRgbdPoses(const std::filesystem::path& dir, int frames);

}  // namespace hl::test
