#pragma once
// Perfect memory on a recorded route database (docs/evaluation.md, "Route recall"): each
// query panorama is compared with the route's snapshots (holistic/perfect_memory.h); the
// best match's recorded heading minus the RIDF turn is the query's estimated heading. Against
// ground truth this gives the heading error and how far the matched snapshot is from the
// query, the offline half of BoB robotics' route tests (the closed loop is
// playback/route_following.h).
//
//   hl::RouteRecall r = hl::routeRecall(ds, "route", "", 0, homing.ridf, {.rotate = true});
//   print(r.mean_heading_error, r.queries[0].match_id);
//
// Queries: the snapshots of set `queries`; when that is empty, the route's own snapshots,
// each against the others (leave one out: it would match itself exactly). With `rotate` each
// query's panorama is turned by a random whole number of columns (seeded, per query in
// order) and its true heading with it, so the shared heading of a database is no help.

#include <string>
#include <vector>

#include "dataset/dataset.h"
#include "homing/holistic_methods.h"
#include "jobs/progress.h"

namespace hl {

struct RouteRecallOptions {
  bool rotate = false;          // turn each query by a random whole number of columns
  unsigned long long seed = 1;  // of those turns
};

struct RouteQuery {
  std::string id, match_id;        // query and best-matching route snapshot
  double rotation = 0.0;           // rad, the turn applied to the query (0 without rotate)
  double true_heading = 0.0;       // rad, the query's ground truth after that turn
  double estimated_heading = 0.0;  // rad, the match's heading minus the RIDF turn
  double heading_error = 0.0;      // rad, wrap(estimated - true)
  double match_distance = 0.0;     // m, query to matched snapshot (ground truth)
  double difference = 0.0;         // RIDF minimum of the match
  double catchment = 0.0;          // rad, its rotational catchment
};

struct RouteRecall {
  std::string route, queries;  // set names ("" = leave one out)
  int snapshots = 0;           // in the route
  std::vector<RouteQuery> results;
  double mean_heading_error = 0.0;   // rad, of |heading_error|
  double max_heading_error = 0.0;    // rad
  double mean_match_distance = 0.0;  // m
};

// Throws DatasetError for an unknown set, a route of fewer than two snapshots (leave one out)
// or one, snapshots without ground truth, or views that are not panoramas; hl::Cancelled
// between queries.
RouteRecall routeRecall(const Dataset& ds, const std::string& route, const std::string& queries, int view,
                        const RidfOptions& ridf, const RouteRecallOptions& options, const JobContext& ctx = {});

// The dataset's first set that is neither home nor current (BoB routes, TUM and EuRoC
// sequences); "" when there is none.
std::string firstRouteSet(const Dataset& ds);

// The results as CSV (one row per query, degrees and metres) and as JSON (the summary and the rows).
std::string routeRecallCsv(const RouteRecall& r);
std::string routeRecallJson(const RouteRecall& r);

}  // namespace hl
