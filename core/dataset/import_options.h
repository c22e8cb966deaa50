#pragma once
// Options of loadDataset that importers need when a recording does not say everything
// itself (COLMAP style: a plain struct, each field with its default and a comment, and a
// check()). Side files in the dataset folder give the same facts; an option set here wins.
//
//   hl::LoadOptions o;
//   o.format = "bielefeld";
//   o.spacing_m = 0.3;
//   hl::Dataset ds = hl::loadDataset("vardy/original", o);

#include <optional>
#include <string>

namespace hl {

struct LoadIntrinsics {
  double fx = 0, fy = 0, cx = 0, cy = 0;  // px
};

struct LoadOptions {
  std::string format = "auto";               // "auto" detects; else one of datasetFormats()
  std::optional<double> spacing_m;           // bielefeld: grid cell spacing (else grid.yaml)
  std::optional<LoadIntrinsics> intrinsics;  // rgbd-poses, tum-rgbd, stereo-pair (else camera.yaml/stereo.yaml)
  std::optional<double> depth_scale_m;       // rgbd-poses, tum-rgbd: metres per depth unit
  std::optional<double> baseline_m;          // stereo-pair: distance between the cameras
  double max_time_gap_s = 0.02;              // tum-rgbd, euroc: largest gap when associating by time
  std::string imu_axes;                      // tum-rgbd, euroc: sensor axes giving robot x,y,z, e.g. "z,-x,-y"
  // Sensors taken from ground truth, for recordings without them whose views share a known
  // orientation (grid databases): each snapshot with ground truth gets its true roll and
  // pitch as IMU, or its true heading as compass.
  bool imu_from_truth = false;
  bool compass_from_truth = false;
  // Every snapshot's panoramas turned by a random whole number of columns at load, its true
  // heading and compass turned with them (the IMU is kept: a turn about the vertical on level
  // ground), so that a database's shared heading helps no method (docs/evaluation.md).
  bool rotate_views = false;
  unsigned long long rotate_seed = 1;  // of those turns: snapshot k draws from hashCombine(seed, k)
  bool ignore_compass = false;  // drop every compass reading (a compass method then has none)

  // Empty if consistent, otherwise what is wrong (naming the option).
  std::string check() const;
};

}  // namespace hl
