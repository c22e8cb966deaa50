// hominglab-cli bench field: a vector field's run time against the floors a plain OpenCV
// script cannot go below, timed in the same run on the same views: decoding every view, one
// cv::SIFT::detectAndCompute per view and one BFMatcher::knnMatch (k = 2) per pair.
#include <chrono>
#include <filesystem>
#include <iomanip>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>

#include <stdlib.h>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

#include "commands.h"
#include "dataset/load.h"
#include "eval/grid_field.h"
#include "features/extractor.h"
#include "features/feature_cache.h"
#include "features/matcher.h"
#include "jobs/parallel.h"
#include "jobs/timing.h"
#include "parse.h"
#include "pipeline/pair_matching.h"
#include "snapshot_lookup.h"

namespace hl::cli {

namespace {

template <class F>
double seconds(F&& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return secondsSince(t0);
}

// The report's rows, printed as a table or (--json) as {"floors": [...], "stages": [...], "field": [...]}.
struct Report {
  std::ostream& o;
  nlohmann::json j = nlohmann::json::object();
  std::string section;
  void start(const std::string& key, const std::string& title) {
    section = key;
    j[key] = nlohmann::json::array();
    o << "\n" << title << "\n";
  }
  void row(const std::string& what, double s, double floor) {
    j[section].push_back({{"what", what}, {"seconds", s}, {"ratio", s / floor}});
    o << "  " << std::left << std::setw(44) << what << std::right << std::fixed << std::setprecision(2) << std::setw(8)
      << s << " s   ratio " << std::setprecision(2) << s / floor << "\n";
  }
};

}  // namespace

int runBenchField(const std::vector<std::string>& args, Io io) {
  CLI::App app{
      "A vector field (no cache, empty cache, warm cache) and its extraction and matching stages, each as a ratio\n"
      "to its floor timed in the same run on the same views: decoding every view, one bare\n"
      "cv::SIFT::detectAndCompute per view and one bare BFMatcher::knnMatch (k = 2) per pair, as a plain OpenCV\n"
      "script would run them (their sum is the script's floor). Default features, one method."};
  app.name(args.empty() ? "bench field" : args[0]);
  std::string dataset, home, method = "grad-nw";
  int threads = 0;
  bool json = false;
  LoadFlags load;
  app.add_option("DATASET", dataset, "grid dataset folder")->required();
  app.add_option("--home", home, "home snapshot id")->required();
  app.add_option("--method", method, "homing method")->capture_default_str();
  app.add_option("--threads", threads, "thread budget of the whole run, floors included (0 = all cores)")
      ->capture_default_str()
      ->check(CLI::Range(0, 4096));
  app.add_flag("--json", json, "print the timings as one JSON object (seconds and ratios) instead of tables");
  addLoadOptions(app, load);
  if (auto rc = parseArgs(app, args, io)) return *rc;
  try {
    const ThreadBudget budget(threads);
    const Dataset ds = load.load(dataset, io);
    GridFieldOptions o;
    o.methods = {method};
    o.threads = threads;
    if (const std::string e = o.check(); !e.empty()) throw std::invalid_argument(e);
    std::vector<const Snapshot*> snaps{&findSnapshot(ds, home, "--home")};
    for (const std::string& id : gridFieldCurrents(ds, home)) snaps.push_back(ds.find(id));
    const int n = static_cast<int>(snaps.size()), vi = viewIndex(ds, o.features.view);
    io.err << "bench field: " << n - 1 << " pairs\n";

    std::vector<View> views(static_cast<size_t>(n));
    std::vector<cv::Mat> grey(views.size()), desc(views.size());
    const double decode = seconds([&] {
      parallelFor(n, threads, [&](int i) {
        views[static_cast<size_t>(i)] = loadViews(ds, *snaps[static_cast<size_t>(i)])[static_cast<size_t>(vi)];
      });
    });
    for (size_t i = 0; i < views.size(); ++i) {
      const cv::Mat& im = views[i].image;
      if (im.channels() == 1)
        grey[i] = im;
      else
        cv::cvtColor(im, grey[i], cv::COLOR_BGR2GRAY);
    }
    // Each stage is timed with its results dropped as they come, as a script's loop drops them:
    // kept, 170 views' results fragment the heap and every later pyramid is fresh pages from the
    // kernel (measured: twice the time, mostly system time). What the next stage needs is
    // computed again, untimed.
    const ExtractorOptions& e = o.features.extractor;
    const auto bareSift = [&](int i, cv::Mat& d) {
      std::vector<cv::KeyPoint> k;
      cv::SIFT::create(0, e.sift_octave_layers, e.sift_contrast_threshold, e.sift_edge_threshold, e.sift_sigma)
          ->detectAndCompute(grey[static_cast<size_t>(i)], cv::noArray(), k, d);
    };
    const double sift = seconds([&] {
      parallelFor(n, threads, [&](int i) {
        cv::Mat d;
        bareSift(i, d);
      });
    });
    parallelFor(n, threads, [&](int i) { bareSift(i, desc[static_cast<size_t>(i)]); });
    const double knn = seconds([&] {
      parallelFor(n - 1, threads, [&](int k) {
        std::vector<std::vector<cv::DMatch>> m;
        cv::BFMatcher(cv::NORM_L2).knnMatch(desc[0], desc[static_cast<size_t>(k + 1)], m, 2);
      });
    });
    desc.clear();
    const double extract = seconds(
        [&] { parallelFor(n, threads, [&](int i) { (void)extractFeatures(views[static_cast<size_t>(i)], e); }); });
    std::vector<FeatureSet> features(views.size());
    parallelFor(n, threads,
                [&](int i) { features[static_cast<size_t>(i)] = extractFeatures(views[static_cast<size_t>(i)], e); });
    const double match = seconds([&] {
      parallelFor(n - 1, threads, [&](int k) {
        const auto c = static_cast<size_t>(k + 1);
        (void)matchFeatures(views[0], features[0], views[c], features[c], o.features.match);
      });
    });
    const bool exact_kernel = packForMatching(features[0], o.features.match).has_value();
    features.clear();
    const double no_cache = seconds([&] { (void)computeGridField(ds, {home}, o, nullptr, nullptr); });
    // The cache lives in a private temporary folder (mkdtemp), removed however the run ends.
    std::string folder = (std::filesystem::temp_directory_path() / "hominglab-bench-field-XXXXXX").string();
    if (!::mkdtemp(folder.data())) throw std::runtime_error("cannot create a temporary folder in " + folder);
    const struct Remove {
      std::string path;
      ~Remove() {
        std::error_code ec;
        std::filesystem::remove_all(path, ec);
      }
    } remove{folder};
    double empty = 0, warm = 0;
    {
      FeatureCache cache((std::filesystem::path(folder) / "features.sqlite").string());
      empty = seconds([&] { (void)computeGridField(ds, {home}, o, &cache, nullptr); });
      warm = seconds([&] { (void)computeGridField(ds, {home}, o, &cache, nullptr); });
    }

    const double script = decode + sift + knn;
    std::ostringstream discarded;
    Report r{json ? discarded : io.out, {}, {}};
    r.o << "field of " << ds.name << ", home " << home << ", " << method << ", " << n - 1 << " pairs, " << e.key()
        << "\n";
    r.j = {{"dataset", ds.name}, {"home", home}, {"method", method}, {"pairs", n - 1}, {"extractor", e.key()}};
    r.start("floors", "floors (bare OpenCV, same views)");
    r.row("decode every view", decode, decode);
    r.row("cv::SIFT::detectAndCompute per view", sift, sift);
    r.row("BFMatcher::knnMatch (k = 2) per pair", knn, knn);
    r.row("the script's floor (their sum)", script, script);
    r.start("stages", "stages (ratio to their floor)");
    r.row("extractFeatures per view (" + e.name + ")", extract, sift);
    r.row("matchFeatures per pair (" + o.features.match.matcher +
              (exact_kernel ? std::string(", ") + detail::bestWholeKernel() + " kernel" : std::string()) + ")",
          match, knn);
    r.start("field", "whole field (ratio to the script's floor)");
    r.row("field --no-cache", no_cache, script);
    r.row("field, empty cache", empty, script);
    r.row("field, warm cache", warm, script);
    if (json) io.out << jsonText(r.j);
    return kExitOk;
  } catch (...) {
    return reportException(app.get_name(), io);
  }
}

}  // namespace hl::cli
