// Features: extraction against plain cv::SIFT on the same image, matching at 500 and 2000
// features, and a cache hit against recomputing. Read the ratios between rows of one run.
#include <benchmark/benchmark.h>

#include <filesystem>

#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

#include "features/extractor.h"
#include "features/feature_cache.h"
#include "features/matcher.h"
#include "sim/render.h"
#include "sim/views.h"
#include "sim/world.h"

namespace hl {
namespace {

const View& strip() {
  static const View v = render(makeWorld("lab"), simStripSpec(), Pose{});
  return v;
}

void BM_PlainOpenCvSift(benchmark::State& state) {
  cv::Mat grey;
  cv::cvtColor(strip().image, grey, cv::COLOR_BGR2GRAY);
  auto sift = cv::SIFT::create();
  for (auto _ : state) {
    std::vector<cv::KeyPoint> k;
    cv::Mat d;
    sift->detectAndCompute(grey, cv::noArray(), k, d);
    benchmark::DoNotOptimize(d.data);
  }
}
BENCHMARK(BM_PlainOpenCvSift)->Unit(benchmark::kMillisecond);

void BM_Extract(benchmark::State& state, const char* name) {
  ExtractorOptions o;
  o.name = name;
  o.max_features = 0;
  for (auto _ : state) benchmark::DoNotOptimize(extractFeatures(strip(), o).size());
}
BENCHMARK_CAPTURE(BM_Extract, sift, "sift")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Extract, sift_upright, "sift-upright")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Extract, orb, "orb")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Extract, akaze, "akaze")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Extract, column_segments, "column-segments")->Unit(benchmark::kMillisecond);

// Each set against itself: the same work a pair of that size costs.
void BM_Match(benchmark::State& state, const char* matcher) {
  ExtractorOptions o;
  o.max_features = static_cast<int>(state.range(0));
  o.sift_contrast_threshold = 0.01;
  const FeatureSet f = extractFeatures(strip(), o);
  MatchOptions m;
  m.matcher = matcher;
  for (auto _ : state) benchmark::DoNotOptimize(matchFeatures(strip(), f, strip(), f, m).kept());
  state.counters["features"] = static_cast<double>(f.size());
}
BENCHMARK_CAPTURE(BM_Match, bf, "bf")->Arg(500)->Arg(2000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Match, flann, "flann")->Arg(500)->Arg(2000)->Unit(benchmark::kMillisecond);

void BM_CacheHit(benchmark::State& state) {
  const auto path = std::filesystem::temp_directory_path() / "hominglab-bench-features.sqlite";
  std::filesystem::remove(path);
  FeatureCache cache(path.string());
  const ExtractorOptions o;
  (void)cachedExtract(strip(), o, &cache);
  for (auto _ : state) benchmark::DoNotOptimize(cachedExtract(strip(), o, &cache).size());
}
BENCHMARK(BM_CacheHit)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace hl

BENCHMARK_MAIN();
