// hominglab-cli route: route following by perfect memory (docs/evaluation.md, "Route
// following"). On a recorded route database: each query (or each route snapshot, left out
// in turn) against the route's snapshots, heading errors against ground truth. In a synthetic
// world (--world, --waypoints): the closed loop, written as route.csv, run.json, track.svg.
#include <ostream>

#include "commands.h"
#include "dataset/load.h"
#include "eval/experiment_output.h"
#include "eval/playback_request.h"
#include "eval/route_output.h"
#include "eval/route_recall.h"
#include "eval/route_world.h"
#include "geometry/angles.h"
#include "homing/preset_fields.h"
#include "hominglab/version.h"
#include "jobs/parallel.h"
#include "parse.h"
#include "pipeline/pair_matching.h"
#include "playback/playback_option_table.h"
#include "util/number_format.h"
#include "util/output_path.h"

namespace hl::cli {

namespace {

// "x,y;x,y;..." in metres.
std::vector<Eigen::Vector2d> parseWaypoints(const std::string& text) {
  std::vector<Eigen::Vector2d> out;
  size_t begin = 0;
  while (begin <= text.size()) {
    const size_t end = std::min(text.find(';', begin), text.size());
    const std::string item = text.substr(begin, end - begin);
    if (!item.empty()) {
      const auto v = parseNumbers(item, "--waypoints", 2, 2);
      out.emplace_back(v[0], v[1]);
    }
    begin = end + 1;
  }
  if (out.size() < 2) throw CLI::ValidationError("--waypoints", "needs at least two points x,y;x,y");
  return out;
}

void printRecall(const RouteRecall& r, std::ostream& o) {
  o << "route " << r.route << " (" << r.snapshots << " snapshots), queries "
    << (r.queries.empty() ? "leave-one-out" : r.queries) << "\n"
    << "  query        match        turn_deg  heading_err_deg  match_dist_m  difference\n";
  for (const RouteQuery& q : r.results) {
    char line[160];
    std::snprintf(line, sizeof line, "  %-12s %-12s %8.1f %16.2f %13.3f %11.5f\n", q.id.c_str(), q.match_id.c_str(),
                  rad2deg(q.rotation), rad2deg(q.heading_error), q.match_distance, q.difference);
    o << line;
  }
  o << "  mean |heading error| " << formatFixed(rad2deg(r.mean_heading_error), 2) << " deg (max "
    << formatFixed(rad2deg(r.max_heading_error), 2) << "), mean match distance "
    << formatFixed(r.mean_match_distance, 3) << " m\n";
}

}  // namespace

int runRoute(const std::vector<std::string>& args, Io io) {
  CLI::App app{
      "Route following by scene familiarity (perfect memory with the rotational IDF, as the ridf method\n"
      "compares). On a route database (DATASET): each query snapshot (--queries SET, default: each route\n"
      "snapshot against the others) finds its best-matching route snapshot and heading; prints the heading\n"
      "errors against ground truth. In a synthetic world (--world, --waypoints): renders the route's\n"
      "panoramas, then follows it closed loop and writes route.csv, run.json and track.svg to --out."};
  app.name(args.empty() ? "route" : args[0]);
  std::string dataset, route_set, queries, view, world_name, waypoints, start_text, out, view_size;
  bool rotate = false, json = false;
  RouteRecallOptions recall;
  RouteWorldRequest wr;
  wr.world_options.render.supersample = 1;
  HomingOptions homing;
  LoadFlags load;
  OptionFlags flags;
  auto* pos = app.add_option("DATASET", dataset, "route database folder");
  app.add_option("--route", route_set, "dataset: the route's set (default: the first set that is not home/current)");
  app.add_option("--queries", queries, "dataset: the set of query snapshots (default: the route, leave one out)");
  app.add_flag("--rotate-queries", rotate,
               "dataset: turn each query panorama by a random whole number of columns (seeded by --seed)");
  app.add_option("--seed", recall.seed, "dataset: seed of --rotate-queries")->capture_default_str();
  app.add_option("--view", view, "dataset: a view by name (default: the first)");
  auto* world_opt =
      app.add_option("--world", world_name, "synthetic world: lab, clutter, clutter-lab, field or room-grid")
          ->check(CLI::IsMember(worldNames()));
  world_opt->excludes(pos);
  app.add_option("--waypoints", waypoints,
                 "world: the route, x,y;x,y;... in metres (a snapshot every --snapshot-spacing)");
  app.add_option("--start", start_text,
                 "world: start pose x,y[,heading_deg] (heading 0 if not given; default: the route's first pose)");
  app.add_option("--world-seed", wr.world_seed, "world: seed of the world's textures")->capture_default_str();
  app.add_option("--view-size", view_size, "world: rendered panorama WxH (default 360x75)");
  app.add_option("--out,-o", out, "output folder: world runs (required) and dataset results (recall.csv, recall.json)");
  app.add_flag("--json", json, "print JSON instead of the text summary");
  addLoadOptions(app, load);
  flags.add(app, routeOptionTable(), wr.route);
  flags.add(app, worldEnvironmentOptionTable(), wr.world_options);
  flags.add(app, presetFields(), homing, /*dedicated=*/false);  // --set ridf.width=90, ridf.metric=correlation
  flags.addSet(app);
  if (auto rc = parseArgs(app, args, io)) return *rc;
  try {
    flags.apply();
    wr.ridf = homing.ridf;
    recall.rotate = rotate;
    const ThreadBudget budget(wr.world_options.render.threads);
    const JobContext ctx(io.cancel, nullptr);
    if (world_name.empty()) {
      if (dataset.empty()) throw CLI::ValidationError("--world or DATASET is required");
      if (!waypoints.empty() || !start_text.empty() || !view_size.empty())
        throw CLI::ValidationError("--waypoints, --start and --view-size apply to --world only");
      const Dataset ds = load.load(dataset, io);
      if (!out.empty()) refuseOutputInside("--out", out, ds.root);
      const std::string set = route_set.empty() ? firstRouteSet(ds) : route_set;
      if (set.empty())
        throw CLI::ValidationError("--route",
                                   "dataset " + ds.root.string() + " has no route set; name one with --route");
      const RouteRecall r = routeRecall(ds, set, queries, viewIndex(ds, view), wr.ridf, recall, ctx);
      ctx.throwIfCancelled();
      if (!out.empty()) {
        ExperimentOutput files;
        files.files.push_back({"recall.csv", routeRecallCsv(r)});
        files.files.push_back({"recall.json", routeRecallJson(r)});
        writeExperimentOutput(out, files);
      }
      if (json)
        io.out << routeRecallJson(r);
      else
        printRecall(r, io.out);
      return kExitOk;
    }
    if (!route_set.empty() || !queries.empty() || rotate || !view.empty())
      throw CLI::ValidationError("--route, --queries, --rotate-queries and --view apply to a DATASET only");
    if (waypoints.empty()) throw CLI::ValidationError("--waypoints", "is required with --world");
    if (out.empty()) throw CLI::ValidationError("--out", "is required with --world");
    wr.world = world_name;
    wr.view_size = view_size;
    wr.waypoints = parseWaypoints(waypoints);
    if (!start_text.empty()) {
      const auto v = parseNumbers(start_text, "--start", 2, 3);
      Pose p;
      p.x = v[0];
      p.y = v[1];
      if (v.size() > 2) p.heading = wrap(deg2rad(v[2]));
      wr.start = p;
    }
    RouteWorldResult result;
    try {
      result = runRouteInWorld(wr, ctx);
    } catch (const PlaybackRequestError& e) {
      throw CLI::ValidationError("--" + std::string(e.field == "view_size" ? "view-size" : e.field), e.what_only);
    }
    const std::string options = routeWorldRequestJson(wr, std::string("hominglab-cli ") + kVersion);
    writeRouteRun(out, result.run, *result.environment, options);
    if (json) {
      io.out << routeRunJson(result.run, options);
      return kExitOk;
    }
    io.out << "route in " << result.run.environment << " (" << result.run.route.size() << " snapshots, "
           << formatFixed(result.run.route_length, 2) << " m): " << routeOutcomeText(result.run) << "\n"
           << "  wrote " << (std::filesystem::path(out) / "route.csv").string() << ", run.json, track.svg\n";
    return kExitOk;
  } catch (...) {
    return reportException(app.get_name(), io);
  }
}

}  // namespace hl::cli
