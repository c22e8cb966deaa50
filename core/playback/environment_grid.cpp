#include <algorithm>
#include <limits>
#include <stdexcept>

#include "dataset/load.h"
#include "playback/environment.h"
#include "util/errors.h"

namespace hl {

namespace {

constexpr double kCellMark = 0.03;  // m, half size of the cross marking each cell on the map

std::filesystem::path errorFile(const Dataset& ds) { return ds.table.empty() ? ds.root : ds.table; }

}  // namespace

GridEnvironment::GridEnvironment(const Dataset& ds, int view) : ds_(ds), view_(view) {
  if (view < 0 || static_cast<size_t>(view) >= ds.views.size())
    throw std::invalid_argument("GridEnvironment: view index " + std::to_string(view) + " outside the " +
                                std::to_string(ds.views.size()) + " views of dataset " + ds.root.string());
  if (!ds.grid) throw DatasetError(errorFile(ds), 0, "layout", "dataset " + ds.name + " is not a grid database");
  for (const Snapshot& s : ds.snapshots)
    if (s.cell && s.ground_truth) cells_.push_back(&s);
  if (cells_.empty())
    throw DatasetError(errorFile(ds), 0, "snapshots",
                       "dataset " + ds.name + " has no grid snapshot with a cell and a ground-truth pose");
}

const Snapshot& GridEnvironment::nearest(const Eigen::Vector2d& p) const {
  const Snapshot* best = cells_.front();
  double best_d = std::numeric_limits<double>::infinity();
  for (const Snapshot* s : cells_) {
    const double d = (Eigen::Vector2d(s->ground_truth->x, s->ground_truth->y) - p).squaredNorm();
    if (d < best_d) {
      best_d = d;
      best = s;
    }
  }
  return *best;
}

Observation GridEnvironment::observeSnapshot(const Snapshot& s) const {
  Observation o;
  o.view = loadViews(ds_, s)[static_cast<size_t>(view_)];
  o.imu = s.imu;
  o.compass = s.compass;
  o.sonar = s.sonar;
  o.source = s.id;
  if (s.ground_truth) o.view_pose = *s.ground_truth;
  return o;
}

Observation GridEnvironment::observe(const Pose& true_pose, Rng&) const {
  return observeSnapshot(nearest({true_pose.x, true_pose.y}));
}

std::optional<SonarRanges> GridEnvironment::sonar(const Pose& true_pose, Rng&) const {
  return nearest({true_pose.x, true_pose.y}).sonar;
}

MoveResult GridEnvironment::move(const Pose& from, const Pose& to) const {
  MoveResult r;
  r.pose = to;
  const Eigen::AlignedBox2d box = extent();
  const Eigen::Vector2d a(from.x, from.y), b(to.x, to.y);
  if (box.contains(b)) return r;
  // Liang-Barsky: the largest t in [0, 1] with a + t (b - a) inside the box.
  double t_hi = 1.0;
  const Eigen::Vector2d d = b - a;
  for (int k = 0; k < 2; ++k) {
    if (d[k] > 0 && b[k] > box.max()[k]) t_hi = std::min(t_hi, (box.max()[k] - a[k]) / d[k]);
    if (d[k] < 0 && b[k] < box.min()[k]) t_hi = std::min(t_hi, (box.min()[k] - a[k]) / d[k]);
  }
  const Eigen::Vector2d p = (a + std::max(0.0, t_hi) * d).cwiseMax(box.min()).cwiseMin(box.max());
  r.pose.x = p.x();
  r.pose.y = p.y();
  r.left_area = true;
  return r;
}

Eigen::AlignedBox2d GridEnvironment::extent() const {
  Eigen::AlignedBox2d box;
  for (const Snapshot* s : cells_) box.extend(Eigen::Vector2d(s->ground_truth->x, s->ground_truth->y));
  const Eigen::Vector2d half = 0.5 * ds_.grid->spacing.cwiseAbs();
  box.extend(box.min() - half);
  box.extend(box.max() + half);
  return box;
}

std::vector<MapSegment> GridEnvironment::map() const {
  const Eigen::AlignedBox2d box = extent();
  const Eigen::Vector2d lo = box.min(), hi = box.max();
  std::vector<MapSegment> m = {
      {lo, {hi.x(), lo.y()}}, {{hi.x(), lo.y()}, hi}, {hi, {lo.x(), hi.y()}}, {{lo.x(), hi.y()}, lo}};
  for (const Snapshot* s : cells_) {
    const Eigen::Vector2d c(s->ground_truth->x, s->ground_truth->y);
    m.push_back({c - Eigen::Vector2d(kCellMark, 0), c + Eigen::Vector2d(kCellMark, 0)});
    m.push_back({c - Eigen::Vector2d(0, kCellMark), c + Eigen::Vector2d(0, kCellMark)});
  }
  return m;
}

std::string GridEnvironment::describe() const {
  return "dataset " + (ds_.name.empty() ? ds_.root.filename().string() : ds_.name);
}

}  // namespace hl
