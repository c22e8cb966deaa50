#include "home_report.h"

#include <algorithm>
#include <iomanip>
#include <map>
#include <sstream>

#include "commands.h"
#include "feature_flags.h"
#include "geometry/angles.h"
#include "hominglab/version.h"
#include "pipeline/compare_pair.h"
#include "util/number_format.h"

namespace hl::cli {

namespace {

std::string fixed(std::optional<double> v, int precision, double scale = 1.0) {
  return v ? formatFixed(*v * scale, precision) : "-";
}

}  // namespace

void printMethodTable(const std::vector<MethodResult>& rows, bool truth, std::ostream& o) {
  o << std::left << std::setw(16) << "method" << std::setw(17) << "status" << std::right << std::setw(6) << "used"
    << std::setw(10) << "dir_deg" << std::setw(10) << "dist_m" << std::setw(10) << "head_deg" << std::setw(10)
    << "time_ms";
  if (truth) o << std::setw(12) << "err_dir_deg" << std::setw(13) << "err_head_deg" << std::setw(12) << "err_dist_m";
  o << "\n";
  const double deg = rad2deg(1.0);
  for (const auto& r : rows) {
    const HomingVector& v = r.vector;
    o << std::left << std::setw(16) << r.method << std::setw(17) << toString(v.status) << std::right << std::setw(6)
      << v.used << std::setw(10) << fixed(v.ok() && v.has_direction ? std::optional(v.direction) : std::nullopt, 1, deg)
      << std::setw(10) << fixed(v.distance, 3) << std::setw(10) << fixed(v.heading_change, 1, deg) << std::setw(10)
      << fixed(v.seconds, 2, 1000.0);
    if (truth) {
      const auto& e = r.errors;
      o << std::setw(12) << fixed(e ? e->direction : std::nullopt, 1, deg) << std::setw(13)
        << fixed(e ? e->heading_change : std::nullopt, 1, deg) << std::setw(12)
        << fixed(e ? e->distance : std::nullopt, 3);
    }
    if (!v.ok()) o << "  " << v.reason;
    o << "\n";
  }
}

namespace {

nlohmann::json optionalJson(std::optional<double> v, double scale = 1.0) {
  return v ? nlohmann::json(*v * scale) : nlohmann::json(nullptr);
}

}  // namespace

nlohmann::json methodResultJson(const MethodResult& r) {
  const double deg = rad2deg(1.0);
  const HomingVector& v = r.vector;
  nlohmann::json j{
      {"method", r.method},
      {"status", toString(v.status)},
      {"reason", v.reason},
      {"used", v.used},
      {"direction_deg", v.ok() && v.has_direction ? nlohmann::json(v.direction * deg) : nlohmann::json(nullptr)},
      {"distance_m", optionalJson(v.distance)},
      {"relative_distance", optionalJson(v.relative_distance)},
      {"heading_change_deg", optionalJson(v.heading_change, deg)},
      {"seconds", v.seconds}};
  if (r.errors) {
    j["error"] = {{"direction_deg", optionalJson(r.errors->direction, deg)},
                  {"heading_change_deg", optionalJson(r.errors->heading_change, deg)},
                  {"distance_m", optionalJson(r.errors->distance)}};
  }
  return j;
}

namespace {

struct ErrorSummary {
  std::vector<double> direction, heading;
  int failed = 0;
};

std::string summary(std::vector<double> v) {
  if (v.empty()) return "-";
  std::sort(v.begin(), v.end());
  double mean = 0;
  for (double x : v) mean += x;
  mean /= static_cast<double>(v.size());
  const double median = v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
  std::ostringstream o;
  o << std::fixed << std::setprecision(1) << rad2deg(median) << " / " << rad2deg(mean) << " / " << rad2deg(v.back());
  return o.str();
}

}  // namespace

int printAllPairs(const Dataset& ds, const std::vector<std::string>& names, const HomingOptions& options,
                  const FeatureFlags& features, bool json, Io io) {
  std::vector<const Snapshot*> snaps;
  for (const auto& s : ds.snapshots)
    if (s.ground_truth) snaps.push_back(&s);
  if (snaps.size() < 2)
    throw std::invalid_argument("--all-pairs: dataset " + ds.root.string() +
                                " has fewer than two snapshots with ground truth");
  auto cache = openCache(features);
  std::map<std::string, ErrorSummary> sums;
  nlohmann::json rows = nlohmann::json::array();
  if (!json)
    io.out << std::left << std::setw(10) << "home" << std::setw(10) << "current" << std::setw(16) << "method"
           << std::right << std::setw(7) << "kept" << std::setw(6) << "used" << std::setw(10) << "true_dir"
           << std::setw(10) << "err_dir" << std::setw(11) << "true_head" << std::setw(10) << "err_head"
           << "\n";
  for (const Snapshot* h : snaps)
    for (const Snapshot* c : snaps) {
      if (h == c) continue;
      if (io.cancel && io.cancel->load()) throw Cancelled();
      const PairComparison compared = comparePair(ds, *h, *c, features.options(), cache.get(), names, options);
      const PairMatches& pair = compared.pair;
      const HomingTruth& truth = *compared.truth;  // every snapshot here has ground truth
      for (const auto& r : compared.results) {
        ErrorSummary& s = sums[r.method];
        if (!r.errors) ++s.failed;
        if (r.errors && r.errors->direction) s.direction.push_back(*r.errors->direction);
        if (r.errors && r.errors->heading_change) s.heading.push_back(*r.errors->heading_change);
        nlohmann::json j = methodResultJson(r);
        j["home"] = h->id;
        j["current"] = c->id;
        j["kept"] = pair.result.kept();
        j["truth"] = {{"direction_deg", rad2deg(truth.direction)},
                      {"distance_m", truth.distance},
                      {"heading_change_deg", rad2deg(truth.heading_change)}};
        if (json) {
          rows.push_back(std::move(j));
          continue;
        }
        const auto& e = r.errors;
        io.out << std::left << std::setw(10) << h->id << std::setw(10) << c->id << std::setw(16) << r.method
               << std::right << std::setw(7) << pair.result.kept() << std::setw(6) << r.vector.used << std::setw(10)
               << fixed(truth.direction, 1, rad2deg(1.0)) << std::setw(10)
               << fixed(e ? e->direction : std::nullopt, 1, rad2deg(1.0)) << std::setw(11)
               << fixed(truth.heading_change, 1, rad2deg(1.0)) << std::setw(10)
               << fixed(e ? e->heading_change : std::nullopt, 1, rad2deg(1.0));
        if (!r.vector.ok()) io.out << "  " << toString(r.vector.status);
        io.out << "\n";
      }
    }
  const size_t pairs = snaps.size() * (snaps.size() - 1);
  if (json) {
    nlohmann::json j{{"program", std::string("hominglab-cli ") + kVersion},
                     {"dataset", ds.root.string()},
                     {"extractor", features.extractor.key()},
                     {"matcher", features.match.key()},
                     {"pairs", pairs},
                     {"rows", rows}};
    io.out << jsonText(j);
    return kExitOk;
  }
  io.out << "\n" << pairs << " ordered pairs; errors in degrees as median / mean / max\n";
  io.out << std::left << std::setw(16) << "method" << std::setw(24) << "direction" << std::setw(24) << "heading change"
         << "failed\n";
  for (const auto& n : names) {
    const ErrorSummary& s = sums[n];
    io.out << std::left << std::setw(16) << n << std::setw(24) << summary(s.direction) << std::setw(24)
           << summary(s.heading) << s.failed << "\n";
  }
  return kExitOk;
}

}  // namespace hl::cli
