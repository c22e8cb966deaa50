#pragma once
// A dataset: view specs shared by all snapshots, the snapshots, and grid or route metadata.
// Images are not held here; loadViews() decodes one snapshot's images on demand.
//
//   hl::Dataset ds = hl::loadDataset("datasets/lab-stereo");       // any supported format
//   std::vector<hl::View> views = hl::loadViews(ds, ds.snapshots[0]);

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "dataset/snapshot.h"
#include "dataset/view_spec.h"

namespace hl {

// Largest grid a dataset may declare (2048 x 2048). Evaluation allocates per snapshot, not per
// declared cell; the limit catches typos such as [100000, 100000] before a walk or a plot spans them.
inline constexpr long long kMaxGridCells = 1LL << 22;

// "" when a grid of these sizes (2 or 3 axes) is within kMaxGridCells, else why not ("3000 x 3000
// cells is above the limit of 4194304 (2048 x 2048)"), for the error naming the field.
std::string gridSizeProblem(const std::vector<long long>& sizes);

struct GridLayout {
  Eigen::Vector2d origin{0, 0};   // m, world position of cell (0, 0)
  Eigen::Vector2d spacing{1, 1};  // m, between cells along X (i) and Y (j)
  int nx = 0, ny = 0;             // cells
  Eigen::Vector2d position(GridCell c) const { return origin + Eigen::Vector2d(c.i * spacing.x(), c.j * spacing.y()); }
};

// Sonar geometry: the axis angle of each transducer in the robot frame.
struct SonarConfig {
  std::array<double, kSonarCount> angles{};  // rad
  double half_beam = 0.0;                    // rad
  double max_range = 5.0;                    // m
  static SonarConfig pioneer3at();           // the 16 Pioneer 3-AT angles, 15 degree half beam
};

// The only IMU convention so far: p_level = Ry(pitch) * Rx(roll) * p_robot (geometry/rotation.h).
inline constexpr const char* kImuConventionRyRx = "ry-rx";

struct Dataset {
  std::filesystem::path root;   // folder the file names are relative to
  std::filesystem::path table;  // file the snapshots were read from (named in errors)
  std::string format;           // "native", "bob-grid", ...
  int format_version = 1;
  std::string name;
  std::string description;
  std::string imu_convention = kImuConventionRyRx;
  std::vector<ViewSpec> views;
  SonarConfig sonar = SonarConfig::pioneer3at();
  std::optional<GridLayout> grid;
  std::vector<Snapshot> snapshots;
  // What loadDataset found odd but a real recording may do (checkConsistency); info prints
  // them, the other commands repeat them on stderr, the GUI shows them.
  std::vector<std::string> warnings;

  const Snapshot* find(const std::string& id) const;
  int viewIndex(const std::string& name) const;  // -1 if absent
  std::vector<std::string> sets() const;         // distinct set names in order of appearance
};

}  // namespace hl
