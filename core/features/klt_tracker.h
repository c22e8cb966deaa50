#pragma once
// Pyramidal Lucas-Kanade tracking along an image sequence (seed 001 section II-B): a
// forward-backward check drops unreliable tracks, new corners are detected when tracks
// thin out, and every track keeps a stable id and its polyline for the views.
//
//   hl::KltTracker t(hl::KltOptions{});
//   t.start(first_image);                       // or t.start(img, matched_pixels, match_ids)
//   for (const cv::Mat& img : rest) t.step(img);
//   for (const hl::Track& k : t.tracks()) drawPolyline(k.points);
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

namespace hl {

struct KltOptions {
  int max_corners = 300;            // corners detected at start and kept alive at most
  double quality_level = 0.01;      // Shi-Tomasi quality relative to the strongest corner
  double min_distance = 8.0;        // px between corners
  int window = 21;                  // px, Lucas-Kanade window side
  int levels = 3;                   // pyramid levels above the base
  int max_iterations = 30;          // per level
  double epsilon = 0.01;            // px, iteration stop
  double forward_backward_px = 1.0; // max distance after tracking forward then back
  double redetect_fraction = 0.5;   // detect new corners when alive tracks fall below this share of max_corners
  bool wrap = false;                // panoramas: track across the left/right seam

  std::string check() const;
};

struct Track {
  int id = -1;
  std::vector<int> frames;              // frame numbers (0 = the start frame)
  std::vector<cv::Point2f> points;      // position in each of those frames
  bool alive = true;
};

class KltTracker {
 public:
  explicit KltTracker(KltOptions options = {});  // throws std::invalid_argument if !check().empty()
  // Begin on `image` (grey or BGR). With `seeds`, track those points (ids from `ids`, or
  // 0, 1, ... if empty) and detect no corners of its own until they thin out.
  void start(const cv::Mat& image, const std::vector<cv::Point2f>& seeds = {}, const std::vector<int>& ids = {});
  // Track into the next image; returns the number of tracks alive after it.
  int step(const cv::Mat& image);

  const std::vector<Track>& tracks() const { return tracks_; }  // alive and lost, in id order
  std::vector<int> aliveIds() const;
  std::optional<cv::Point2f> position(int id) const;  // in the latest frame, if alive
  int frame() const { return frame_; }

 private:
  void detect(const cv::Mat& grey);
  KltOptions options_;
  std::vector<Track> tracks_;
  cv::Mat previous_;
  int frame_ = -1;
  int next_id_ = 0;
};

}  // namespace hl
