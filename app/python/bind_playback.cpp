// hominglab.playback: one closed-loop run, in a synthetic world or on a grid database, as the
// CLI's playback runs it; the result is the CLI's --json summary plus the trajectory as numpy.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>

#include "arrays.h"
#include "bindings.h"
#include "cancellable.h"
#include "eval/playback_output.h"
#include "eval/playback_request.h"
#include "eval/route_output.h"
#include "eval/route_recall.h"
#include "eval/route_world.h"
#include "hominglab/version.h"
#include "options.h"
#include "pipeline/pair_matching.h"
#include "playback/playback.h"

namespace hl::py {

namespace {

namespace pyb = pybind11;

// (x, y[, heading_deg[, roll_deg[, pitch_deg]]]) as a pose.
Pose poseOf(const pyb::handle& value, const std::string& what) {
  std::vector<double> v;
  try {
    v = value.cast<std::vector<double>>();
  } catch (const pyb::cast_error&) {
    throw std::invalid_argument(what + ": a pose is (x, y[, heading_deg[, roll_deg[, pitch_deg]]])");
  }
  if (v.size() < 2 || v.size() > 5)
    throw std::invalid_argument(what + ": a pose is (x, y[, heading_deg[, roll_deg[, pitch_deg]]]), got " +
                                std::to_string(v.size()) + " numbers");
  const double d = M_PI / 180.0;
  Pose p;
  p.x = v[0];
  p.y = v[1];
  if (v.size() > 2) p.heading = v[2] * d;
  if (v.size() > 3) p.tilt.roll = v[3] * d;
  if (v.size() > 4) p.tilt.pitch = v[4] * d;
  return p;
}

// A snapshot id (its ground truth) or a pose.
Pose datasetPose(const Dataset& ds, const pyb::handle& value, const std::string& what) {
  if (!pyb::isinstance<pyb::str>(value)) return poseOf(value, what);
  const std::string id = value.cast<std::string>();
  const Snapshot* s = ds.find(id);
  if (!s) throw pyb::key_error("no snapshot '" + id + "' in " + ds.name);
  if (!s->ground_truth) throw std::invalid_argument(what + ": snapshot '" + id + "' has no ground-truth pose");
  return *s->ground_truth;
}

}  // namespace

void bindPlayback(pyb::module_& m) {
  m.def(
      "playback",
      [](const pyb::object& home, const pyb::object& start, const std::string& method, const pyb::object& world,
         const pyb::object& dataset, const std::string& view, const std::string& view_size,
         unsigned long long world_seed, const std::string& preset, const pyb::object& options,
         const pyb::kwargs& kwargs) {
        PlaybackRequest r;
        r.options.method = method;
        readPlaybackOptions(options, kwargs, preset, r);
        std::shared_ptr<const Dataset> ds;
        if (!dataset.is_none()) {
          if (!world.is_none()) throw std::invalid_argument("give a world or a dataset, not both");
          ds = std::make_shared<const Dataset>(dataset.cast<const Dataset&>());
          r.home_id = home.cast<std::string>();
          if (!ds->find(r.home_id)) throw pyb::key_error("no snapshot '" + r.home_id + "' in " + ds->name);
          r.start = datasetPose(*ds, start, "start");
          if (!view.empty() && view != "strip") r.options.features.view = view;
        } else {
          if (world.is_none()) throw std::invalid_argument("give a world (lab, clutter, ...) or a dataset");
          r.world = world.cast<std::string>();
          r.world_seed = world_seed;
          r.view = view;
          r.view_size = view_size;
          r.home = poseOf(home, "home");
          r.start = poseOf(start, "start");
        }
        const auto [text, trajectory] = cancellable([&](const JobContext& ctx) {
          const PlaybackSetup setup = setUpPlayback(r, ds);
          const PlaybackRun run =
              runPlayback(*setup.environment, setup.home, setup.home_pose, r.start, r.options, nullptr, ctx);
          std::vector<double> t;
          for (const PlaybackStep& s : run.steps)
            t.insert(t.end(), {s.pose.x, s.pose.y, s.pose.heading * 180.0 / M_PI, s.error});
          const std::string opts = playbackRequestJson(r, setup, std::string("hominglab ") + kVersion + " (Python)");
          return std::pair{playbackJson(run, opts), t};
        });
        pyb::dict out = pyb::module_::import("json").attr("loads")(text);
        out["trajectory"] = table(trajectory, 4);  // per step: x_m, y_m, heading_deg, distance to home (m)
        return out;
      },
      pyb::arg("home"), pyb::arg("start"), pyb::arg("method") = "hsv", pyb::arg("world") = pyb::none(),
      pyb::arg("dataset") = pyb::none(), pyb::arg("view") = "strip", pyb::arg("view_size") = "",
      pyb::arg("world_seed") = 1, pyb::arg("preset") = "", pyb::arg("options") = pyb::none(),
      "One closed-loop homing run. In a world: home and start are poses (x, y[, heading_deg, ...]); on a grid "
      "dataset: home is a snapshot id, start an id or a pose. Returns the CLI's playback --json summary as a dict, "
      "with 'trajectory' (steps x 4: x_m, y_m, heading_deg, distance_m). Options as in home_vector, plus "
      "playback.*, motion.* and world.*.");

  m.def(
      "route",
      [](const pyb::object& dataset, const std::string& route_set, const std::string& queries, bool rotate_queries,
         unsigned long long seed, const std::string& view, const pyb::object& world, const pyb::object& waypoints,
         const pyb::object& start, const std::string& view_size, unsigned long long world_seed,
         const pyb::object& options, const pyb::kwargs& kwargs) {
        RouteWorldRequest r;
        r.world_options.render.supersample = 1;
        HomingOptions homing;
        readRouteOptions(options, kwargs, r, homing);
        const auto json = pyb::module_::import("json").attr("loads");
        if (!dataset.is_none()) {
          if (!world.is_none()) throw std::invalid_argument("give a world or a dataset, not both");
          const Dataset& ds = dataset.cast<const Dataset&>();
          const std::string set = route_set.empty() ? firstRouteSet(ds) : route_set;
          if (set.empty()) throw std::invalid_argument("dataset " + ds.name + " has no route set; pass route_set=");
          const RouteRecallOptions ro{.rotate = rotate_queries, .seed = seed};
          const std::string text = cancellable([&](const JobContext& ctx) {
            return routeRecallJson(routeRecall(ds, set, queries, viewIndex(ds, view), r.ridf, ro, ctx));
          });
          return pyb::object(json(text));
        }
        if (world.is_none()) throw std::invalid_argument("give a route dataset, or a world with waypoints");
        r.world = world.cast<std::string>();
        r.world_seed = world_seed;
        r.view_size = view_size;
        for (const auto& w : waypoints) {
          const auto v = w.cast<std::vector<double>>();
          if (v.size() != 2) throw std::invalid_argument("waypoints: each is (x, y) in metres");
          r.waypoints.emplace_back(v[0], v[1]);
        }
        if (!start.is_none()) r.start = poseOf(start, "start");
        const auto [text, path] = cancellable([&](const JobContext& ctx) {
          const RouteWorldResult res = runRouteInWorld(r, ctx);
          std::vector<double> t;
          for (const RouteStep& s : res.run.steps)
            t.insert(t.end(), {s.pose.x, s.pose.y, s.pose.heading * 180.0 / M_PI, s.route.distance});
          const std::string opts = routeWorldRequestJson(r, std::string("hominglab ") + kVersion + " (Python)");
          return std::pair{routeRunJson(res.run, opts), t};
        });
        pyb::dict out = json(text);
        out["trajectory"] = table(path, 4);  // per step: x_m, y_m, heading_deg, distance from the route (m)
        return pyb::object(out);
      },
      pyb::arg("dataset") = pyb::none(), pyb::arg("route_set") = "", pyb::arg("queries") = "",
      pyb::arg("rotate_queries") = false, pyb::arg("seed") = 1, pyb::arg("view") = "", pyb::arg("world") = pyb::none(),
      pyb::arg("waypoints") = pyb::list(), pyb::arg("start") = pyb::none(), pyb::arg("view_size") = "",
      pyb::arg("world_seed") = 1, pyb::arg("options") = pyb::none(),
      "Route following by perfect memory, as hominglab-cli route. On a route dataset: every query (or every route "
      "snapshot, leaving itself out) against the route; returns route --json as a dict. In a world with waypoints "
      "[(x, y), ...]: the closed loop; returns run.json as a dict with 'trajectory' (steps x 4: x_m, y_m, "
      "heading_deg, distance from the route m). Options route.*, world.* and ridf.*.");
}

}  // namespace hl::py
