#pragma once
// TUM RGB-D sequences: rgb.txt and depth.txt ("timestamp filename", '#' comments),
// optional groundtruth.txt ("timestamp tx ty tz qx qy qz qw", motion-capture world, Z up)
// and accelerometer.txt ("timestamp ax ay az", Kinect camera axes). Every rgb frame is paired
// with the nearest depth frame (and ground-truth pose, and the mean acceleration) within
// LoadOptions::max_time_gap_s (0.02 s); rgb frames without a depth frame that close are
// left out, as TUM's associate.py does (the description says how many). Depth: 16-bit PNG,
// 5000 units per metre. Intrinsics from camera.yaml (as for rgbd-poses) or --intrinsics,
// default TUM's ROS default 525, 525, 319.5, 239.5. Roll and pitch per import_imu.h, axes
// "z,-x,-y" unless --imu-axes. Ids are the rgb timestamps as written; one route set named
// after the folder.
//
//   hl::Dataset ds = hl::loadDataset("rgbd_dataset_freiburg1_xyz");

#include <filesystem>
#include <string>
#include <vector>

#include "dataset/dataset.h"
#include "dataset/import_options.h"

namespace hl {

struct TimedFile {
  int line = 0;
  double t = 0;
  std::string t_text;
  std::string file;
};

// Sorted by time; duplicate timestamps are an error.
std::vector<TimedFile> parseTumFileList(const std::string& text, const std::filesystem::path& file);

// Index of the entry nearest to t within gap, or -1 (entries sorted by time).
template <class T>
long nearestInTime(const std::vector<T>& v, double t, double gap);

bool isTumDataset(const std::filesystem::path& dir);
Dataset loadTumDataset(const std::filesystem::path& dir, const LoadOptions& options);

}  // namespace hl
