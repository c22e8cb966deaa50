#include "features/matcher.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/flann.hpp>

#include "util/yaml_util.h"

namespace hl {
namespace {

using Neighbours = std::vector<std::vector<cv::DMatch>>;

// FLANN parameters, fixed so results depend on nothing but the input and the seed.
constexpr int kKdTrees = 4;       // randomised KD-trees (float descriptors)
constexpr int kFlannChecks = 32;  // leaves visited per query (>= 99 % of brute force's ratio-test survivors found)
constexpr int kLshTables = 12, kLshKeyBits = 20, kLshProbeLevel = 2;  // binary descriptors (OpenCV's example)

std::string describe(const cv::Mat& d) {
  const std::string type = d.type() == CV_32F ? "CV_32F" : d.type() == CV_8U ? "CV_8U" : cv::typeToString(d.type());
  return type + " x " + std::to_string(d.cols);
}

void checkSet(const FeatureSet& f, const std::string& which) {
  const int n = static_cast<int>(f.size());
  if (n == 0 && f.descriptors.empty()) return;
  if (f.descriptors.rows != n)
    throw std::invalid_argument(which + " features: " + std::to_string(n) + " keypoints but " +
                                std::to_string(f.descriptors.rows) + " descriptor rows");
  if (f.descriptors.type() != CV_32F && f.descriptors.type() != CV_8U)
    throw std::invalid_argument(which + " features: descriptors are " + cv::typeToString(f.descriptors.type()) +
                                ", need CV_32F or CV_8U");
  if (!f.colour.empty() && (f.colour.rows != n || f.colour.type() != CV_32F))
    throw std::invalid_argument(which + " features: colour must be CV_32F with one row per keypoint (" +
                                std::to_string(f.colour.rows) + " rows of " + cv::typeToString(f.colour.type()) +
                                " for " + std::to_string(n) + " keypoints)");
}

// Seeds OpenCV's thread-local RNG (which cv::flann's index construction draws from) and
// restores the caller's generator afterwards.
class ScopedCvSeed {
 public:
  explicit ScopedCvSeed(unsigned seed) : saved_(cv::theRNG()) { cv::theRNG() = cv::RNG(seed); }
  ~ScopedCvSeed() { cv::theRNG() = saved_; }
  ScopedCvSeed(const ScopedCvSeed&) = delete;
  ScopedCvSeed& operator=(const ScopedCvSeed&) = delete;

 private:
  cv::RNG saved_;
};

// Up to k nearest train rows of each query row, sorted by (distance, train index).
Neighbours nearest(const cv::Mat& query, const cv::Mat& train, int k, bool binary, const MatchOptions& o) {
  Neighbours out;
  k = std::min(k, train.rows);
  if (query.rows > 0 && k > 0) {
    if (o.matcher == "bf") {
      // Exact: every distance is computed on its own, so the thread count cannot matter.
      cv::BFMatcher bf(binary ? cv::NORM_HAMMING : cv::NORM_L2);
      bf.knnMatch(query, train, out, k);
    } else {
      cv::Ptr<cv::flann::IndexParams> index;
      if (binary)
        index = cv::makePtr<cv::flann::LshIndexParams>(kLshTables, kLshKeyBits, kLshProbeLevel);
      else
        index = cv::makePtr<cv::flann::KDTreeIndexParams>(kKdTrees);
      cv::FlannBasedMatcher flann(index, cv::makePtr<cv::flann::SearchParams>(kFlannChecks));
      flann.add(std::vector<cv::Mat>{train});
      {
        const ScopedCvSeed seed(o.seed);
        flann.train();
      }
      flann.knnMatch(query, out, k);
    }
  }
  out.resize(static_cast<std::size_t>(query.rows));
  for (auto& list : out) {
    // LSH may come back with fewer than k (index -1).
    list.erase(std::remove_if(list.begin(), list.end(),
                              [&](const cv::DMatch& d) { return d.trainIdx < 0 || d.trainIdx >= train.rows; }),
               list.end());
    std::sort(list.begin(), list.end(), [](const cv::DMatch& a, const cv::DMatch& b) {
      return std::tie(a.distance, a.trainIdx) < std::tie(b.distance, b.trainIdx);
    });
  }
  return out;
}

}  // namespace

std::string MatchOptions::check() const {
  if (matcher != "bf" && matcher != "flann") return "matcher: must be \"bf\" or \"flann\", not \"" + matcher + "\"";
  if (!(ratio > 0.0) || !(ratio <= 1.0)) return "ratio: must be in (0, 1]";
  if (!(max_colour_distance >= 0.0) || !std::isfinite(max_colour_distance))
    return "max_colour_distance: must be finite and >= 0";
  if (geometric != "none" && geometric != "epipolar")
    return "geometric: must be \"none\" or \"epipolar\", not \"" + geometric + "\"";
  if (!(epipolar_threshold_deg > 0.0) || !(epipolar_threshold_deg < 90.0))
    return "epipolar_threshold_deg: must be in (0, 90)";
  if (ransac_iterations < 1 || ransac_iterations > 1000000) return "ransac_iterations: must be in [1, 1000000]";
  return "";
}

std::string MatchOptions::key() const {
  std::ostringstream k;
  k << matcher << ";ratio=" << formatNumber(ratio) << ";mutual=" << (mutual ? 1 : 0)
    << ";colour=" << formatNumber(max_colour_distance) << ";geometric=" << geometric;
  if (geometric == "epipolar")
    k << ";threshold=" << formatNumber(epipolar_threshold_deg) << ";iterations=" << ransac_iterations;
  if (geometric == "epipolar" || matcher == "flann") k << ";seed=" << seed;
  return k.str();
}

std::string toString(MatchStatus s) {
  switch (s) {
    case MatchStatus::Kept: return "kept";
    case MatchStatus::RatioTest: return "ratio";
    case MatchStatus::NotMutual: return "not-mutual";
    case MatchStatus::ColourMismatch: return "colour";
    case MatchStatus::GeometricOutlier: return "geometric";
  }
  return "unknown";
}

int MatchResult::kept() const { return count(MatchStatus::Kept); }

int MatchResult::count(MatchStatus s) const {
  return static_cast<int>(std::count_if(matches.begin(), matches.end(), [s](const Match& m) { return m.status == s; }));
}

PackedDescriptors packForMatching(const FeatureSet& f, const MatchOptions& options) {
  if (options.matcher != "bf") return std::nullopt;
  return detail::packWhole(f.descriptors);
}

MatchResult matchFeatures(const View& home_view, const FeatureSet& home, const View& current_view,
                          const FeatureSet& current, const MatchOptions& options) {
  return matchFeatures(home_view, home, nullptr, current_view, current, nullptr, options);
}

MatchResult matchFeatures(const View& home_view, const FeatureSet& home, const PackedDescriptors* home_packed,
                          const View& current_view, const FeatureSet& current, const PackedDescriptors* current_packed,
                          const MatchOptions& options) {
  if (const std::string e = options.check(); !e.empty()) throw std::invalid_argument("match options: " + e);
  checkSet(home, "home");
  checkSet(current, "current");
  MatchResult result;
  if (home.size() == 0 || current.size() == 0) return result;
  if (home.descriptors.type() != current.descriptors.type() || home.descriptors.cols != current.descriptors.cols)
    throw std::invalid_argument("matchFeatures: home descriptors are " + describe(home.descriptors) +
                                " but current descriptors are " + describe(current.descriptors));
  result.colour_checked = options.max_colour_distance > 0.0 && !home.colour.empty() && !current.colour.empty();
  if (result.colour_checked && home.colour.cols != current.colour.cols)
    throw std::invalid_argument("matchFeatures: home colour rows have " + std::to_string(home.colour.cols) +
                                " values but current colour rows have " + std::to_string(current.colour.cols));
  const bool binary = home.binary();

  // Both directions from one pass where the exact kernel applies, else OpenCV's matchers.
  PackedDescriptors own_home, own_current;
  if (!home_packed) home_packed = &(own_home = packForMatching(home, options));
  if (!current_packed) current_packed = &(own_current = packForMatching(current, options));
  for (const PackedDescriptors* p : {home_packed, current_packed})
    if (*p && (*p)->rows != (p == home_packed ? home : current).descriptors.rows)
      throw std::invalid_argument("matchFeatures: packed descriptors do not belong to the feature set given");
  std::optional<detail::BothWays> both;
  if (options.matcher == "bf" && *home_packed && *current_packed)
    both = detail::nearestBothWays(**home_packed, **current_packed);

  // Candidates: the nearest current feature of each home feature, with the second for the ratio.
  const auto candidate = [&](int h, int c, float d, float second) {
    Match m;
    m.home = h;
    m.current = c;
    m.distance = d;
    m.second_distance = second;
    if (options.ratio < 1.0 &&
        !(static_cast<double>(m.distance) < options.ratio * static_cast<double>(m.second_distance)))
      m.status = MatchStatus::RatioTest;
    result.matches.push_back(m);
  };
  constexpr float kNone = std::numeric_limits<float>::infinity();
  if (both) {
    for (std::size_t h = 0; h < both->forward.size(); ++h) {
      const detail::Nearest2& n = both->forward[h];
      if (n.first >= 0)
        candidate(static_cast<int>(h), n.first, n.first_distance, n.second >= 0 ? n.second_distance : kNone);
    }
  } else {
    const Neighbours forward = nearest(home.descriptors, current.descriptors, 2, binary, options);
    for (std::size_t h = 0; h < forward.size(); ++h)
      if (!forward[h].empty())
        candidate(static_cast<int>(h), forward[h][0].trainIdx, forward[h][0].distance,
                  forward[h].size() > 1 ? forward[h][1].distance : kNone);
  }

  if (options.mutual && both) {
    for (Match& m : result.matches)
      if (m.kept() && both->backward[static_cast<std::size_t>(m.current)] != m.home) m.status = MatchStatus::NotMutual;
  } else if (options.mutual) {
    // Nearest home feature of each current feature that some surviving candidate points to.
    std::vector<int> rows;
    for (const Match& m : result.matches)
      if (m.kept()) rows.push_back(m.current);
    std::sort(rows.begin(), rows.end());
    rows.erase(std::unique(rows.begin(), rows.end()), rows.end());
    cv::Mat query(static_cast<int>(rows.size()), current.descriptors.cols, current.descriptors.type());
    for (std::size_t i = 0; i < rows.size(); ++i)
      current.descriptors.row(rows[i]).copyTo(query.row(static_cast<int>(i)));
    const Neighbours backward = nearest(query, home.descriptors, 2, binary, options);
    for (Match& m : result.matches) {
      if (!m.kept()) continue;
      const auto i = static_cast<std::size_t>(std::lower_bound(rows.begin(), rows.end(), m.current) - rows.begin());
      if (backward[i].empty() || backward[i][0].trainIdx != m.home) m.status = MatchStatus::NotMutual;
    }
  }

  if (result.colour_checked) {
    for (Match& m : result.matches) {
      if (!m.kept()) continue;
      const double d = cv::norm(home.colour.row(m.home), current.colour.row(m.current), cv::NORM_L2);
      if (d > options.max_colour_distance) m.status = MatchStatus::ColourMismatch;
    }
  }

  for (Match& m : result.matches) {
    m.home_depth = home_view.depthAt(home.keypoints[static_cast<std::size_t>(m.home)].pt).has_value();
    m.current_depth = current_view.depthAt(current.keypoints[static_cast<std::size_t>(m.current)].pt).has_value();
  }

  if (options.geometric == "epipolar") {
    // Survivors whose pixels both have a ray; one without (outside an omni ring, a panorama
    // without elevation model) cannot be judged and keeps its status.
    std::vector<Eigen::Vector3d> home_rays, current_rays;
    std::vector<std::size_t> which;
    for (std::size_t i = 0; i < result.matches.size(); ++i) {
      const Match& m = result.matches[i];
      if (!m.kept()) continue;
      const auto hr = home_view.spec.ray(home.keypoints[static_cast<std::size_t>(m.home)].pt);
      const auto cr = current_view.spec.ray(current.keypoints[static_cast<std::size_t>(m.current)].pt);
      if (!hr || !cr) continue;
      home_rays.push_back(hr->normalized());
      current_rays.push_back(cr->normalized());
      which.push_back(i);
    }
    EpipolarOptions eo;
    eo.threshold_deg = options.epipolar_threshold_deg;
    eo.iterations = options.ransac_iterations;
    eo.seed = options.seed;
    const EpipolarFit fit = verifyEpipolar(home_rays, current_rays, eo);
    result.geometric = fit.outcome;
    for (std::size_t k = 0; k < which.size(); ++k)
      if (!fit.inlier[k]) result.matches[which[k]].status = MatchStatus::GeometricOutlier;
  }
  return result;
}

}  // namespace hl
