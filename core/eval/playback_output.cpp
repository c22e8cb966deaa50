#include "eval/playback_output.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "eval/experiment_output.h"
#include "eval/plots.h"
#include "eval/result_json.h"
#include "geometry/angles.h"
#include "util/csv.h"
#include "util/number_format.h"
#include "util/svg.h"

namespace hl {

namespace {

using Json = nlohmann::ordered_json;

std::string deg(double rad) { return formatFixed(rad2deg(rad), 3); }
std::string metres(double m) { return formatFixed(m, 4); }
std::string ms(double seconds) { return formatFixed(seconds * 1e3, 3); }
std::string optional(const std::optional<double>& v, std::string (*f)(double)) { return v ? f(*v) : ""; }

double meanMs(const PlaybackRun& run, double PlaybackStep::*field) {
  if (run.steps.empty()) return 0.0;
  double sum = 0;
  for (const auto& s : run.steps) sum += s.*field;
  return sum / static_cast<double>(run.steps.size()) * 1e3;
}

// Liang-Barsky clipping of segment ab to the box; false when nothing is left.
bool clip(Eigen::Vector2d& a, Eigen::Vector2d& b, const Eigen::AlignedBox2d& box) {
  double t0 = 0, t1 = 1;
  const Eigen::Vector2d d = b - a;
  for (int k = 0; k < 2; ++k) {
    const double p[2] = {-d[k], d[k]}, q[2] = {a[k] - box.min()[k], box.max()[k] - a[k]};
    for (int s = 0; s < 2; ++s) {
      if (p[s] == 0) {
        if (q[s] < 0) return false;
        continue;
      }
      const double t = q[s] / p[s];
      if (p[s] < 0)
        t0 = std::max(t0, t);
      else
        t1 = std::min(t1, t);
    }
  }
  if (t0 > t1) return false;
  const Eigen::Vector2d a0 = a;
  a = a0 + t0 * d;
  b = a0 + t1 * d;
  return true;
}

}  // namespace

std::string trajectoryCsv(const PlaybackRun& run) {
  std::ostringstream o;
  o << "step,x_m,y_m,heading_deg,odom_x_m,odom_y_m,odom_heading_deg,source,status,used,matches,direction_deg,"
       "distance_m,relative_distance,heading_change_deg,rotate_deg,drive_m,travel_deg,collided,error_m,extract_ms,"
       "match_ms,track_ms,method_ms,step_ms,sonar_m\n";
  for (const PlaybackStep& s : run.steps) {
    const HomingVector& v = s.vector;
    std::string sonar;
    if (s.sonar)
      for (size_t k = 0; k < s.sonar->size(); ++k) sonar += (k ? ";" : "") + formatFixed((*s.sonar)[k], 3);
    o << s.step << "," << metres(s.pose.x) << "," << metres(s.pose.y) << "," << deg(s.pose.heading) << ","
      << metres(s.odometry.x) << "," << metres(s.odometry.y) << "," << deg(s.odometry.heading) << ","
      << csvEscape(s.source) << "," << toString(v.status) << "," << v.used << "," << s.matches << ","
      << (v.ok() ? deg(v.direction) : "") << "," << optional(v.distance, metres) << ","
      << (v.relative_distance ? formatFixed(*v.relative_distance, 4) : "") << "," << optional(v.heading_change, deg)
      << "," << deg(s.rotate) << "," << metres(s.drive) << "," << optional(s.travel, deg) << "," << (s.collided ? 1 : 0)
      << "," << metres(s.error) << "," << ms(s.extract_seconds) << "," << ms(s.match_seconds) << ","
      << ms(s.track_seconds) << "," << ms(s.method_seconds) << "," << ms(s.seconds) << "," << sonar << "\n";
  }
  return o.str();
}

std::string playbackJson(const PlaybackRun& run, const std::string& options) {
  Json j{{"method", run.method},
         {"environment", run.environment},
         {"home", poseJson(run.home)},
         {"start", poseJson(run.start)},
         {"final", poseJson(run.final_pose)},
         {"start_error_m", std::hypot(run.start.x - run.home.x, run.start.y - run.home.y)},
         {"final_error_m", run.final_error},
         {"steps", run.steps.size()},
         {"path_length_m", run.path_length},
         {"collisions", run.collisions},
         {"stop_reason", run.stop_reason},
         {"reached_home", run.reached},
         {"reach_radius_m", run.reach_radius},
         {"outcome", outcomeText(run)},
         {"initial_ms", run.initial_seconds * 1e3},
         {"mean_ms",
          {{"extract", meanMs(run, &PlaybackStep::extract_seconds)},
           {"match", meanMs(run, &PlaybackStep::match_seconds)},
           {"track", meanMs(run, &PlaybackStep::track_seconds)},
           {"method", meanMs(run, &PlaybackStep::method_seconds)},
           {"step", meanMs(run, &PlaybackStep::seconds)}}}};
  embedOptions(j, options, "playbackJson");
  return j.dump(2) + "\n";
}

std::string trackSvg(const std::vector<const PlaybackRun*>& runs, const Environment& env, const std::string& title,
                     const std::vector<Pose>& route) {
  Eigen::AlignedBox2d box = env.extent();
  for (const Pose& p : route) box.extend(Eigen::Vector2d(p.x, p.y));
  for (const PlaybackRun* r : runs) {
    if (!r) throw std::invalid_argument("trackSvg: null run");
    for (const Pose& p : r->path) box.extend(Eigen::Vector2d(p.x, p.y));
    for (const Pose* p : {&r->home, &r->start, &r->final_pose}) box.extend(Eigen::Vector2d(p->x, p->y));
  }
  if (box.isEmpty()) box = Eigen::AlignedBox2d(Eigen::Vector2d(-1, -1), Eigen::Vector2d(1, 1));
  const double margin = 0.03 * std::max(box.sizes().x(), box.sizes().y()) + 1e-6;
  box.extend(box.min() - Eigen::Vector2d(margin, margin));
  box.extend(box.max() + Eigen::Vector2d(margin, margin));

  constexpr double kPlotW = 560, kTop = 34, kBottom = 40, kSide = 20, kLegend = 150;
  const double scale = kPlotW / box.sizes().x(), plot_h = scale * box.sizes().y();
  const double width = kSide + kPlotW + kLegend, height = kTop + plot_h + kBottom;
  auto px = [&](const Eigen::Vector2d& p) {
    return Eigen::Vector2d(kSide + scale * (p.x() - box.min().x()), kTop + scale * (box.max().y() - p.y()));
  };
  SvgWriter svg(width, height);
  svg.rect(0, 0, width, height, fillStyle("#ffffff"));
  svg.text(kSide + kPlotW / 2, 20, title, textStyle(14, SvgAnchor::Middle, true));
  svg.rect(kSide, kTop, kPlotW, plot_h, strokeStyle("#000000", 1));
  for (const MapSegment& s : env.map()) {
    Eigen::Vector2d a = s.a, b = s.b;
    if (!clip(a, b, box)) continue;
    const Eigen::Vector2d pa = px(a), pb = px(b);
    svg.line(pa.x(), pa.y(), pb.x(), pb.y(), strokeStyle("#999999", 1.5));
  }
  // Scale bar: 1 m (or 10 m for large areas) at the bottom left.
  const double bar = box.sizes().x() > 30 ? 10.0 : 1.0;
  const double by = kTop + plot_h + 18;
  svg.line(kSide, by, kSide + bar * scale, by, strokeStyle("#000000", 2));
  svg.text(kSide + bar * scale + 6, by + 4, formatShort(bar) + " m", textStyle(11));
  if (!route.empty()) {
    std::vector<Eigen::Vector2d> pts;
    for (const Pose& p : route) pts.push_back(px({p.x, p.y}));
    SvgStyle dashed = strokeStyle("#7f7f7f", 1.2);
    dashed.dash = "5 3";
    svg.polyline(pts, dashed);
    for (const Eigen::Vector2d& p : pts) svg.circle(p.x(), p.y(), 1.8, fillStyle("#7f7f7f"));
  }

  for (size_t k = 0; k < runs.size(); ++k) {
    const PlaybackRun& r = *runs[k];
    const std::string c = seriesColour(k);
    std::vector<Eigen::Vector2d> pts;
    for (const Pose& p : r.path) pts.push_back(px({p.x, p.y}));
    if (pts.size() >= 2) svg.polyline(pts, strokeStyle(c, 1.6));
    for (size_t i = 0; i < r.steps.size(); ++i) {
      const Eigen::Vector2d p = px({r.steps[i].pose.x, r.steps[i].pose.y});
      svg.circle(p.x(), p.y(), 2.5, fillStyle(c));
      if (!r.steps[i].collided) continue;
      // The move after step i ended where it hit: the next view, or the run's end.
      const Pose& at = i + 1 < r.steps.size() ? r.steps[i + 1].pose : r.final_pose;
      const Eigen::Vector2d q = px({at.x, at.y});
      svg.line(q.x() - 5, q.y() - 5, q.x() + 5, q.y() + 5, strokeStyle("#d62728", 2));
      svg.line(q.x() - 5, q.y() + 5, q.x() + 5, q.y() - 5, strokeStyle("#d62728", 2));
    }
    const Eigen::Vector2d s = px({r.start.x, r.start.y});
    svg.rect(s.x() - 4.5, s.y() - 4.5, 9, 9, strokeStyle(c, 1.8));
    const double ly = kTop + 14 + 18 * static_cast<double>(k);
    svg.line(kSide + kPlotW + 10, ly - 4, kSide + kPlotW + 30, ly - 4, strokeStyle(c, 2));
    svg.text(kSide + kPlotW + 35, ly, r.method + " " + formatFixed(r.final_error, 2) + " m", textStyle(11));
  }
  // Home last, on top: the runs of one plot usually share it.
  for (const PlaybackRun* r : runs) {
    const Eigen::Vector2d h = px({r->home.x, r->home.y});
    svg.circle(h.x(), h.y(), 7, strokeStyle("#2ca02c", 2.2));
  }
  return svg.str();
}

void writePlaybackRun(const std::filesystem::path& dir, const PlaybackRun& run, const Environment& env,
                      const std::string& options) {
  ExperimentOutput out;
  out.files.push_back({"trajectory.csv", trajectoryCsv(run)});
  out.files.push_back({"run.json", playbackJson(run, options)});
  out.files.push_back({"track.svg", trackSvg({&run}, env, run.method + " in " + run.environment)});
  writeExperimentOutput(dir, out);
}

}  // namespace hl
