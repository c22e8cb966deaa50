#pragma once
// How good are the extractors? Rendered pairs in a synthetic world, graded match by match
// against ground truth (features/match_quality.h): `bench features` prints this table and
// tests assert floors on it.
//
//   hl::cli::QualitySweep s;  s.distances = {0.5};  s.extractors = {"sift-upright"};
//   for (const auto& row : hl::cli::featureQuality(s)) print(row.extractor, row.correct_share);
#include <string>
#include <vector>

#include "jobs/progress.h"
#include "pipeline/pair_matching.h"

namespace hl::cli {

struct QualitySweep {
  std::string world = "lab";
  std::string view = "strip";             // "strip" (5 x sub_width x sub_height) or "pano"
  int sub_width = 320, sub_height = 240;  // strip sub-image size; pano uses 720 x 150
  std::vector<std::string> extractors = {"sift", "sift-upright", "orb", "akaze"};
  std::vector<double> distances = {0.25, 0.5, 1.0, 2.0};  // m between home and current
  std::vector<double> rolls_deg = {0.0, 20.0};            // roll of the current view
  int pairs = 3;                                          // random placements per distance and roll
  double max_turn_deg = 30.0;                             // |heading change| between the two views, at most
  unsigned seed = 1;
  FeatureOptions features;  // extractor.name is overridden per row
};

struct QualityRow {
  std::string extractor;
  double distance = 0, roll_deg = 0;
  int pairs = 0;
  double kept = 0;              // mean kept matches per pair
  double correct_share = 0;     // over all graded kept matches of these pairs
  double unverified_share = 0;  // the same before epipolar verification (kept + its outliers)
  double features = 0;          // mean features per view
};

// Rows ordered by extractor, distance, roll. Renders in parallel; deterministic.
std::vector<QualityRow> featureQuality(const QualitySweep& sweep, const JobContext& ctx = {});

}  // namespace hl::cli
