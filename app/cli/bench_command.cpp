// hominglab-cli bench features: match quality of every extractor on rendered pairs graded
// against ground truth, and speed as ratios against baselines measured in the same run.
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iomanip>
#include <ostream>
#include <sstream>

#include <unistd.h>

#include <nlohmann/json.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

#include "commands.h"
#include "feature_quality.h"
#include "features/feature_cache.h"
#include "parse.h"
#include "progress.h"
#include "sim/render.h"
#include "sim/views.h"
#include "sim/world.h"

namespace hl::cli {

namespace {

template <class F>
double medianSeconds(int repeats, F&& f) {
  std::vector<double> t;
  for (int i = 0; i < repeats; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

FeatureSet firstN(const FeatureSet& f, int n) {
  FeatureSet out = f;
  const auto k = static_cast<size_t>(std::min<int>(n, static_cast<int>(f.size())));
  out.keypoints.resize(k);
  out.sub_image.resize(std::min(out.sub_image.size(), k));
  out.descriptors = f.descriptors.rowRange(0, static_cast<int>(k)).clone();
  if (!out.colour.empty()) out.colour = f.colour.rowRange(0, static_cast<int>(k)).clone();
  return out;
}

void printQuality(const std::vector<QualityRow>& rows, std::ostream& o) {
  o << "match quality (kept matches graded by ground truth: correct within 1 deg; unverified = before\n"
       "epipolar verification)\n";
  o << std::left << std::setw(18) << "extractor" << std::right << std::setw(8) << "dist_m" << std::setw(9) << "roll_deg"
    << std::setw(7) << "pairs" << std::setw(10) << "features" << std::setw(8) << "kept" << std::setw(11) << "correct_%"
    << std::setw(16) << "unverified_%"
    << "\n";
  for (const auto& r : rows)
    o << std::left << std::setw(18) << r.extractor << std::right << std::fixed << std::setprecision(2) << std::setw(8)
      << r.distance << std::setprecision(0) << std::setw(9) << r.roll_deg << std::setw(7) << r.pairs << std::setw(10)
      << r.features << std::setw(8) << r.kept << std::setprecision(1) << std::setw(11) << 100.0 * r.correct_share
      << std::setw(16) << 100.0 * r.unverified_share << "\n";
}

nlohmann::json qualityJson(const std::vector<QualityRow>& rows) {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& r : rows)
    j.push_back({{"extractor", r.extractor},
                 {"distance_m", r.distance},
                 {"roll_deg", r.roll_deg},
                 {"pairs", r.pairs},
                 {"features", r.features},
                 {"kept", r.kept},
                 {"correct_share", r.correct_share},
                 {"unverified_share", r.unverified_share}});
  return j;
}

// Extraction per megapixel against plain OpenCV SIFT; with `full`, matching and cache too.
// The same figures go into `j` (seconds and ratios) for --json.
void printSpeed(const View& view, const std::string& what, int repeats, bool full, std::ostream& o, nlohmann::json& j) {
  j = {{"view", what}, {"width", view.image.cols}, {"height", view.image.rows}, {"repeats", repeats}};
  const double mpx = static_cast<double>(view.image.total()) / 1e6;
  cv::Mat grey;
  cv::cvtColor(view.image, grey, cv::COLOR_BGR2GRAY);
  ExtractorOptions sift;
  sift.name = "sift";
  sift.max_features = 0;
  const double plain = medianSeconds(repeats, [&] {
    std::vector<cv::KeyPoint> k;
    cv::Mat d;
    cv::SIFT::create()->detectAndCompute(grey, cv::noArray(), k, d);
  });
  const double ours = medianSeconds(repeats, [&] { (void)extractFeatures(view, sift); });
  o << std::fixed << std::setprecision(1) << "\nextraction (" << view.image.cols << " x " << view.image.rows << " "
    << what << ", median of " << repeats << ")\n"
    << "  cv::SIFT::detectAndCompute       " << plain / mpx * 1000 << " ms/Mpx\n"
    << "  extractFeatures(sift)            " << ours / mpx * 1000 << " ms/Mpx   ratio " << std::setprecision(2)
    << ours / plain << "\n";
  j["extraction"] = {{{"what", "cv::SIFT::detectAndCompute"}, {"seconds", plain}, {"ratio", 1.0}},
                     {{"what", "extractFeatures(sift)"}, {"seconds", ours}, {"ratio", ours / plain}}};
  for (const char* name : {"sift-upright", "orb", "akaze", "column-segments"}) {
    ExtractorOptions e;
    e.name = name;
    const double t = medianSeconds(repeats, [&] { (void)extractFeatures(view, e); });
    o << "  " << std::left << std::setw(33) << ("extractFeatures(" + std::string(name) + ")") << std::right
      << std::setprecision(1) << t / mpx * 1000 << " ms/Mpx   ratio " << std::setprecision(3) << t / plain << "\n";
    j["extraction"].push_back(
        {{"what", "extractFeatures(" + std::string(name) + ")"}, {"seconds", t}, {"ratio", t / plain}});
  }

  if (!full) return;
  // Matching: many features from a low contrast threshold, cut to 500 and 2000.
  ExtractorOptions many = sift;
  many.name = "sift-upright";
  many.sift_contrast_threshold = 0.01;
  const FeatureSet all = extractFeatures(view, many);
  o << "\nmatching one pair (" << all.size() << " features available; each set matched against itself)\n";
  double bf500 = 0;
  for (int n : {500, 2000}) {
    const FeatureSet f = firstN(all, n);
    for (const char* matcher : {"bf", "flann"}) {
      MatchOptions m;
      m.matcher = matcher;
      const double t = medianSeconds(repeats, [&] { (void)matchFeatures(view, f, view, f, m); });
      if (n == 500 && std::string(matcher) == "bf") bf500 = t;
      j["matching"].push_back({{"features", f.size()}, {"matcher", matcher}, {"seconds", t}, {"ratio", t / bf500}});
      o << "  " << std::setw(5) << f.size() << " x " << std::left << std::setw(6) << f.size() << std::setw(6) << matcher
        << std::right << std::setprecision(2) << std::setw(8) << t * 1000 << " ms   ratio to bf at 500 " << t / bf500
        << "\n";
    }
  }

  // Cache: a hit against extracting again, in a fresh temporary database.
  const auto path =
      std::filesystem::temp_directory_path() / ("hominglab-bench-" + std::to_string(::getpid()) + ".sqlite");
  {
    FeatureCache cache(path.string());
    ExtractorOptions e;
    const double miss = medianSeconds(1, [&] { (void)cachedExtract(view, e, &cache); });
    const double recompute = medianSeconds(repeats, [&] { (void)extractFeatures(view, e); });
    const double hit = medianSeconds(repeats, [&] { (void)cachedExtract(view, e, &cache); });
    o << "\ncache (sift-upright, " << extractFeatures(view, e).size() << " features)\n"
      << "  recompute " << std::setprecision(2) << recompute * 1000 << " ms, miss (extract + store) " << miss * 1000
      << " ms, hit " << hit * 1000 << " ms   recompute/hit " << std::setprecision(1) << recompute / hit << "\n";
    j["cache"] = {{"recompute_seconds", recompute}, {"miss_seconds", miss}, {"hit_seconds", hit}};
  }
  for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(path.string() + suffix);
}

int runBenchFeatures(const std::vector<std::string>& args, Io io) {
  CLI::App app{
      "Extractor quality on rendered pairs at increasing distance, with and without roll (kept matches graded by\n"
      "ground-truth depth and poses), then extraction, matching and cache speed as ratios to baselines timed in\n"
      "the same run."};
  app.name(args.empty() ? "bench features" : args[0]);
  QualitySweep sweep;
  int repeats = 5;
  bool quality_only = false, speed_only = false, json = false;
  app.add_option("--world", sweep.world, "synthetic world")->capture_default_str();
  app.add_option("--view", sweep.view, "strip or pano")->capture_default_str()->check(CLI::IsMember({"strip", "pano"}));
  app.add_option("--pairs", sweep.pairs, "random pairs per distance and roll")->capture_default_str();
  app.add_option("--distances", sweep.distances, "m between home and current");
  app.add_option("--extractors", sweep.extractors, "extractors to grade");
  app.add_option("--seed", sweep.seed, "placement seed")->capture_default_str();
  app.add_option("--repeats", repeats, "timing repetitions (median)")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000000));
  app.add_flag("--quality-only", quality_only, "skip the speed part");
  app.add_flag("--speed-only", speed_only, "skip the quality part");
  app.add_flag("--json", json, "print the figures as one JSON object (seconds and ratios) instead of tables");
  if (auto rc = parseArgs(app, args, io)) return *rc;
  try {
    Progress progress("bench", io, false);
    const JobContext ctx(io.cancel, progress.fn());
    std::ostringstream discarded;
    std::ostream& text = json ? discarded : io.out;
    nlohmann::json j{{"world", sweep.world}, {"view", sweep.view}, {"seed", sweep.seed}};
    if (!speed_only) {
      const auto rows = featureQuality(sweep, ctx);
      progress.done();
      text << "world " << sweep.world << ", view " << sweep.view << ", seed " << sweep.seed << "\n";
      printQuality(rows, text);
      j["quality"] = qualityJson(rows);
    }
    if (!quality_only) {
      const World world = makeWorld(sweep.world);
      nlohmann::json strip, pano;
      printSpeed(render(world, simStripSpec(sweep.sub_width, sweep.sub_height), Pose{}), "strip", repeats, true, text,
                 strip);
      printSpeed(render(world, simPanoramaSpec(), Pose{}), "panorama", repeats, false, text, pano);
      j["speed"] = {strip, pano};
    }
    if (json) io.out << jsonText(j);
    return kExitOk;
  } catch (...) {
    return reportException(app.get_name(), io);
  }
}

}  // namespace

int runBench(const std::vector<std::string>& args, Io io) {
  if (args.size() < 2 || args[1] == "--help" || args[1] == "-h") {
    (args.size() < 2 ? io.err : io.out)
        << "usage: hominglab-cli bench features|field [options]   (bench features --help, bench field --help)\n";
    return args.size() < 2 ? kExitBadInput : kExitOk;
  }
  std::vector<std::string> sub(args.begin() + 1, args.end());
  if (args[1] == "features") {
    sub[0] = args[0] + " features";
    return runBenchFeatures(sub, io);
  }
  if (args[1] == "field") {
    sub[0] = args[0] + " field";
    return runBenchField(sub, io);
  }
  io.err << "hominglab-cli bench: unknown benchmark '" << args[1] << "' (features, field)\n";
  return kExitBadInput;
}

}  // namespace hl::cli
