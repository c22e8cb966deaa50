#include "eval/route_recall.h"

#include <cmath>
#include <sstream>

#include <nlohmann/json.hpp>

#include "dataset/load.h"
#include "geometry/angles.h"
#include "holistic/perfect_memory.h"
#include "util/csv.h"
#include "util/errors.h"
#include "util/number_format.h"
#include "util/random.h"

namespace hl {

namespace {

std::vector<const Snapshot*> setOf(const Dataset& ds, const std::string& name) {
  std::vector<const Snapshot*> out;
  for (const Snapshot& s : ds.snapshots)
    if (s.set == name) out.push_back(&s);
  if (out.empty()) {
    std::string sets;
    for (const auto& n : ds.sets()) sets += (sets.empty() ? "" : ", ") + n;
    throw DatasetError(ds.table, 0, "set", "no snapshot in set '" + name + "' (sets: " + sets + ")");
  }
  for (const Snapshot* s : out)
    if (!s->ground_truth)
      throw DatasetError(ds.table, s->line, "ground_truth", "snapshot '" + s->id + "' has no ground-truth pose");
  return out;
}

HolisticImage prepared(const Dataset& ds, const Snapshot& s, int view, const PanoramaPrep& prep) {
  try {
    return preparePanorama(loadViews(ds, s).at(static_cast<size_t>(view)), prep);
  } catch (const std::invalid_argument& e) {
    throw DatasetError(ds.root / s.views.at(static_cast<size_t>(view)).image, 0, "image", e.what());
  }
}

std::string recallDeg(double rad) { return formatFixed(rad2deg(rad), 3); }

}  // namespace

RouteRecall routeRecall(const Dataset& ds, const std::string& route, const std::string& queries, int view,
                        const RidfOptions& ridf, const RouteRecallOptions& options, const JobContext& ctx) {
  if (std::string e = ridf.check(); !e.empty()) throw std::invalid_argument("ridf: " + e);
  if (view < 0 || view >= static_cast<int>(ds.views.size())) throw std::invalid_argument("route recall: no such view");
  const std::vector<const Snapshot*> memory_set = setOf(ds, route);
  const bool leave_one_out = queries.empty();
  if (leave_one_out && memory_set.size() < 2)
    throw DatasetError(ds.table, 0, "set", "route '" + route + "' has one snapshot: leaving it out leaves nothing");
  const std::vector<const Snapshot*> query_set = leave_one_out ? memory_set : setOf(ds, queries);

  std::vector<HolisticImage> images;
  for (const Snapshot* s : memory_set) {
    ctx.throwIfCancelled();
    images.push_back(prepared(ds, *s, view, ridf.prep));
  }
  RouteRecall r;
  r.route = route;
  r.queries = queries;
  r.snapshots = static_cast<int>(memory_set.size());
  Rng rng(hashCombine(options.seed, 0x726f757465ULL));  // "route"
  for (size_t q = 0; q < query_set.size(); ++q) {
    ctx.throwIfCancelled();
    ctx.report(static_cast<double>(q) / static_cast<double>(query_set.size()), "route queries");
    const Snapshot& s = *query_set[q];
    HolisticImage query = leave_one_out ? images[q] : prepared(ds, s, view, ridf.prep);
    RouteQuery out;
    out.id = s.id;
    out.true_heading = s.ground_truth->heading;
    if (options.rotate) {
      const int shift = rng.below(query.columns());
      query.pixels = rotateColumns(query.pixels, shift);  // the view after a turn by -shift columns
      out.rotation = wrap(-shift * query.step());
      out.true_heading = wrap(out.true_heading + out.rotation);
    }
    // Leave one out: the memory without the query's own snapshot.
    std::vector<HolisticImage> others;
    std::vector<const Snapshot*> other_ids;
    for (size_t k = 0; k < images.size(); ++k)
      if (!(leave_one_out && k == q)) {
        others.push_back(images[k]);
        other_ids.push_back(memory_set[k]);
      }
    const MemoryMatch m = PerfectMemory(std::move(others), ridf.metric).best(query);
    const Snapshot& match = *other_ids[static_cast<size_t>(m.snapshot)];
    out.match_id = match.id;
    out.estimated_heading = wrap(match.ground_truth->heading - m.ridf.heading_change);
    out.heading_error = wrap(out.estimated_heading - out.true_heading);
    out.match_distance =
        std::hypot(match.ground_truth->x - s.ground_truth->x, match.ground_truth->y - s.ground_truth->y);
    out.difference = m.ridf.value;
    out.catchment = m.ridf.catchment;
    r.results.push_back(out);
  }
  for (const RouteQuery& q : r.results) {
    r.mean_heading_error += std::abs(q.heading_error) / static_cast<double>(r.results.size());
    r.max_heading_error = std::max(r.max_heading_error, std::abs(q.heading_error));
    r.mean_match_distance += q.match_distance / static_cast<double>(r.results.size());
  }
  return r;
}

std::string firstRouteSet(const Dataset& ds) {
  for (const std::string& s : ds.sets())
    if (s != kSetHome && s != kSetCurrent && !s.empty()) return s;
  return {};
}

std::string routeRecallCsv(const RouteRecall& r) {
  std::ostringstream o;
  o << "query,match,rotation_deg,true_heading_deg,estimated_heading_deg,heading_error_deg,match_distance_m,"
       "difference,rotational_catchment_deg\n";
  for (const RouteQuery& q : r.results)
    o << csvEscape(q.id) << "," << csvEscape(q.match_id) << "," << recallDeg(q.rotation) << ","
      << recallDeg(q.true_heading) << "," << recallDeg(q.estimated_heading) << "," << recallDeg(q.heading_error) << ","
      << formatFixed(q.match_distance, 4) << "," << formatFixed(q.difference, 6) << "," << recallDeg(q.catchment)
      << "\n";
  return o.str();
}

std::string routeRecallJson(const RouteRecall& r) {
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (const RouteQuery& q : r.results)
    rows.push_back({{"query", q.id},
                    {"match", q.match_id},
                    {"rotation_deg", rad2deg(q.rotation)},
                    {"true_heading_deg", rad2deg(q.true_heading)},
                    {"estimated_heading_deg", rad2deg(q.estimated_heading)},
                    {"heading_error_deg", rad2deg(q.heading_error)},
                    {"match_distance_m", q.match_distance},
                    {"difference", q.difference},
                    {"rotational_catchment_deg", rad2deg(q.catchment)}});
  nlohmann::ordered_json j{{"route", r.route},
                           {"queries", r.queries.empty() ? "leave-one-out" : r.queries},
                           {"snapshots", r.snapshots},
                           {"mean_heading_error_deg", rad2deg(r.mean_heading_error)},
                           {"max_heading_error_deg", rad2deg(r.max_heading_error)},
                           {"mean_match_distance_m", r.mean_match_distance},
                           {"results", rows}};
  return j.dump(2) + "\n";
}

}  // namespace hl
