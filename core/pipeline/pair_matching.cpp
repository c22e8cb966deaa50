#include "pipeline/pair_matching.h"

#include <chrono>
#include <stdexcept>

#include "dataset/load.h"
#include "jobs/timing.h"
#include "pipeline/correspondences.h"

namespace hl {

std::string FeatureOptions::check() const {
  if (std::string e = extractor.check(); !e.empty()) return e;
  return match.check();
}

int viewIndex(const Dataset& ds, const std::string& name) {
  if (ds.views.empty()) throw std::invalid_argument("dataset " + ds.root.string() + " has no views");
  if (name.empty()) return 0;
  if (const int i = ds.viewIndex(name); i >= 0) return i;
  std::string names;
  for (const auto& v : ds.views) names += (names.empty() ? "" : ", ") + v.name;
  throw std::invalid_argument("dataset " + ds.root.string() + " has no view '" + name + "' (views: " + names + ")");
}

namespace {

PreparedView prepare(View view, const FeatureOptions& options, FeatureCache* cache) {
  PreparedView p;
  p.view = std::move(view);
  const auto t0 = std::chrono::steady_clock::now();
  p.features = cachedExtract(p.view, options.extractor, cache);
  p.packed = packForMatching(p.features, options.match);
  p.extract_seconds = secondsSince(t0);
  return p;
}

}  // namespace

PairMatches matchViews(View home_view, View current_view, const FeatureOptions& options, FeatureCache* cache) {
  if (std::string e = options.check(); !e.empty()) throw std::invalid_argument(e);
  const PreparedView home = prepare(std::move(home_view), options, cache);
  PairMatches p = matchPrepared(home, prepare(std::move(current_view), options, cache), options);
  p.extract_seconds += home.extract_seconds;
  return p;
}

PairMatches matchSnapshots(const Dataset& ds, const Snapshot& home, const Snapshot& current,
                           const FeatureOptions& options, FeatureCache* cache) {
  if (std::string e = options.check(); !e.empty()) throw std::invalid_argument(e);
  const auto v = static_cast<size_t>(viewIndex(ds, options.view));
  return matchViews(loadViews(ds, home)[v], loadViews(ds, current)[v], options, cache);
}

PreparedView prepareView(const Dataset& ds, const Snapshot& s, const FeatureOptions& options, FeatureCache* cache) {
  if (std::string e = options.check(); !e.empty()) throw std::invalid_argument(e);
  return prepare(loadViews(ds, s)[static_cast<size_t>(viewIndex(ds, options.view))], options, cache);
}

PairMatches matchPrepared(const PreparedView& home, const PreparedView& current, const FeatureOptions& options) {
  if (std::string e = options.check(); !e.empty()) throw std::invalid_argument(e);
  PairMatches p;
  p.home_view = home.view;  // cv::Mat headers: the pixels are shared, never written
  p.current_view = current.view;
  p.home = home.features;
  p.current = current.features;
  p.extract_seconds = current.extract_seconds;
  const auto t1 = std::chrono::steady_clock::now();
  p.result =
      matchFeatures(p.home_view, p.home, &home.packed, p.current_view, p.current, &current.packed, options.match);
  p.correspondences = toCorrespondences(p.home_view, p.home, p.current_view, p.current, p.result);
  p.match_seconds = secondsSince(t1);
  return p;
}

HomingInput homingInput(const PairMatches& pair, const Snapshot& home, const Snapshot& current, const Dataset& ds) {
  HomingInput in;
  in.matches = pair.correspondences;
  in.home_tilt = home.imu;
  in.current_tilt = current.imu;
  in.home_compass = home.compass;
  in.current_compass = current.compass;
  in.sonar = current.sonar;
  in.sonar_config = ds.sonar;
  if (pair.home_view.spec.kind == ViewKind::Panorama && pair.current_view.spec.kind == ViewKind::Panorama) {
    in.home_panorama = pair.home_view;  // cv::Mat shares the pixels: no copy
    in.current_panorama = pair.current_view;
  }
  return in;
}

}  // namespace hl
